// The downlink dispatcher: every packet kind a ground station uses, and clear errors for the
// rest. Byte layouts as in the per-port tests (derivations there).

#include "io/wire/crtp_downlink.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tests/io/wire/crtp_test_util.hpp"

namespace hoop::io::wire {
namespace {

using testing::packet_of;

template <class T>
T decoded_as(std::initializer_list<std::uint8_t> bytes) {
  auto r = decode_downlink(packet_of(bytes));
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : describe(r.error()));
  if (!r.ok()) return T{};
  EXPECT_TRUE(std::holds_alternative<T>(*r)) << "variant index " << r->index();
  return std::holds_alternative<T>(*r) ? std::get<T>(*r) : T{};
}

std::string error_of(std::initializer_list<std::uint8_t> bytes) {
  auto r = decode_downlink(packet_of(bytes));
  EXPECT_FALSE(r.ok());
  return r.ok() ? "" : describe(r.error());
}

TEST(CrtpDownlink, NullPacketsWhateverTheirPayload) {
  decoded_as<NullPacket>({0xFF});
  decoded_as<NullPacket>({0xF3});
  decoded_as<NullPacket>({0xF7, 0x01});
  decoded_as<NullPacket>({0xFF, 0x05, 0x01});  // the safelink echo
}

TEST(CrtpDownlink, EveryReplyKind) {
  EXPECT_EQ(decoded_as<ConsoleText>({0x00, 'h', 'i', '\n'}).text.view(), "hi\n");
  EXPECT_EQ(decoded_as<ParamSetReply>({0x23, 0x00, 'a', 0x00, 'b', 0x00, 0x16}).error,
            crtp_errno::kInvalid);
  EXPECT_EQ(decoded_as<ParamValueUpdated>({0x23, 0x01, 0x05, 0x00, 0x01}).id, 5);
  EXPECT_EQ(decoded_as<LogTocInfo>({0x50, 0x03, 0x0A, 0x00, 1, 2, 3, 4, 0x10, 0x80}).count, 10);
  EXPECT_EQ(decoded_as<LogTocItem>({0x50, 0x02, 0x05, 0x00, 0x07, 'p', 'm', 0, 'v', 0}).name.view(),
            "v");
  EXPECT_EQ(decoded_as<LogControlReply>({0x51, 0x08, 0x01, 0x00}).command, 0x08);
  EXPECT_EQ(decoded_as<LogData>({0x52, 0x01, 0xE8, 0x03, 0x00, 0xCD, 0xCC, 0x6C, 0x40}).block, 1);
  EXPECT_TRUE(decoded_as<SupervisorCommandReply>({0x91, 0x81, 0x01, 0x00}).success);
  EXPECT_EQ(decoded_as<SupervisorStateReply>({0x90, 0x8C, 0x02, 0x00}).value, 2);
  EXPECT_EQ(decoded_as<PlatformProtocolVersion>({0xD1, 0x00, 0x0C, 0, 0, 0}).version, 12);
  EXPECT_EQ(decoded_as<PlatformFirmwareVersion>({0xD1, 0x01, '1', '.', '0'}).tag.view(), "1.0");
  EXPECT_EQ(decoded_as<LinkEcho>({0xF0, 0x34, 0x12}).payload.size, 2);
  // The link bits of a downlink header do not matter (safelink sets bit 2).
  EXPECT_EQ(decoded_as<LogControlReply>({0x55, 0x08, 0x01, 0x00}).block, 1);
}

TEST(CrtpDownlink, UnknownPortsAndCommandsAreClearErrors) {
  EXPECT_NE(error_of({0x30, 0x00}).find("port carries nothing"), std::string::npos);
  EXPECT_NE(error_of({0x60, 0x02, 0x00, 0x01}).find("port 6"), std::string::npos);
  EXPECT_NE(error_of({0x20, 0x05}).find("set by name only"), std::string::npos);
  EXPECT_NE(error_of({0x23, 0x07}).find("value 7"), std::string::npos);
  EXPECT_NE(error_of({0x50, 0x00, 0x01}).find("not v2"), std::string::npos);
  EXPECT_NE(error_of({0x53, 0x00}).find("channel 3"), std::string::npos);
  EXPECT_NE(error_of({0xD0, 0x01}).find("version commands only"), std::string::npos);
  EXPECT_NE(error_of({0xD1, 0x02}).find("not decoded"), std::string::npos);
  EXPECT_NE(error_of({0xF1, 0x00}).find("link channel"), std::string::npos);
  EXPECT_NE(error_of({0x01, 'x'}).find("console channel"), std::string::npos);
  EXPECT_FALSE(decode_downlink(packet_of({0x50})).ok());
  EXPECT_FALSE(decode_downlink(packet_of({0x23})).ok());
  EXPECT_FALSE(decode_downlink(packet_of({0xD1})).ok());
}

TEST(CrtpDownlink, OversizedPacketIsRefused) {
  CrtpPacket p = packet_of({0x52, 0x01, 0x00, 0x00, 0x00});
  p.size = 31;  // a carrier's bug, not a real packet
  auto r = decode_downlink(p);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().detail, 31);
}

TEST(CrtpDownlink, RandomBytesNeverCrash) {
  // Every header, random payloads of every length: decoding either succeeds or says why.
  std::mt19937 rng(7);
  for (int h = 0; h < 256; ++h) {
    for (std::uint8_t size = 0; size <= kCrtpMaxPayload; ++size) {
      CrtpPacket p;
      p.header = static_cast<std::uint8_t>(h);
      p.size = size;
      for (auto& b : p.payload) b = static_cast<std::uint8_t>(rng());
      auto r = decode_downlink(p);
      if (!r.ok()) {
        EXPECT_FALSE(r.error().reason.empty());
      }
    }
  }
}

}  // namespace
}  // namespace hoop::io::wire
