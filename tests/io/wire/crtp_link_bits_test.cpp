// Link-layer bits: null packets, the idle poll, safelink (cflib radiodriver.py
// _send_packet_safe), the link echo.

#include "io/wire/crtp_link_bits.hpp"

#include <gtest/gtest.h>

#include "tests/io/wire/crtp_test_util.hpp"

namespace hoop::io::wire {
namespace {

using testing::Bytes;
using testing::wire_bytes;

TEST(CrtpLinkBits, NullPacketsAndTheIdlePoll) {
  EXPECT_EQ(wire_bytes(idle_poll_packet()), (Bytes{0xFF}));
  // (h & 0xF3) == 0xF3: port 15, channel 3, any link bits.
  for (int h : {0xF3, 0xF7, 0xFB, 0xFF})
    EXPECT_TRUE(is_null_header(static_cast<std::uint8_t>(h))) << h;
  for (int h : {0xF0, 0xFC, 0xF2, 0x3F, 0xE3}) {
    EXPECT_FALSE(is_null_header(static_cast<std::uint8_t>(h))) << h;
  }
}

TEST(CrtpLinkBits, SafelinkHandshake) {
  EXPECT_EQ(wire_bytes(safelink_request()), (Bytes{0xFF, 0x05, 0x01}));
  EXPECT_TRUE(is_safelink_request(safelink_request()));
  EXPECT_FALSE(is_safelink_request(idle_poll_packet()));
  CrtpPacket other = safelink_request();
  other.payload[1] = 0x00;
  EXPECT_FALSE(is_safelink_request(other));
}

TEST(CrtpLinkBits, SafelinkBitsReplaceTheLinkBits) {
  // 0x3C (port 3 ch 0, both link bits) with up = 1, down = 0: 0x30 | 0x08 = 0x38.
  EXPECT_EQ(with_safelink_bits(0x3C, {true, false}), 0x38);
  // cflib's start (up 0, down 1): 0x30 | 0x04 = 0x34.
  EXPECT_EQ(with_safelink_bits(0x3C, SafelinkBits{}), 0x34);
  EXPECT_EQ(with_safelink_bits(0xFF, {false, false}), 0xF3);
}

TEST(CrtpLinkBits, SafelinkTogglesAsCflibDoes) {
  SafelinkBits b;  // up 0, down 1
  // No ack: nothing toggles (the packet is resent with the same bits).
  EXPECT_EQ(safelink_after_send(b, false, false, 0), b);
  // Ack without payload: only up toggles.
  EXPECT_EQ(safelink_after_send(b, true, false, 0), (SafelinkBits{true, true}));
  // Ack with a new downlink packet (its bit 2 equals down = 1): both toggle.
  EXPECT_TRUE(safelink_downlink_is_new(b, 0x54));
  EXPECT_EQ(safelink_after_send(b, true, true, 0x54), (SafelinkBits{true, false}));
  // A repeat (bit 2 = 0 while down = 1): only up toggles; the packet is to be dropped.
  EXPECT_FALSE(safelink_downlink_is_new(b, 0x50));
  EXPECT_EQ(safelink_after_send(b, true, true, 0x50), (SafelinkBits{true, true}));
}

TEST(CrtpLinkBits, LinkEchoGoldenBytes) {
  // Port 15 channel 0: 0xF0 | 0x0C = 0xFC (not a null packet); sequence 0x1234 LE.
  EXPECT_EQ(wire_bytes(encode_link_echo(0x1234)), (Bytes{0xFC, 0x34, 0x12}));
  EXPECT_FALSE(is_null_header(encode_link_echo(0).header));
}

}  // namespace
}  // namespace hoop::io::wire
