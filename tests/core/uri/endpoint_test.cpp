#include "core/uri/endpoint.hpp"

#include <gtest/gtest.h>

namespace hoop::uri {
namespace {

TEST(LinkUri, RadioInCflibForm) {
  auto r = parse_link_uri("radio://0/80/2M/E7E7E7E7E7");
  ASSERT_TRUE(r) << r.error().message;
  const auto& radio = std::get<RadioEndpoint>(*r);
  EXPECT_EQ(radio.dongle, 0);
  EXPECT_EQ(radio.channel, 80);
  EXPECT_EQ(radio.rate, RadioRate::k2M);
  EXPECT_EQ(radio.address, 0xE7E7E7E7E7u);
  EXPECT_EQ(scheme_name(*r), "radio");

  auto short_form = parse_link_uri("radio://1/10/250K");
  ASSERT_TRUE(short_form);
  EXPECT_EQ(std::get<RadioEndpoint>(*short_form).rate, RadioRate::k250K);
  EXPECT_EQ(std::get<RadioEndpoint>(*short_form).address, 0xE7E7E7E7E7u);
}

TEST(LinkUri, UdpAndCanAndSim) {
  auto udp = parse_link_uri("udp://127.0.0.1:19850");
  ASSERT_TRUE(udp);
  EXPECT_EQ(std::get<UdpEndpoint>(*udp), (UdpEndpoint{"127.0.0.1", 19850}));
  auto can = parse_link_uri("can://can0?id=0x120&fd=1");
  ASSERT_TRUE(can);
  EXPECT_EQ(std::get<CanEndpoint>(*can), (CanEndpoint{"can0", 0x120, true}));
  EXPECT_TRUE(std::holds_alternative<SimEndpoint>(parse_link_uri("sim://").value()));
}

TEST(MocapUri, NatnetMulticastUnicastAndDds) {
  auto multicast = parse_mocap_uri("natnet://239.255.42.99:1511?server=10.0.0.5&up=y");
  ASSERT_TRUE(multicast) << multicast.error().message;
  const auto& m = std::get<NatnetEndpoint>(*multicast);
  EXPECT_TRUE(m.multicast);
  EXPECT_EQ(m.server, "10.0.0.5");
  EXPECT_EQ(m.up, UpAxis::kY);

  auto unicast = parse_mocap_uri("natnet://motive.lab");
  ASSERT_TRUE(unicast);
  const auto& u = std::get<NatnetEndpoint>(*unicast);
  EXPECT_FALSE(u.multicast);
  EXPECT_EQ(u.server, "motive.lab");
  EXPECT_EQ(u.port, 1511);
  EXPECT_EQ(u.command_port, 1510);
  auto elsewhere = parse_mocap_uri("natnet://127.0.0.1:31511?cmd=31510");
  ASSERT_TRUE(elsewhere) << elsewhere.error().message;
  EXPECT_EQ(std::get<NatnetEndpoint>(*elsewhere).command_port, 31510);

  auto dds = parse_mocap_uri("dds://rt/poses?domain=3&type=pose_stamped");
  ASSERT_TRUE(dds);
  EXPECT_EQ(std::get<DdsEndpoint>(*dds), (DdsEndpoint{"rt/poses", 3, DdsPoseType::kPoseStamped}));
}

struct BadUri {
  bool mocap;
  const char* text;
  const char* message;
  friend void PrintTo(const BadUri& c, std::ostream* os) { *os << c.text; }
};

class BadUriTest : public ::testing::TestWithParam<BadUri> {};

TEST_P(BadUriTest, IsRefusedWithAMessageSayingWhy) {
  const BadUri& c = GetParam();
  const std::string error =
      c.mocap ? parse_mocap_uri(c.text).error().message : parse_link_uri(c.text).error().message;
  EXPECT_EQ(error, c.message);
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadUriTest,
    ::testing::Values(
        BadUri{false, "radio://0/200/2M",
               "expected a radio channel 0..125, found '200' in 'radio://0/200/2M'"},
        BadUri{false, "radio://0/80/3M",
               "expected a data rate 250K, 1M or 2M, found '3M' in 'radio://0/80/3M'"},
        BadUri{false, "radio://0/80/2M/E7E7",
               "expected a 10-hex-digit address such as E7E7E7E7E7, found 'E7E7' in "
               "'radio://0/80/2M/E7E7'"},
        BadUri{false, "radio://0/80",
               "expected radio://DONGLE/CHANNEL/RATE[/ADDRESS] in 'radio://0/80'"},
        BadUri{false, "udp://localhost", "expected HOST:PORT, found no port in 'udp://localhost'"},
        BadUri{false, "udp://localhost:70000",
               "expected a port 1..65535, found '70000' in 'udp://localhost:70000'"},
        BadUri{false, "can://can0", "can:// needs id=CAN_ID (e.g. id=0x100) in 'can://can0'"},
        BadUri{false, "can://can0?id=0x100&fd=2",
               "expected fd=0 or fd=1, found '2' in 'can://can0?id=0x100&fd=2'"},
        BadUri{false, "serial://ttyUSB0",
               "expected a link URI scheme sim://, radio://, udp:// or can://, found 'serial://' "
               "in 'serial://ttyUSB0'"},
        BadUri{false, "sim://x", "sim:// takes no host, path or query in 'sim://x'"},
        BadUri{false, "E7E7E7E7E7", "expected SCHEME://..., found no scheme in 'E7E7E7E7E7'"},
        BadUri{true, "natnet://239.255.42.99",
               "multicast natnet:// needs server=HOST (Motive's address, for commands) in "
               "'natnet://239.255.42.99'"},
        BadUri{true, "natnet://10.0.0.5?up=x",
               "expected up=z or up=y, found 'x' in 'natnet://10.0.0.5?up=x'"},
        BadUri{true, "natnet://10.0.0.5?speed=1",
               "unknown query key 'speed' for natnet:// (known: server, cmd, iface, up) in "
               "'natnet://10.0.0.5?speed=1'"},
        BadUri{true, "natnet://10.0.0.5?cmd=0",
               "expected cmd=PORT 1..65535, found '0' in 'natnet://10.0.0.5?cmd=0'"},
        BadUri{true, "dds://rt/poses?domain=999",
               "expected domain=0..232, found '999' in 'dds://rt/poses?domain=999'"},
        BadUri{true, "dds://rt/poses?domain=1&domain=2",
               "query key 'domain' given twice in 'dds://rt/poses?domain=1&domain=2'"}));

}  // namespace
}  // namespace hoop::uri
