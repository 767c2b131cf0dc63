// NatNet header, SERVERINFO and the client's requests, against bytes laid out by hand.

#include "io/wire/natnet_message.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/io/wire/natnet_golden_frames.hpp"

namespace hoop::io::wire {
namespace {

using Bytes = std::vector<std::uint8_t>;

// SERVERINFO as Motive 3.1 sends it: header (id 1, 279 bytes), "Motive" in a 256-byte field,
// app version 3.1.0.0, NatNet 4.1.0.0, a 10 MHz clock, data port 1511, multicast to
// 239.255.42.99.
Bytes motive_server_info() {
  Bytes b = {NN_U16(1), NN_U16(279)};
  const std::string name = "Motive";
  b.insert(b.end(), name.begin(), name.end());
  b.resize(4 + 256, 0);                     // NUL and padding to 256
  b.insert(b.end(), {3, 1, 0, 0});          // app version
  b.insert(b.end(), {4, 1, 0, 0});          // NatNet version
  b.insert(b.end(), {NN_U64(10'000'000)});  // clock, ticks per second
  b.insert(b.end(), {NN_U16(1511)});        // data port
  b.push_back(1);                           // multicast
  b.insert(b.end(), {239, 255, 42, 99});    // group
  return b;
}

TEST(NatnetHeader, ReadsIdAndSizeAndIgnoresBytesAfterThePayload) {
  const Bytes b = {NN_U16(10), NN_U16(2), 0xAA, 0xBB, 0xCC};
  const auto h = decode_header(b);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->message_id, 10);
  EXPECT_EQ(h->payload_bytes, 2);
  const auto short_one = decode_header(Bytes{NN_U16(7)});
  ASSERT_FALSE(short_one);
  EXPECT_EQ(short_one.error().to_string(),
            "NatNet header: n_data_bytes at byte 2 needs 2 bytes, 0 left");
}

TEST(NatnetServerInfo, DecodesMotivesAndEncodesTheSameBytes) {
  const Bytes golden = motive_server_info();
  ASSERT_EQ(golden.size(), 4u + 279u);
  const auto info = decode_server_info(golden);
  ASSERT_TRUE(info) << info.error().to_string();
  EXPECT_EQ(info->app_name.view(), "Motive");
  EXPECT_EQ(info->app_version, (std::array<std::uint8_t, 4>{3, 1, 0, 0}));
  EXPECT_EQ(info->version(), (NatnetVersion{4, 1}));
  EXPECT_TRUE(info->has_connection_info);
  EXPECT_EQ(info->high_res_clock_frequency, 10'000'000u);
  EXPECT_EQ(info->data_port, 1511);
  EXPECT_TRUE(info->multicast);
  EXPECT_EQ(info->multicast_group, (std::array<std::uint8_t, 4>{239, 255, 42, 99}));
  const auto encoded = encode_server_info(*info);
  EXPECT_EQ(Bytes(encoded.begin(), encoded.end()), golden);
}

TEST(NatnetServerInfo, ANatNet2ServerStopsAfterTheVersions) {
  Bytes b = motive_server_info();
  b.resize(4 + 264);
  b[2] = NN_B(264, 0);
  b[3] = NN_B(264, 1);
  const auto info = decode_server_info(b);
  ASSERT_TRUE(info) << info.error().to_string();
  EXPECT_FALSE(info->has_connection_info);
  EXPECT_EQ(info->high_res_clock_frequency, 0u);
}

TEST(NatnetServerInfo, RefusesTruncationsAndAnUnterminatedName) {
  Bytes b = motive_server_info();
  b.resize(4 + 270);
  b[2] = NN_B(270, 0);
  b[3] = NN_B(270, 1);
  auto info = decode_server_info(b);
  ASSERT_FALSE(info);
  EXPECT_EQ(info.error().to_string(),
            "NatNet SERVERINFO: high_res_clock_frequency at byte 268 needs 8 bytes, 6 left");
  b = motive_server_info();
  std::fill(b.begin() + 4, b.begin() + 4 + 256, 'x');
  info = decode_server_info(b);
  ASSERT_FALSE(info);
  EXPECT_EQ(info.error().to_string(),
            "NatNet SERVERINFO: app name at byte 4 has no terminating NUL (256 bytes left)");
  b = motive_server_info();
  b[0] = 7;
  info = decode_server_info(b);
  ASSERT_FALSE(info);
  EXPECT_EQ(info.error().to_string(), "NatNet SERVERINFO: message id 7 at byte 0, expected 1");
}

TEST(NatnetRequests, ConnectCarriesTheSenderAndAsksForTheServersOwnBitstream) {
  const auto c = encode_connect("hoopd", {0, 1, 0, 0});
  Bytes expected = {NN_U16(0), NN_U16(270)};  // CONNECT, 270 bytes
  const std::string name = "hoopd";
  expected.insert(expected.end(), name.begin(), name.end());
  expected.resize(4 + 256, 0);                    // name field
  expected.insert(expected.end(), {0, 1, 0, 0});  // app version
  expected.insert(expected.end(), {0, 0, 0, 0});  // NatNet library version: none
  expected.push_back(0);                          // subscribed data only: no
  expected.insert(expected.end(), {0, 0, 0, 0});  // bitstream version: the server's
  expected.push_back(0);                          // closing NUL
  EXPECT_EQ(Bytes(c.begin(), c.end()), expected);
}

TEST(NatnetRequests, PayloadlessRequestsAreTheirHeader) {
  const auto k = encode_request(NatnetMessage::kKeepAlive);
  EXPECT_EQ(Bytes(k.begin(), k.end()), (Bytes{10, 0, 0, 0}));
  const auto m = encode_request(NatnetMessage::kRequestModelDef);
  EXPECT_EQ(Bytes(m.begin(), m.end()), (Bytes{4, 0, 0, 0}));
}

}  // namespace
}  // namespace hoop::io::wire
