// `hoopsim serve` as a process, driven the way hoopd drives it: a NatNet client on its command
// port (CONNECT, REQUEST_MODELDEF, frames) and a Crazyflie client on its CRTP UDP port
// (setpoints, the hoopsim.throw param, a pm.vbat log block), then SIGTERM; and the set-up
// errors (a bad scenario, a port in use) that exit 2. Ports are ones the kernel found free
// (tests/free_ports.hpp), so that test processes side by side do not collide.

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/firmware/legacy_setpoint.hpp"
#include "io/wire/crtp_commander.hpp"
#include "io/wire/crtp_log.hpp"
#include "io/wire/crtp_param.hpp"
#include "io/wire/natnet_frame.hpp"
#include "io/wire/natnet_message.hpp"
#include "io/wire/natnet_modeldef.hpp"
#include "tests/free_ports.hpp"
#include "tests/tools/hoopsim_process.hpp"

namespace {

using namespace std::chrono_literals;
namespace wire = hoop::io::wire;
using Clock = std::chrono::steady_clock;

// 16 ports per test process (tests/free_ports.hpp), chosen at its first use.
std::uint16_t port_base() {
  static const std::uint16_t base = hoop::testing::free_udp_block(16);
  return base;
}

using Hoopsim = hoop::testing::HoopsimProcess;
using hoop::testing::read_file;

// A UDP socket on 127.0.0.1 (an ephemeral port) talking to one port of the server.
class UdpClient {
 public:
  explicit UdpClient(std::uint16_t server_port) {
    fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_in at{};
    at.sin_family = AF_INET;
    at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd_, reinterpret_cast<const sockaddr*>(&at), sizeof at);
    server_ = at;
    server_.sin_port = htons(server_port);
  }
  ~UdpClient() { close(fd_); }
  void send(std::span<const std::uint8_t> bytes) const {
    sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&server_),
           sizeof server_);
  }
  void send(const wire::CrtpPacket& p) const {
    std::vector<std::uint8_t> bytes{p.header};
    bytes.insert(bytes.end(), p.payload.begin(), p.payload.begin() + p.size);
    send(bytes);
  }
  std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout) const {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
    std::vector<std::uint8_t> buffer(65536);
    const ssize_t n = recv(fd_, buffer.data(), buffer.size(), 0);
    if (n < 0) return std::nullopt;
    buffer.resize(static_cast<std::size_t>(n));
    return buffer;
  }
  std::optional<wire::CrtpPacket> receive_crtp(std::chrono::milliseconds timeout) const {
    const auto bytes = receive(timeout);
    if (!bytes || bytes->empty() || bytes->size() > 31) return std::nullopt;
    wire::CrtpPacket p;
    p.header = (*bytes)[0];
    p.size = static_cast<std::uint8_t>(bytes->size() - 1);
    std::copy(bytes->begin() + 1, bytes->end(), p.payload.begin());
    return p;
  }

 private:
  int fd_ = -1;
  sockaddr_in server_{};
};

std::uint16_t message_id(const std::vector<std::uint8_t>& d) {
  return d.size() >= 2 ? static_cast<std::uint16_t>(d[0] | d[1] << 8) : 0xFFFF;
}

// The NatNet side as natnet:// uses it: replies and frames on the socket CONNECT came from.
class NatnetClient {
 public:
  explicit NatnetClient(std::uint16_t port) : udp_(port) {}
  void request(wire::NatnetMessage m) const { udp_.send(wire::encode_request(m)); }
  void connect() const { udp_.send(wire::encode_connect("hoopsim_serve_test", {1, 0, 0, 0})); }
  // The next datagram of message `id`, frames on the way handed to `on_frame`.
  std::optional<std::vector<std::uint8_t>> wait_message(wire::NatnetMessage id,
                                                        std::chrono::milliseconds timeout) {
    const auto give_up = Clock::now() + timeout;
    while (Clock::now() < give_up) {
      auto d = udp_.receive(20ms);
      if (!d) continue;
      if (message_id(*d) == static_cast<std::uint16_t>(id)) return d;
      if (message_id(*d) == static_cast<std::uint16_t>(wire::NatnetMessage::kFrameOfData)) {
        take_frame(*d);
      }
    }
    return std::nullopt;
  }
  // Frames for `duration` (or until `done` holds after one); each is kept in `frames`.
  void read_frames(std::chrono::milliseconds duration,
                   const std::function<bool(const wire::NatnetFrame&)>& done = {}) {
    const auto until = Clock::now() + duration;
    while (Clock::now() < until) {
      auto d = udp_.receive(10ms);
      if (!d || message_id(*d) != static_cast<std::uint16_t>(wire::NatnetMessage::kFrameOfData)) {
        continue;
      }
      if (take_frame(*d) && done && done(*frames.back())) return;
    }
  }
  std::vector<std::shared_ptr<wire::NatnetFrame>> frames;
  int malformed = 0;

 private:
  bool take_frame(const std::vector<std::uint8_t>& d) {
    auto f = std::make_shared<wire::NatnetFrame>();
    if (!wire::decode_frame(d, {4, 1}, *f).ok() || f->trailing_bytes != 0) {
      ++malformed;
      return false;
    }
    frames.push_back(f);
    return true;
  }
  UdpClient udp_;
};

const wire::NatnetRigidBody* body(const wire::NatnetFrame& f, std::int32_t id) {
  for (const auto& b : f.bodies()) {
    if (b.id == id && b.tracking_valid()) return &b;
  }
  return nullptr;
}

// The CRTP reply `decode` accepts, skipping other packets (log data, other replies).
template <class Decode>
auto wait_crtp(const UdpClient& crtp, Decode decode, std::chrono::milliseconds timeout)
    -> std::optional<std::decay_t<decltype(*decode(wire::CrtpPacket{}))>> {
  const auto give_up = Clock::now() + timeout;
  while (Clock::now() < give_up) {
    const auto p = crtp.receive_crtp(20ms);
    if (!p) continue;
    if (auto r = decode(*p)) return *r;
  }
  return std::nullopt;
}

std::string scenario_path() {
  return std::string(HOOP_SOURCE_DIR) + "/scenarios/paper.yaml";
}

TEST(HoopsimServe, ServesNatnetAndACrazyflieOverUdp) {
  const std::uint16_t natnet_port = port_base(), crtp_port = port_base() + 2;
  Hoopsim sim({"serve", "--scenario", scenario_path(), "--natnet",
               "127.0.0.1:" + std::to_string(natnet_port), "--crtp",
               "udp://127.0.0.1:" + std::to_string(crtp_port)});
  const std::string listening = "listening natnet 127.0.0.1:" + std::to_string(natnet_port) +
                                " crtp udp://127.0.0.1:" + std::to_string(crtp_port);
  ASSERT_TRUE(sim.wait_for(listening)) << sim.out() << sim.err();

  // CONNECT → SERVERINFO 4.1 from "hoopsim", with its nanosecond clock.
  NatnetClient natnet(natnet_port);
  natnet.connect();
  const auto info_bytes = natnet.wait_message(wire::NatnetMessage::kServerInfo, 2000ms);
  ASSERT_TRUE(info_bytes);
  const auto info = wire::decode_server_info(*info_bytes);
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->version(), (wire::NatnetVersion{4, 1}));
  EXPECT_EQ(info->app_name.view(), "hoopsim");
  EXPECT_EQ(info->high_res_clock_frequency, 1'000'000'000u);
  EXPECT_FALSE(info->multicast);
  EXPECT_TRUE(sim.wait_for("client connected 127.0.0.1:")) << sim.out();

  // REQUEST_MODELDEF → both bodies by the built-in config's names.
  natnet.request(wire::NatnetMessage::kRequestModelDef);
  const auto model_bytes = natnet.wait_message(wire::NatnetMessage::kModelDef, 2000ms);
  ASSERT_TRUE(model_bytes);
  auto model = std::make_unique<wire::NatnetModelDef>();
  ASSERT_TRUE(wire::decode_modeldef(*model_bytes, {4, 1}, *model).ok());
  ASSERT_NE(model->find("cf1"), nullptr);
  ASSERT_NE(model->find("hoop"), nullptr);
  const std::int32_t quad_id = model->find("cf1")->id, hoop_id = model->find("hoop")->id;

  // Frames at the scenario's 120 Hz, numbered upwards, the quad below its start (-1, 0, 2):
  // the world starts it there with the motors off, so it falls to the floor.
  natnet.frames.clear();
  const auto t0 = Clock::now();
  natnet.read_frames(500ms);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_GT(natnet.frames.size(), 10u);
  const double rate = static_cast<double>(natnet.frames.size()) / seconds;
  EXPECT_GT(rate, 90.0);
  EXPECT_LT(rate, 150.0);
  EXPECT_EQ(natnet.malformed, 0);
  int quads = 0;
  for (std::size_t i = 0; i < natnet.frames.size(); ++i) {
    const auto& f = *natnet.frames[i];
    if (i > 0) {
      EXPECT_GT(f.frame_number, natnet.frames[i - 1]->frame_number);
    }
    // Motive's latency as natnet:// computes it: the scenario's 4 to 8 ms, plus a loop tick.
    const double latency = static_cast<double>(f.transmit - f.camera_mid_exposure) * 1e-9;
    EXPECT_GE(latency, 0.004);
    EXPECT_LT(latency, 0.030);
    if (const auto* q = body(f, quad_id)) {
      ++quads;
      EXPECT_NEAR(q->position.x, -1.0, 0.01);
      EXPECT_NEAR(q->position.y, 0.0, 0.01);
      EXPECT_GE(q->position.z, -0.01);
      EXPECT_LE(q->position.z, 2.01);
    }
  }
  EXPECT_GT(quads, 0);

  // CRTP: the quad lies on the floor; thrust 0 releases the lock, then more than hover
  // thrust lifts it.
  UdpClient crtp(crtp_port);
  crtp.send(wire::encode_legacy_setpoint({}));
  natnet.frames.clear();
  natnet.read_frames(1500ms, [&](const wire::NatnetFrame& f) {
    const auto* q = body(f, quad_id);
    return q != nullptr && q->position.z < 0.01f;
  });
  ASSERT_FALSE(natnet.frames.empty());
  ASSERT_NE(body(*natnet.frames.back(), quad_id), nullptr);
  ASSERT_LT(body(*natnet.frames.back(), quad_id)->position.z, 0.01f) << "not on the floor";
  EXPECT_TRUE(sim.wait_for("crtp peer connected"));
  hoop::firmware::LegacySetpoint lift;
  lift.thrust = 55000;
  float highest = 0.0f;
  natnet.frames.clear();  // only the frames of the lift
  const auto lift_until = Clock::now() + 800ms;
  while (Clock::now() < lift_until) {
    crtp.send(wire::encode_legacy_setpoint(lift));
    natnet.read_frames(10ms);
  }
  crtp.send(wire::encode_legacy_setpoint({}));  // motors off again
  for (const auto& f : natnet.frames) {
    if (const auto* q = body(*f, quad_id)) highest = std::max(highest, q->position.z);
  }
  EXPECT_GT(highest, 0.2f) << "the world did not respond to the setpoints";

  // The throw param: the reply, the event line, then the hoop rises out of the hand.
  float held_z = NAN;
  for (const auto& f : natnet.frames) {
    if (const auto* h = body(*f, hoop_id)) held_z = h->position.z;
  }
  ASSERT_FALSE(std::isnan(held_z));
  const auto set = wire::encode_param_set_by_name("hoopsim", "throw", wire::ParamType::kUint8, 1);
  ASSERT_TRUE(set.ok());
  crtp.send(*set);
  const auto reply = wait_crtp(
      crtp,
      [](const wire::CrtpPacket& p) -> std::optional<wire::ParamSetReply> {
        const auto r = wire::decode_param_set_reply(p);
        if (!r.ok()) return std::nullopt;
        return *r;
      },
      1000ms);
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->group.view(), "hoopsim");
  EXPECT_EQ(reply->name.view(), "throw");
  EXPECT_EQ(reply->error, 0);
  EXPECT_TRUE(sim.wait_for("throw at t=")) << sim.out();
  EXPECT_NE(sim.out().find("trigger=param"), std::string::npos);
  natnet.frames.clear();
  natnet.read_frames(2000ms, [&](const wire::NatnetFrame& f) {
    const auto* h = body(f, hoop_id);
    return h != nullptr && h->position.z > held_z + 0.3f;
  });
  ASSERT_FALSE(natnet.frames.empty());
  const auto* risen = body(*natnet.frames.back(), hoop_id);
  ASSERT_NE(risen, nullptr);
  EXPECT_GT(risen->position.z, held_z + 0.3f) << "the hoop was not thrown";
  crtp.send(*set);  // once per run
  EXPECT_TRUE(sim.wait_for("throw ignored trigger=param")) << sim.out();

  // Battery: walk the log TOC to pm.vbat, log it in a block, read the data.
  crtp.send(wire::encode_log_toc_info_request());
  const auto toc = wait_crtp(
      crtp,
      [](const wire::CrtpPacket& p) -> std::optional<wire::LogTocInfo> {
        const auto r = wire::decode_log_toc_info(p);
        if (!r.ok()) return std::nullopt;
        return *r;
      },
      1000ms);
  ASSERT_TRUE(toc);
  std::optional<std::uint16_t> vbat;
  for (std::uint16_t id = 0; id < toc->count && !vbat; ++id) {
    crtp.send(wire::encode_log_toc_item_request(id));
    const auto item = wait_crtp(
        crtp,
        [id](const wire::CrtpPacket& p) -> std::optional<wire::LogTocItem> {
          const auto r = wire::decode_log_toc_item(p);
          if (!r.ok() || r->id != id) return std::nullopt;
          return *r;
        },
        1000ms);
    ASSERT_TRUE(item) << "TOC item " << id;
    if (item->group.view() == "pm" && item->name.view() == "vbat") vbat = id;
  }
  ASSERT_TRUE(vbat);
  const wire::LogVariable var{wire::LogType::kFloat, *vbat};
  const auto create = wire::encode_log_create_block(3, std::span(&var, 1));
  ASSERT_TRUE(create.ok());
  crtp.send(*create);
  crtp.send(wire::encode_log_start_block(3, 50));
  const auto data = wait_crtp(
      crtp,
      [](const wire::CrtpPacket& p) -> std::optional<wire::LogData> {
        const auto r = wire::decode_log_data(p);
        if (!r.ok() || r->block != 3) return std::nullopt;
        return *r;
      },
      2000ms);
  ASSERT_TRUE(data);
  const auto volts = wire::log_value(*data, 0, wire::LogType::kFloat);
  ASSERT_TRUE(volts);
  EXPECT_GT(*volts, 3.0);
  // The world's battery (core/sim/battery.hpp) is full at 4.2 V; the motors ran for most of a
  // second, which draws charge (and sags the cell while they run).
  EXPECT_LT(*volts, 4.2 - 0.0005);

  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait_exit(), 0) << sim.err();
  EXPECT_NE(sim.out().find("exit reason=signal"), std::string::npos) << sim.out();
}

TEST(HoopsimServe, SignalThrowsAndTheResultEndsTheRun) {
  const std::uint16_t natnet_port = port_base() + 4, crtp_port = port_base() + 6;
  Hoopsim sim({"serve", "--natnet", "127.0.0.1:" + std::to_string(natnet_port), "--crtp",
               "udp://127.0.0.1:" + std::to_string(crtp_port), "--throw-delay", "0.1",
               "--exit-after-trial", "--duration", "10"});
  ASSERT_TRUE(sim.wait_for("listening natnet")) << sim.out() << sim.err();
  sim.signal(SIGUSR1);
  EXPECT_TRUE(sim.wait_for("trigger=signal")) << sim.out();
  // Nobody flies the quad: the hoop lands, and the world scores a miss.
  EXPECT_EQ(sim.wait_exit(), 0) << sim.out() << sim.err();
  const std::string out = sim.out();
  EXPECT_NE(out.find("result outcome=miss error="), std::string::npos) << out;
  EXPECT_NE(out.find(" crossed=0 contact=0"), std::string::npos) << out;
  EXPECT_NE(out.find("exit reason=trial"), std::string::npos) << out;
}

TEST(HoopsimServe, BadScenarioExits2WithTheMessage) {
  Hoopsim sim({"serve", "--scenario", "/nonexistent/scenario.yaml", "--natnet",
               "127.0.0.1:" + std::to_string(port_base() + 8), "--crtp",
               "udp://127.0.0.1:" + std::to_string(port_base() + 10)});
  EXPECT_EQ(sim.wait_exit(), 2);
  EXPECT_NE(sim.err().find("--scenario /nonexistent/scenario.yaml"), std::string::npos)
      << sim.err();
  EXPECT_EQ(sim.out().find("listening"), std::string::npos);
}

TEST(HoopsimServe, PortInUseExits2WithTheMessage) {
  const std::uint16_t natnet_port = port_base() + 12;
  const int taken = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  at.sin_port = htons(natnet_port);
  ASSERT_EQ(bind(taken, reinterpret_cast<const sockaddr*>(&at), sizeof at), 0);
  Hoopsim sim({"serve", "--natnet", "127.0.0.1:" + std::to_string(natnet_port), "--crtp",
               "udp://127.0.0.1:" + std::to_string(port_base() + 14)});
  EXPECT_EQ(sim.wait_exit(), 2);
  EXPECT_NE(sim.err().find("--natnet 127.0.0.1:" + std::to_string(natnet_port)), std::string::npos)
      << sim.err();
  EXPECT_NE(sim.err().find("in use"), std::string::npos) << sim.err();
  close(taken);
}

}  // namespace
