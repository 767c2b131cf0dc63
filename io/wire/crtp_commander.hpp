#pragma once
// CRTP setpoints: the legacy RPYT setpoint (port 3 channel 0), the generic stop setpoint (port
// 7 channel 0, type 0) and the notify-setpoint-stop meta command (port 7 channel 1). Facts:
// docs/protocols/crtp.md; crtp_commander_rpyt.c, crtp_commander_generic.c and
// crtp_commander.c in bitcraze/crazyflie-firmware; commander.py (send_setpoint, send_stop_setpoint,
// send_notify_setpoint_stop) in cflib.
//
// The legacy setpoint is packed as firmware::LegacySetpoint holds it, which is already in wire
// conventions (core/firmware/legacy_setpoint.hpp): float roll, float pitch, float yaw rate,
// uint16 thrust, little-endian, 14 bytes. (cflib's send_setpoint negates pitch before packing;
// LegacySetpoint's pitch is already the wire's.)

#include <cstdint>

#include "core/control/attitude_command.hpp"
#include "core/firmware/legacy_setpoint.hpp"
#include "core/firmware/thrust_map.hpp"
#include "io/wire/crtp_codec.hpp"

namespace hoop::io::wire {

inline constexpr std::uint8_t kCommanderChannelSetpoint = 0;  // port 3
inline constexpr std::uint8_t kGenericChannelSetpoint = 0;    // port 7: [type][payload]
inline constexpr std::uint8_t kGenericChannelMeta = 1;        // port 7: [meta type][payload]
inline constexpr std::uint8_t kGenericTypeStop = 0;
inline constexpr std::uint8_t kMetaNotifySetpointsStop = 0;
inline constexpr std::size_t kLegacySetpointSize = 14;

// The setpoint that asks the vehicle for `command` on the power path's thrust map (the
// collective thrust shared equally by the four motors): degrees, the legacy pitch's and yaw
// rate's signs, and the thrust command capped at 60000. No thrust is command 0.
firmware::LegacySetpoint to_legacy(const control::AttitudeCommand& command,
                                   const firmware::ThrustMap& map);

CrtpPacket encode_legacy_setpoint(const firmware::LegacySetpoint& setpoint);
// The uplink packet as the Crazyflie reads it (the emulator's side): exactly 14 bytes on port 3
// channel 0.
CrtpResult<firmware::LegacySetpoint> decode_legacy_setpoint(const CrtpPacket& packet);

// Motors off (type 0, no payload).
CrtpPacket encode_stop_setpoint();
// Hands setpoint priority back (e.g. to the high-level commander): the current low-level
// setpoint stays valid for `remain_valid_ms`.
CrtpPacket encode_notify_setpoint_stop(std::uint32_t remain_valid_ms);

// A generic setpoint packet (port 7 channel 0) as the Crazyflie reads it: its type byte.
CrtpResult<std::uint8_t> decode_generic_setpoint_type(const CrtpPacket& packet);
// A notify-setpoint-stop packet as the Crazyflie reads it: remain_valid_ms.
CrtpResult<std::uint32_t> decode_notify_setpoint_stop(const CrtpPacket& packet);

}  // namespace hoop::io::wire
