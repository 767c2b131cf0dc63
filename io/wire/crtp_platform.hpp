#pragma once
// CRTP platform service (port 13), channel 1 (version commands): the CRTP protocol version,
// which tells a ground station what the firmware speaks (the supervisor port from version 12),
// and the firmware's version tag. Facts: platformservice.c (versionCommandProcess: the
// protocol version is answered as [0x00][int32 LE], 5 bytes) and docs/functional-areas/crtp/
// crtp_platform.md in bitcraze/crazyflie-firmware; platformservice.py (VERSION_COMMAND = 1,
// VERSION_GET_PROTOCOL = 0; it reads data[1]) in cflib.

#include <cstdint>

#include "io/wire/crtp_codec.hpp"

namespace hoop::io::wire {

inline constexpr std::uint8_t kPlatformChannelVersion = 1;
inline constexpr std::uint8_t kVersionGetProtocol = 0x00;
inline constexpr std::uint8_t kVersionGetFirmware = 0x01;

CrtpPacket encode_protocol_version_request();  // DD 00
CrtpPacket encode_firmware_version_request();  // DD 01

struct PlatformProtocolVersion {
  int version = 0;
  bool operator==(const PlatformProtocolVersion&) const = default;
};
struct PlatformFirmwareVersion {
  CrtpText tag;  // e.g. "2025.02"; strncpy'd by the firmware, so maybe without its NUL
  bool operator==(const PlatformFirmwareVersion&) const = default;
};

// [0x00][int32]: the 5 bytes the firmware sends; a 2-byte reply (what cflib reads: data[1])
// is taken too.
CrtpResult<PlatformProtocolVersion> decode_protocol_version(const CrtpPacket& packet);
CrtpResult<PlatformFirmwareVersion> decode_firmware_version(const CrtpPacket& packet);

// The Crazyflie's side (the emulator).
CrtpPacket encode_protocol_version_reply(int version);
CrtpPacket encode_firmware_version_reply(std::string_view tag);  // at most 29 chars, no NUL

}  // namespace hoop::io::wire
