// hoopsim serve's NatNet parts without sockets: --natnet and --crtp parsing, the frame
// content (read back with the daemon's own decoder, io/wire/natnet_frame.hpp), the MODELDEF and
// SERVERINFO it answers with, and the client table.

#include <arpa/inet.h>
#include <gtest/gtest.h>

#include <vector>

#include "tools/hoopsim/serve/natnet_clients.hpp"
#include "tools/hoopsim/serve/natnet_frames.hpp"
#include "tools/hoopsim/serve/serve_endpoints.hpp"

namespace hoop::tools {
namespace {

namespace wire = io::wire;

sockaddr_in address(const char* ip, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  ::inet_pton(AF_INET, ip, &a.sin_addr);
  a.sin_port = htons(port);
  return a;
}

TEST(ServeEndpoints, NatnetUnicastAndMulticast) {
  const auto u = parse_natnet_listen("127.0.0.1:1510");
  ASSERT_TRUE(u.ok()) << u.error().message;
  EXPECT_EQ(u->address, "127.0.0.1");
  EXPECT_EQ(u->port, 1510);
  EXPECT_EQ(u->data_port(), 1511);
  EXPECT_FALSE(u->multicast);
  EXPECT_EQ(ntohl(u->ip.s_addr), 0x7F000001u);

  const auto m = parse_natnet_listen("239.255.42.99:1510");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_TRUE(m->multicast);
  EXPECT_FALSE(parse_natnet_listen("223.255.255.255:1510")->multicast);
  EXPECT_TRUE(parse_natnet_listen("224.0.0.1:0")->multicast);
}

TEST(ServeEndpoints, NatnetErrorsQuoteTheInput) {
  const auto no_port = parse_natnet_listen("127.0.0.1");
  ASSERT_FALSE(no_port.ok());
  EXPECT_NE(no_port.error().message.find("'127.0.0.1'"), std::string::npos);
  const auto bad_host = parse_natnet_listen("localhost:1510");
  ASSERT_FALSE(bad_host.ok());
  EXPECT_NE(bad_host.error().message.find("'localhost'"), std::string::npos);
  // 65535 leaves no data port above it.
  const auto too_high = parse_natnet_listen("127.0.0.1:65535");
  ASSERT_FALSE(too_high.ok());
  EXPECT_NE(too_high.error().message.find("'65535'"), std::string::npos);
  EXPECT_FALSE(parse_natnet_listen("127.0.0.1:15x0").ok());
  EXPECT_FALSE(parse_natnet_listen("127.0.0.1:").ok());
}

TEST(ServeEndpoints, CrtpIsAUdpUri) {
  const auto ok = parse_crtp_listen("udp://127.0.0.1:19850");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->host, "127.0.0.1");
  EXPECT_EQ(ok->port, 19850);
  const auto radio = parse_crtp_listen("radio://0/80/2M");
  ASSERT_FALSE(radio.ok());
  EXPECT_NE(radio.error().message.find("udp://HOST:PORT"), std::string::npos);
  EXPECT_FALSE(parse_crtp_listen("udp://127.0.0.1").ok());
}

TEST(ServedBodies, NamesAndIds) {
  const auto named = served_bodies("cf1", "hoop");
  ASSERT_TRUE(named.ok());
  EXPECT_EQ(named->quad_id, 1);
  EXPECT_EQ(named->hoop_id, 2);
  EXPECT_EQ(named->quad_name, "cf1");
  EXPECT_EQ(named->hoop_name, "hoop");

  // A numeric spec is the streaming id; a named body moves off an id a numbered one took.
  const auto numbered = served_bodies("2", "ring");
  ASSERT_TRUE(numbered.ok());
  EXPECT_EQ(numbered->quad_id, 2);
  EXPECT_EQ(numbered->hoop_id, 3);
  EXPECT_EQ(numbered->quad_name, "quad");

  EXPECT_FALSE(served_bodies("5", "5").ok());
  EXPECT_FALSE(served_bodies("cf1", "cf1").ok());
  EXPECT_FALSE(served_bodies("cf1", "").ok());
}

TEST(NatnetFrames, FrameReadsBackInTheDaemonsDecoder) {
  flight::MocapFrame f;
  f.capture_time = 1.25;
  f.quad.valid = true;
  f.quad.position = {-1.0, 0.5, 2.0};
  f.quad.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  f.hoop.valid = false;  // dropped by the cameras
  f.hoop.position = {0.1, 0.2, 1.1};
  const ServedBodies served = *served_bodies("cf1", "hoop");
  FrameStamps stamps;
  stamps.frame_number = 42;
  stamps.capture_ns = 5'000'000'000;
  stamps.transmit_ns = 5'006'000'000;  // 6 ms of mocap latency
  stamps.timestamp_s = 1.25;
  std::array<wire::NatnetRigidBody, 2> bodies{};
  const auto content = frame_content(f, served, stamps, bodies);
  std::vector<std::uint8_t> bytes(1024);
  const auto n = wire::encode_frame(content, kServeNatnetVersion, bytes);
  ASSERT_TRUE(n.ok()) << n.error().message;
  bytes.resize(*n);

  wire::NatnetFrame out;
  const auto status = wire::decode_frame(bytes, {4, 1}, out);
  ASSERT_TRUE(status.ok());
  EXPECT_EQ(out.trailing_bytes, 0u);
  EXPECT_EQ(out.frame_number, 42);
  ASSERT_EQ(out.body_count(), 2u);
  const auto& quad = out.bodies()[0];
  EXPECT_EQ(quad.id, 1);
  EXPECT_TRUE(quad.tracking_valid());
  EXPECT_FLOAT_EQ(quad.position.x, -1.0f);
  EXPECT_FLOAT_EQ(quad.position.y, 0.5f);
  EXPECT_FLOAT_EQ(quad.position.z, 2.0f);
  EXPECT_NEAR(quad.orientation.z, std::sin(0.15), 1e-6);
  EXPECT_NEAR(quad.orientation.w, std::cos(0.15), 1e-6);
  const auto& hoop = out.bodies()[1];
  EXPECT_EQ(hoop.id, 2);
  EXPECT_FALSE(hoop.tracking_valid());
  EXPECT_EQ(out.camera_mid_exposure, 5'000'000'000u);
  EXPECT_EQ(out.transmit, 5'006'000'000u);
  // What natnet_source.cpp computes as Motive's latency, at SERVERINFO's clock.
  EXPECT_DOUBLE_EQ(static_cast<double>(out.transmit - out.camera_mid_exposure) /
                       static_cast<double>(kServeClockHz),
                   0.006);
  EXPECT_DOUBLE_EQ(out.timestamp, 1.25);
  EXPECT_EQ(out.params, 0);
}

TEST(NatnetFrames, ModelDefNamesBothBodies) {
  const auto descriptions = model_descriptions(*served_bodies("cf7", "ring"));
  std::vector<std::uint8_t> bytes(4096);
  const auto n = wire::encode_modeldef(descriptions, kServeNatnetVersion, bytes);
  ASSERT_TRUE(n.ok());
  bytes.resize(*n);
  auto model = std::make_unique<wire::NatnetModelDef>();
  ASSERT_TRUE(wire::decode_modeldef(bytes, {4, 1}, *model).ok());
  ASSERT_NE(model->find("cf7"), nullptr);
  EXPECT_EQ(model->find("cf7")->id, 1);
  ASSERT_NE(model->find("ring"), nullptr);
  EXPECT_EQ(model->find("ring")->id, 2);
}

TEST(NatnetFrames, ServerInfoSaysNatnet41AndTheClock) {
  const auto unicast =
      wire::encode_server_info(server_info(*parse_natnet_listen("127.0.0.1:1600")));
  const auto u = wire::decode_server_info(unicast);
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u->app_name.view(), "hoopsim");
  EXPECT_EQ(u->version(), (wire::NatnetVersion{4, 1}));
  ASSERT_TRUE(u->has_connection_info);
  EXPECT_EQ(u->high_res_clock_frequency, 1'000'000'000u);
  EXPECT_EQ(u->data_port, 1601);
  EXPECT_FALSE(u->multicast);

  const auto group =
      wire::encode_server_info(server_info(*parse_natnet_listen("239.255.42.99:1510")));
  const auto m = wire::decode_server_info(group);
  ASSERT_TRUE(m.ok());
  EXPECT_TRUE(m->multicast);
  EXPECT_EQ(m->multicast_group, (std::array<std::uint8_t, 4>{239, 255, 42, 99}));
  EXPECT_EQ(m->data_port, 1511);
}

TEST(NatnetClients, ConnectKeepAliveDisconnectAndExpiry) {
  NatnetClients clients(10.0);
  const auto a = address("127.0.0.1", 4000), b = address("127.0.0.1", 4001);
  EXPECT_FALSE(clients.heard(a, 0.0));  // KEEPALIVE before CONNECT: no client
  EXPECT_TRUE(clients.connect(a, 0.0));
  EXPECT_FALSE(clients.connect(a, 1.0));  // again: the same client
  EXPECT_TRUE(clients.connect(b, 1.0));
  EXPECT_EQ(clients.size(), 2u);
  EXPECT_TRUE(clients.heard(a, 9.0));
  // b silent since 1.0: gone after 11.0; a heard at 9.0 stays.
  EXPECT_TRUE(clients.expire(11.0).empty());
  const auto gone = clients.expire(11.5);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(to_text(gone[0]), "127.0.0.1:4001");
  EXPECT_EQ(clients.size(), 1u);
  EXPECT_FALSE(clients.disconnect(b));
  EXPECT_TRUE(clients.disconnect(a));
  EXPECT_EQ(clients.size(), 0u);
}

}  // namespace
}  // namespace hoop::tools
