// Setpoint codecs against bytes derived by hand from docs/protocols/crtp.md.

#include "io/wire/crtp_commander.hpp"

#include <gtest/gtest.h>

#include "tests/io/wire/crtp_test_util.hpp"

namespace hoop::io::wire {
namespace {

using testing::Bytes;
using testing::packet_of;
using testing::wire_bytes;

TEST(CrtpCommander, LegacySetpointGoldenBytes) {
  // Header: port 3 << 4 | link bits 0b1100 | channel 0 = 0x3C.
  // roll 1.0f = 0x3F800000, pitch -2.5f = 0xC0200000, yaw rate 10.0f = 0x41200000, each
  // little-endian; thrust 30000 = 0x7530 -> 30 75. 14 bytes of payload.
  const firmware::LegacySetpoint s{1.0f, -2.5f, 10.0f, 30000};
  EXPECT_EQ(wire_bytes(encode_legacy_setpoint(s)),
            (Bytes{0x3C, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x20, 0xC0, 0x00, 0x00, 0x20, 0x41,
                   0x30, 0x75}));
}

TEST(CrtpCommander, LegacySetpointDecodesWhatItEncodes) {
  // The Crazyflie's view of the same bytes.
  const auto p = packet_of({0x3C, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x20, 0xC0, 0x00, 0x00, 0x20,
                            0x41, 0x10, 0xA4});  // thrust 0xA410 = 42000
  auto s = decode_legacy_setpoint(p);
  ASSERT_TRUE(s.ok()) << describe(s.error());
  EXPECT_EQ(*s, (firmware::LegacySetpoint{1.0f, -2.5f, 10.0f, 42000}));
}

TEST(CrtpCommander, LegacySetpointOfTheWrongSizeOrPortIsRefused) {
  auto short_one = decode_legacy_setpoint(packet_of({0x3C, 0x00, 0x00, 0x80}));
  ASSERT_FALSE(short_one.ok());
  EXPECT_EQ(short_one.error().detail, 3);
  EXPECT_NE(describe(short_one.error()).find("not 14 bytes"), std::string::npos);
  EXPECT_FALSE(decode_legacy_setpoint(packet_of({0x7C, 0x00})).ok());
  // Channel 1 of port 3 is not the setpoint channel.
  CrtpPacket other = encode_legacy_setpoint({});
  other.header = 0x3D;
  EXPECT_FALSE(decode_legacy_setpoint(other).ok());
}

TEST(CrtpCommander, StopSetpointGoldenBytes) {
  // Port 7 channel 0: 0x70 | 0x0C = 0x7C; type 0 = stop, no payload after it.
  EXPECT_EQ(wire_bytes(encode_stop_setpoint()), (Bytes{0x7C, 0x00}));
  auto type = decode_generic_setpoint_type(encode_stop_setpoint());
  ASSERT_TRUE(type.ok());
  EXPECT_EQ(*type, kGenericTypeStop);
  EXPECT_FALSE(decode_generic_setpoint_type(packet_of({0x7C})).ok());
}

TEST(CrtpCommander, NotifySetpointStopGoldenBytes) {
  // Port 7 channel 1: 0x7D; meta type 0, then remain_valid_ms 500 = 0x000001F4 LE.
  EXPECT_EQ(wire_bytes(encode_notify_setpoint_stop(500)),
            (Bytes{0x7D, 0x00, 0xF4, 0x01, 0x00, 0x00}));
  auto ms = decode_notify_setpoint_stop(encode_notify_setpoint_stop(500));
  ASSERT_TRUE(ms.ok());
  EXPECT_EQ(*ms, 500u);
  EXPECT_FALSE(decode_notify_setpoint_stop(packet_of({0x7D, 0x00, 0xF4})).ok());
  EXPECT_FALSE(decode_notify_setpoint_stop(packet_of({0x7D, 0x01, 0, 0, 0, 0})).ok());
}

}  // namespace
}  // namespace hoop::io::wire
