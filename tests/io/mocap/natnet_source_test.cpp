// The natnet:// source against a fake Motive over 127.0.0.1: the unicast handshake, bodies
// by name and by id, tracking and Y-up, out-of-order and malformed datagrams, keepalives,
// model changes, no SERVERINFO, multicast on loopback, and the set-up errors.

#include "io/mocap/natnet_source.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include "tests/counting_allocator.hpp"
#include "tests/free_ports.hpp"
#include "tests/io/mocap/fake_motive.hpp"

namespace hoop::io {
namespace {

using testing::FakeMotive;
using testing::frame_datagram;
using testing::tracked;
using wire::NatnetRigidBody;
using wire::NatnetVersion;

using hoop::testing::free_udp_port;

// Linux turns on receive timestamps for the whole host a moment after the first socket asks
// (a deferred static key), and off again when the last one closes; datagrams in between are
// stamped when read. The arrival-order test needs them stamped on arrival, so a socket holds
// them on for the whole run, once they are seen to work.
class KernelTimestamps : public ::testing::Environment {
 public:
  void SetUp() override {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    const int on = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    std::vector<std::uint8_t> buffer(64);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      ::sendto(fd_, buffer.data(), 1, 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
      const std::int64_t sent = monotonic_ns();
      while (monotonic_ns() - sent < 1'000'000) {
      }
      const auto got = natnet_net::receive_datagram(fd_, buffer);
      if (got && got->receive_ns < sent + 500'000) return;  // stamped on arrival
    }
  }
  void TearDown() override { ::close(fd_); }

 private:
  int fd_ = -1;
};
[[maybe_unused]] const auto* const kTimestamps =
    ::testing::AddGlobalTestEnvironment(new KernelTimestamps);

class NatnetSourceTest : public ::testing::Test {
 protected:
  // Opens a unicast source on the fake (data port: a free one) and waits for its answers.
  std::unique_ptr<NatnetSource> open_unicast(FakeMotive& motive, NatnetBodies bodies,
                                             uri::UpAxis up = uri::UpAxis::kZ,
                                             double retry_interval_s = 1.0) {
    uri::NatnetEndpoint e;
    e.host = "127.0.0.1";
    e.multicast = false;
    e.port = free_udp_port();
    e.up = up;
    auto options = options_for(motive);
    options.retry_interval_s = retry_interval_s;
    auto source = open_natnet_source(e, bodies, time_base, options);
    EXPECT_TRUE(source) << (source ? "" : source.error().message);
    if (!source) return nullptr;
    EXPECT_TRUE(
        motive.wait_until([&] { return motive.connects >= 1 && motive.model_requests >= 1; }));
    return std::move(source).value();
  }

  NatnetOptions options_for(const FakeMotive& motive) {
    NatnetOptions o;
    o.command_port = motive.command_port();
    o.log = [this](NatnetLogLevel, std::string_view line) {
      std::lock_guard lock(log_mutex);
      log.emplace_back(line);
    };
    return o;
  }

  bool logged(const std::string& part) {
    std::lock_guard lock(log_mutex);
    for (const auto& line : log) {
      if (line.find(part) != std::string::npos) return true;
    }
    return false;
  }

  TimeBase time_base{monotonic_ns() - 5'000'000'000};  // daemon time 5 s at the start
  std::mutex log_mutex;
  std::vector<std::string> log;
};

TEST_F(NatnetSourceTest, UnicastConnectsMapsNamesAndDeliversFrames) {
  FakeMotive motive({.version = {4, 1}});
  motive.set_bodies({{"cf1", 3}, {"hoop", 5}});
  auto source = open_unicast(motive, {"cf1", "hoop"});
  ASSERT_TRUE(source);
  const NatnetRigidBody bodies[] = {tracked(5, {0.0f, 1.0f, 2.0f}), tracked(3, {1.0f, 2.0f, 0.5f})};
  const double sent = time_base.seconds(monotonic_ns());
  motive.send_to_client(frame_datagram({4, 1}, 100, bodies));
  const auto frame = source->receive(2.0);
  const double got = time_base.seconds(monotonic_ns());
  ASSERT_TRUE(frame);
  ASSERT_TRUE(frame->quad.valid);
  EXPECT_TRUE(frame->quad.position.isApprox(Eigen::Vector3d(1.0, 2.0, 0.5)));
  EXPECT_TRUE(frame->quad.attitude.isApprox(Eigen::Quaterniond::Identity()));
  ASSERT_TRUE(frame->hoop.valid);
  EXPECT_TRUE(frame->hoop.position.isApprox(Eigen::Vector3d(0.0, 1.0, 2.0)));
  // Arrival, in daemon seconds, less Motive's 4 ms (transmit - mid-exposure at 1 MHz).
  EXPECT_GE(frame->capture_time + 0.004, sent - 1e-6);
  EXPECT_LE(frame->capture_time + 0.004, got + 1e-6);
  const auto stats = source->natnet_stats();
  EXPECT_EQ(stats.frames, 1u);
  EXPECT_EQ(stats.server_infos, 1u);
  EXPECT_EQ(stats.model_defs, 1u);
  EXPECT_EQ(stats.version, (NatnetVersion{4, 1}));
  EXPECT_EQ(stats.version_source, NatnetVersionSource::kServer);
  EXPECT_EQ(stats.quad.id, 3);
  EXPECT_EQ(stats.hoop.id, 5);
  EXPECT_DOUBLE_EQ(stats.last_latency_s, 0.004);
  EXPECT_EQ(stats.last_frame_number, 100);
  EXPECT_GT(stats.bytes, 0u);
  EXPECT_EQ(source->stats().frames, 1u);
  EXPECT_TRUE(logged("Motive 3.1 streams NatNet 4.1, unicast"));
}

TEST_F(NatnetSourceTest, ReceivingFramesAllocatesNothing) {
  FakeMotive motive({.version = {4, 1}});
  motive.set_bodies({{"cf1", 3}, {"hoop", 5}});
  auto source = open_unicast(motive, {"cf1", "hoop"});
  ASSERT_TRUE(source);
  const NatnetRigidBody bodies[] = {tracked(3, {}), tracked(5, {})};
  std::vector<std::vector<std::uint8_t>> frames;
  for (int i = 0; i < 6; ++i) frames.push_back(frame_datagram({4, 1}, i, bodies));
  motive.send_to_client(frames[0]);
  ASSERT_TRUE(source->receive(2.0));  // the handshake's replies, and their log lines, first
  for (int i = 1; i < 6; ++i) motive.send_to_client(frames[static_cast<std::size_t>(i)]);
  for (int i = 1; i < 6; ++i) {
    const std::size_t before = hoop::testing::thread_allocation_count();
    const auto frame = source->receive(2.0);
    EXPECT_EQ(hoop::testing::thread_allocation_count(), before) << "frame " << i;
    ASSERT_TRUE(frame);
    EXPECT_TRUE(frame->quad.valid);
  }
}

std::int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

TEST_F(NatnetSourceTest, WaitingForFramesSleepsInsteadOfSpinning) {
  FakeMotive motive({});
  // Retries due at once: once answered, they must not keep the wait from sleeping.
  auto source = open_unicast(motive, {"3", ""}, uri::UpAxis::kZ, 0.001);
  ASSERT_TRUE(source);
  motive.send_to_client(frame_datagram({4, 1}, 1, {}));
  ASSERT_TRUE(source->receive(2.0));  // handshake done
  const std::int64_t cpu = thread_cpu_ns();
  const std::int64_t wall = monotonic_ns();
  EXPECT_FALSE(source->receive(0.3));
  EXPECT_GE(monotonic_ns() - wall, 300'000'000);
  EXPECT_LT(thread_cpu_ns() - cpu, 30'000'000);  // 10% of the wait at most
}

TEST_F(NatnetSourceTest, SendsKeepalivesWithinTheInterval) {
  FakeMotive motive({});
  uri::NatnetEndpoint e;
  e.host = "127.0.0.1";
  e.multicast = false;
  e.port = free_udp_port();
  auto options = options_for(motive);
  options.keepalive_interval_s = 0.1;
  auto source = open_natnet_source(e, {"1", ""}, time_base, options);
  ASSERT_TRUE(source) << source.error().message;
  const auto start = std::chrono::steady_clock::now();
  while (motive.keepalives < 2 &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(2)) {
    (*source)->receive(0.02);
  }
  EXPECT_GE(motive.keepalives, 2);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(1000));
  EXPECT_GE((*source)->natnet_stats().keepalives_sent, 2u);
  source.value().reset();  // the destructor says goodbye
  EXPECT_TRUE(motive.wait_until([&] { return motive.disconnects >= 1; }));
}

TEST_F(NatnetSourceTest, BodiesByIdNeedNoModel) {
  FakeMotive motive({.answer_model_requests = false});
  auto source = open_unicast(motive, {"3", "5"});
  ASSERT_TRUE(source);
  const NatnetRigidBody bodies[] = {tracked(3, {1.0f, 0.0f, 0.0f}), tracked(5, {0.0f, 1.0f, 0.0f})};
  motive.send_to_client(frame_datagram({4, 1}, 1, bodies));
  const auto frame = source->receive(2.0);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->quad.valid);
  EXPECT_TRUE(frame->hoop.valid);
  EXPECT_EQ(source->natnet_stats().quad.id, 3);
  EXPECT_EQ(source->natnet_stats().model_defs, 0u);
}

TEST_F(NatnetSourceTest, UntrackedAndAbsentBodiesAreInvalid) {
  FakeMotive motive({});
  auto source = open_unicast(motive, {"3", "5"});
  ASSERT_TRUE(source);
  NatnetRigidBody lost = tracked(3, {1.0f, 0.0f, 0.0f});
  lost.params = 0;  // Motive lost it in this frame
  motive.send_to_client(frame_datagram({4, 1}, 1, {&lost, 1}));
  const auto frame = source->receive(2.0);
  ASSERT_TRUE(frame);
  EXPECT_FALSE(frame->quad.valid);
  EXPECT_FALSE(frame->hoop.valid);
  const auto stats = source->natnet_stats();
  EXPECT_EQ(stats.quad.untracked, 1u);
  EXPECT_EQ(stats.quad.missing, 0u);
  EXPECT_EQ(stats.hoop.missing, 1u);
}

TEST_F(NatnetSourceTest, EveryFrameInArrivalOrderWithOutOfOrderOnesCountedLate) {
  FakeMotive motive({});
  auto source = open_unicast(motive, {"3", ""});
  ASSERT_TRUE(source);
  const NatnetRigidBody body = tracked(3, {});
  // 10 and 12 on the command socket, 11 on the data port, then 9 (late): in the order sent.
  motive.send_to_client(frame_datagram({4, 1}, 10, {&body, 1}));
  motive.send_to_port(source->data_port(), frame_datagram({4, 1}, 11, {&body, 1}));
  motive.send_to_client(frame_datagram({4, 1}, 12, {&body, 1}));
  motive.send_to_client(frame_datagram({4, 1}, 9, {&body, 1}));
  std::vector<std::int32_t> numbers;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(source->receive(2.0));
    numbers.push_back(source->natnet_stats().last_frame_number);
  }
  EXPECT_EQ(numbers, (std::vector<std::int32_t>{10, 11, 12, 9}));
  EXPECT_EQ(source->stats().late, 1u);
  EXPECT_EQ(source->stats().frames, 4u);
}

TEST_F(NatnetSourceTest, MalformedDatagramsAreCountedAndSkipped) {
  FakeMotive motive({});
  auto source = open_unicast(motive, {"3", ""});
  ASSERT_TRUE(source);
  const NatnetRigidBody body = tracked(3, {});
  auto bad = frame_datagram({4, 1}, 1, {&body, 1});
  bad[24] = 0xFD;  // rigid body count (byte 24) -3
  bad[25] = bad[26] = bad[27] = 0xFF;
  motive.send_to_client(bad);
  motive.send_to_client(std::vector<std::uint8_t>{7, 0});  // not even a header
  motive.send_to_client(frame_datagram({4, 1}, 2, {&body, 1}));
  const auto frame = source->receive(2.0);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->quad.valid);
  const auto stats = source->natnet_stats();
  EXPECT_EQ(stats.malformed, 2u);
  EXPECT_EQ(stats.frames, 1u);
  EXPECT_EQ(stats.last_frame_number, 2);
  EXPECT_TRUE(logged("NatNet frame: rigid body count -3 at byte 24"));
}

TEST_F(NatnetSourceTest, ConvertsYUpToZUp) {
  FakeMotive motive({});
  auto source = open_unicast(motive, {"3", ""}, uri::UpAxis::kY);
  ASSERT_TRUE(source);
  NatnetRigidBody body = tracked(3, {1.0f, 2.0f, 3.0f});
  const float s = std::sqrt(0.5f);
  body.orientation = {0.0f, s, 0.0f, s};  // 90 degrees about Motive's up (y)
  motive.send_to_client(frame_datagram({4, 1}, 1, {&body, 1}));
  const auto frame = source->receive(2.0);
  ASSERT_TRUE(frame);
  ASSERT_TRUE(frame->quad.valid);
  EXPECT_TRUE(frame->quad.position.isApprox(Eigen::Vector3d(1.0, -3.0, 2.0)));
  const Eigen::Quaterniond about_z(
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(frame->quad.attitude.isApprox(about_z, 1e-6));
}

TEST_F(NatnetSourceTest, ANameNotInTheModelIsReportedAndRemapsWhenTheModelChanges) {
  FakeMotive motive({.version = {4, 2}});
  motive.set_bodies({{"hoop", 5}});
  auto source = open_unicast(motive, {"cf1", "hoop"});
  ASSERT_TRUE(source);
  const NatnetRigidBody bodies[] = {tracked(5, {}), tracked(8, {1.0f, 1.0f, 1.0f})};
  motive.send_to_client(frame_datagram({4, 2}, 1, bodies));
  auto frame = source->receive(2.0);
  ASSERT_TRUE(frame);
  EXPECT_FALSE(frame->quad.valid);
  EXPECT_TRUE(frame->hoop.valid);
  EXPECT_TRUE(logged("the quad body 'cf1' is not among Motive's rigid bodies: hoop (5)"));
  EXPECT_EQ(source->natnet_stats().quad.missing, 1u);

  // cf1 is added in Motive: the next frame says the model changed, the source asks again.
  motive.set_bodies({{"hoop", 5}, {"cf1", 8}});
  const int asked = motive.model_requests;
  motive.send_to_client(frame_datagram({4, 2}, 2, bodies, /*params: model changed*/ 2));
  ASSERT_TRUE(source->receive(2.0));
  ASSERT_TRUE(motive.wait_until([&] { return motive.model_requests > asked; }));
  motive.send_to_client(frame_datagram({4, 2}, 3, bodies));
  frame = source->receive(2.0);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->quad.valid);
  EXPECT_TRUE(frame->quad.position.isApprox(Eigen::Vector3d(1.0, 1.0, 1.0)));
  EXPECT_EQ(source->natnet_stats().quad.id, 8);
}

TEST_F(NatnetSourceTest, WithoutServerInfoFramesAreDecodedInTheLayoutTheyParseAs) {
  FakeMotive motive({.answer_connect = false, .answer_model_requests = false});
  uri::NatnetEndpoint e;
  e.host = "127.0.0.1";
  e.multicast = false;
  e.port = free_udp_port();
  auto options = options_for(motive);
  options.server_info_timeout_s = 0.05;
  options.retry_interval_s = 0.05;
  auto opened = open_natnet_source(e, {"3", ""}, time_base, options);
  ASSERT_TRUE(opened) << opened.error().message;
  auto& source = *opened;
  const NatnetRigidBody body = tracked(3, {});
  motive.send_to_port(source->data_port(), frame_datagram({3, 1}, 1, {&body, 1}));
  auto frame = source->receive(2.0);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->quad.valid);
  auto stats = source->natnet_stats();
  EXPECT_EQ(stats.version, (NatnetVersion{3, 0}));
  EXPECT_EQ(stats.version_source, NatnetVersionSource::kInferred);
  EXPECT_EQ(stats.last_latency_s, 0.0);  // no clock frequency without SERVERINFO
  // The stream turns out to be 4.1: the next frame re-infers.
  motive.send_to_port(source->data_port(), frame_datagram({4, 1}, 2, {&body, 1}));
  frame = source->receive(2.0);
  ASSERT_TRUE(frame);
  EXPECT_EQ(source->natnet_stats().version, (NatnetVersion{4, 1}));
  EXPECT_EQ(source->natnet_stats().malformed, 0u);
  const auto start = std::chrono::steady_clock::now();
  while ((!logged("no SERVERINFO from 127.0.0.1:") || motive.connects < 2) &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(2)) {
    source->receive(0.02);
  }
  EXPECT_TRUE(logged("no SERVERINFO from 127.0.0.1:"));
  EXPECT_GE(motive.connects, 2);  // CONNECT is re-sent until answered
}

TEST_F(NatnetSourceTest, MulticastOnLoopbackOrTheClearReason) {
  FakeMotive motive({.multicast = true});
  motive.set_bodies({{"cf1", 4}});
  uri::NatnetEndpoint e;
  e.host = "239.255.42.99";
  e.port = free_udp_port();
  e.multicast = true;
  e.server = "127.0.0.1";
  e.iface = "127.0.0.1";
  auto opened = open_natnet_source(e, {"cf1", ""}, time_base, options_for(motive));
  if (!opened) {
    // A kernel without multicast on loopback must say so plainly.
    EXPECT_NE(opened.error().message.find("cannot join the NatNet multicast group 239.255.42.99 "
                                          "on iface 127.0.0.1: "),
              std::string::npos)
        << opened.error().message;
    return;
  }
  auto& source = *opened;
  ASSERT_TRUE(
      motive.wait_until([&] { return motive.connects >= 1 && motive.model_requests >= 1; }));
  const NatnetRigidBody body = tracked(4, {0.5f, 0.5f, 0.5f});
  motive.send_to_group("239.255.42.99", e.port, frame_datagram({4, 1}, 7, {&body, 1}));
  const auto frame = source->receive(2.0);
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->quad.valid);
  EXPECT_EQ(source->natnet_stats().quad.id, 4);
  EXPECT_EQ(source->natnet_stats().keepalives_sent, 0u);  // multicast needs none
}

TEST_F(NatnetSourceTest, SetUpErrorsSayWhatFailed) {
  FakeMotive motive({});
  uri::NatnetEndpoint e;
  e.host = "127.0.0.1";
  e.multicast = false;
  e.port = free_udp_port();
  e.iface = "192.0.2.1";  // TEST-NET-1: no machine's address
  auto r = open_natnet_source(e, {"3", ""}, time_base, options_for(motive));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message,
            "iface=192.0.2.1 is not an address of this machine (bind: Cannot assign requested "
            "address)");

  // The data port held by a socket without SO_REUSEADDR.
  const int holder = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  ASSERT_EQ(::bind(holder, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ::getsockname(holder, reinterpret_cast<sockaddr*>(&a), &len);
  e.iface.clear();
  e.port = ntohs(a.sin_port);
  r = open_natnet_source(e, {"3", ""}, time_base, options_for(motive));
  ::close(holder);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message,
            "cannot bind the NatNet data port 0.0.0.0:" + std::to_string(e.port) +
                ": Address already in use (another program holds it without "
                "SO_REUSEADDR)");

  uri::NatnetEndpoint m;
  m.host = "239.255.42.99";
  m.multicast = true;
  r = open_natnet_source(m, {"cf1", ""}, time_base, options_for(motive));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("the quad body 'cf1' is a name"), std::string::npos);
}

}  // namespace
}  // namespace hoop::io
