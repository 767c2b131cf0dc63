#pragma once
// CRTP supervisor (port 9, protocol version 12 and later): commands on channel 1 (arm/disarm,
// crash recovery, emergency stop, emergency-stop watchdog) and state queries on channel 0.
// A reply carries the command byte with the high bit set (cmd | 0x80); the emergency stop and
// its watchdog get none. Facts: docs/protocols/crtp.md; docs/functional-areas/crtp/
// crtp_supervisor.md in bitcraze/crazyflie-firmware; supervisor.py in cflib.

#include <cstdint>

#include "io/wire/crtp_codec.hpp"

namespace hoop::io::wire {

inline constexpr std::uint8_t kSupervisorChannelInfo = 0;
inline constexpr std::uint8_t kSupervisorChannelCommand = 1;
inline constexpr std::uint8_t kSupervisorReplyBit = 0x80;

enum class SupervisorCommand : std::uint8_t {
  kArm = 0x01,
  kRecover = 0x02,
  kEmergencyStop = 0x03,
  kEmergencyStopWatchdog = 0x04,
};

// State queries (channel 0): 0x01..0x0B one flag each, 0x0C all of them as a bitfield whose
// bit n-1 is query n (bit 0 canBeArmed, 1 isArmed, 2 isAutoArmed, 3 canFly, 4 isFlying,
// 5 isTumbled, 6 isLocked, 7 isCrashed, ...).
inline constexpr std::uint8_t kSupervisorQueryBitfield = 0x0C;
inline constexpr std::uint16_t kSupervisorBitCanBeArmed = 1 << 0;
inline constexpr std::uint16_t kSupervisorBitArmed = 1 << 1;
inline constexpr std::uint16_t kSupervisorBitAutoArmed = 1 << 2;
inline constexpr std::uint16_t kSupervisorBitCanFly = 1 << 3;
inline constexpr std::uint16_t kSupervisorBitFlying = 1 << 4;
inline constexpr std::uint16_t kSupervisorBitLocked = 1 << 6;
inline constexpr std::uint16_t kSupervisorBitCrashed = 1 << 7;

CrtpPacket encode_supervisor_arm(bool arm);              // [0x01][0 = disarm, 1 = arm]
CrtpPacket encode_supervisor_recover();                  // [0x02]
CrtpPacket encode_supervisor_emergency_stop();           // [0x03], latches until reboot
CrtpPacket encode_supervisor_emergency_stop_watchdog();  // [0x04], repeat within 1 s
CrtpPacket encode_supervisor_query(std::uint8_t query);  // channel 0: [query]

// Reply to arm (success, isArmed) or recover (success, isRecovered): [cmd|0x80][u8][u8].
struct SupervisorCommandReply {
  SupervisorCommand command = SupervisorCommand::kArm;
  bool success = false;
  bool state = false;  // armed (kArm) or recovered (kRecover)
  bool operator==(const SupervisorCommandReply&) const = default;
};
// Reply to a state query: [query|0x80][u8 flag] or, for the bitfield, [0x8C][u16].
struct SupervisorStateReply {
  std::uint8_t query = 0;
  std::uint16_t value = 0;
  bool operator==(const SupervisorStateReply&) const = default;
};

CrtpResult<SupervisorCommandReply> decode_supervisor_command_reply(const CrtpPacket& packet);
CrtpResult<SupervisorStateReply> decode_supervisor_state_reply(const CrtpPacket& packet);

// The Crazyflie's side (the emulator).
CrtpPacket encode_supervisor_command_reply(const SupervisorCommandReply& reply);
CrtpPacket encode_supervisor_state_reply(const SupervisorStateReply& reply);

}  // namespace hoop::io::wire
