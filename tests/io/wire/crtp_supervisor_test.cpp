// Supervisor codecs against bytes derived by hand from crtp_supervisor.md (port 9).

#include "io/wire/crtp_supervisor.hpp"

#include <gtest/gtest.h>

#include "tests/io/wire/crtp_test_util.hpp"

namespace hoop::io::wire {
namespace {

using testing::Bytes;
using testing::packet_of;
using testing::wire_bytes;

TEST(CrtpSupervisor, CommandGoldenBytes) {
  // Port 9 channel 1: 0x90 | 0x0C | 1 = 0x9D; the command byte, then its argument.
  EXPECT_EQ(wire_bytes(encode_supervisor_arm(true)), (Bytes{0x9D, 0x01, 0x01}));
  EXPECT_EQ(wire_bytes(encode_supervisor_arm(false)), (Bytes{0x9D, 0x01, 0x00}));
  EXPECT_EQ(wire_bytes(encode_supervisor_recover()), (Bytes{0x9D, 0x02}));
  EXPECT_EQ(wire_bytes(encode_supervisor_emergency_stop()), (Bytes{0x9D, 0x03}));
  EXPECT_EQ(wire_bytes(encode_supervisor_emergency_stop_watchdog()), (Bytes{0x9D, 0x04}));
  // Channel 0 (state info): 0x9C; 0x0C asks for the bitfield.
  EXPECT_EQ(wire_bytes(encode_supervisor_query(kSupervisorQueryBitfield)), (Bytes{0x9C, 0x0C}));
}

TEST(CrtpSupervisor, CommandRepliesDecode) {
  // The firmware's header for port 9 channel 1 is 0x91; 0x81 = arm | 0x80; success 1, armed 1.
  auto arm = decode_supervisor_command_reply(packet_of({0x91, 0x81, 0x01, 0x01}));
  ASSERT_TRUE(arm.ok()) << describe(arm.error());
  EXPECT_EQ(*arm, (SupervisorCommandReply{SupervisorCommand::kArm, true, true}));
  auto recover = decode_supervisor_command_reply(packet_of({0x91, 0x82, 0x00, 0x00}));
  ASSERT_TRUE(recover.ok());
  EXPECT_EQ(*recover, (SupervisorCommandReply{SupervisorCommand::kRecover, false, false}));
  // The emulator's encoder writes the same bytes.
  EXPECT_EQ(wire_bytes(encode_supervisor_command_reply(*arm)), (Bytes{0x91, 0x81, 0x01, 0x01}));
}

TEST(CrtpSupervisor, StateRepliesDecode) {
  // 0x8C = bitfield | 0x80, then u16 0x000A: bits 1 (armed) and 3 (can fly).
  auto bits = decode_supervisor_state_reply(packet_of({0x90, 0x8C, 0x0A, 0x00}));
  ASSERT_TRUE(bits.ok());
  EXPECT_EQ(bits->value, kSupervisorBitArmed | kSupervisorBitCanFly);
  auto flag = decode_supervisor_state_reply(packet_of({0x90, 0x82, 0x01}));
  ASSERT_TRUE(flag.ok());
  EXPECT_EQ(*flag, (SupervisorStateReply{0x02, 1}));
  EXPECT_EQ(wire_bytes(encode_supervisor_state_reply(*bits)), (Bytes{0x90, 0x8C, 0x0A, 0x00}));
}

TEST(CrtpSupervisor, MalformedRepliesAreRefused) {
  // Without the reply bit, a command byte is a request, not a reply.
  auto no_bit = decode_supervisor_command_reply(packet_of({0x91, 0x01, 0x01, 0x01}));
  ASSERT_FALSE(no_bit.ok());
  EXPECT_EQ(no_bit.error().detail, 1);
  EXPECT_FALSE(decode_supervisor_command_reply(packet_of({0x91, 0x81, 0x01})).ok());
  EXPECT_FALSE(decode_supervisor_command_reply(packet_of({0x91, 0x83, 0x01, 0x01})).ok());
  EXPECT_FALSE(decode_supervisor_command_reply(packet_of({0x91})).ok());
  EXPECT_FALSE(decode_supervisor_state_reply(packet_of({0x90, 0x8C, 0x0A})).ok());
  EXPECT_FALSE(decode_supervisor_state_reply(packet_of({0x90, 0x8F, 0x00})).ok());
  EXPECT_FALSE(decode_supervisor_state_reply(packet_of({0x91, 0x8C, 0x00, 0x00})).ok());
}

}  // namespace
}  // namespace hoop::io::wire
