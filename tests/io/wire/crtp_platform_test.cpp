// Platform version codecs against bytes derived by hand from platformservice.c
// (versionCommandProcess) and cflib's platformservice.py.

#include "io/wire/crtp_platform.hpp"

#include <gtest/gtest.h>

#include "tests/io/wire/crtp_test_util.hpp"

namespace hoop::io::wire {
namespace {

using testing::Bytes;
using testing::packet_of;
using testing::wire_bytes;

TEST(CrtpPlatform, VersionRequestsGoldenBytes) {
  // Port 13 channel 1: 0xD0 | 0x0C | 1 = 0xDD; getProtocolVersion = 0, getFirmwareVersion = 1.
  EXPECT_EQ(wire_bytes(encode_protocol_version_request()), (Bytes{0xDD, 0x00}));
  EXPECT_EQ(wire_bytes(encode_firmware_version_request()), (Bytes{0xDD, 0x01}));
}

TEST(CrtpPlatform, ProtocolVersionReplyDecodes) {
  // The firmware: header 0xD1, [0x00][int32 12 LE], size 5.
  auto v = decode_protocol_version(packet_of({0xD1, 0x00, 0x0C, 0x00, 0x00, 0x00}));
  ASSERT_TRUE(v.ok()) << describe(v.error());
  EXPECT_EQ(v->version, 12);
  EXPECT_EQ(wire_bytes(encode_protocol_version_reply(12)),
            (Bytes{0xD1, 0x00, 0x0C, 0x00, 0x00, 0x00}));
  // Two bytes are what cflib reads (data[1]); taken too.
  auto short_v = decode_protocol_version(packet_of({0xD1, 0x00, 0x04}));
  ASSERT_TRUE(short_v.ok());
  EXPECT_EQ(short_v->version, 4);
}

TEST(CrtpPlatform, MalformedVersionRepliesAreRefused) {
  EXPECT_FALSE(decode_protocol_version(packet_of({0xD1, 0x00})).ok());
  EXPECT_FALSE(decode_protocol_version(packet_of({0xD1, 0x02, 0x0C})).ok());
  EXPECT_FALSE(decode_protocol_version(packet_of({0xD0, 0x00, 0x0C})).ok());  // channel 0
  EXPECT_FALSE(decode_protocol_version(packet_of({0xD1, 0x00, 0xFF, 0xFF, 0xFF, 0xFF})).ok());
}

TEST(CrtpPlatform, FirmwareVersionTag) {
  // As the firmware sends it: [0x01] and the tag's characters without a NUL.
  EXPECT_EQ(wire_bytes(encode_firmware_version_reply("2025.02")),
            (Bytes{0xD1, 0x01, '2', '0', '2', '5', '.', '0', '2'}));
  auto v = decode_firmware_version(encode_firmware_version_reply("2025.02"));
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v->tag.view(), "2025.02");
}

}  // namespace
}  // namespace hoop::io::wire
