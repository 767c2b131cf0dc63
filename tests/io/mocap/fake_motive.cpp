// The fake Motive of the natnet:// source tests.

#include "tests/io/mocap/fake_motive.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>

namespace hoop::io::testing {

namespace {

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  return a;
}

}  // namespace

FakeMotive::FakeMotive(Options options) : options_(options) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error("FakeMotive: socket");
  const sockaddr_in at = loopback(0);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0) {
    throw std::runtime_error("FakeMotive: bind");
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  port_ = ntohs(bound.sin_port);
  // Multicast out of loopback, and back in to this host's own members.
  const in_addr lo{htonl(INADDR_LOOPBACK)};
  ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &lo, sizeof lo);
  const unsigned char on = 1;
  ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &on, sizeof on);
  thread_ = std::thread([this] { run(); });
}

FakeMotive::~FakeMotive() {
  stop_ = true;
  thread_.join();
  ::close(fd_);
}

void FakeMotive::set_bodies(std::vector<std::pair<std::string, std::int32_t>> bodies) {
  std::lock_guard lock(mutex_);
  bodies_.clear();
  for (const auto& [name, id] : bodies) {
    wire::NatnetRigidBodyDescription d;
    d.name.assign(name);
    d.id = id;
    bodies_.push_back(d);
  }
}

bool FakeMotive::wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, done);
}

void FakeMotive::run() {
  std::vector<std::uint8_t> buffer(65536);
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 10) <= 0) continue;
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n =
        ::recvfrom(fd_, buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 4) continue;
    answer(std::vector<std::uint8_t>(buffer.begin(), buffer.begin() + n), from);
  }
}

void FakeMotive::answer(const std::vector<std::uint8_t>& request, const sockaddr_in& from) {
  const auto id = static_cast<wire::NatnetMessage>(request[0] | request[1] << 8);
  std::lock_guard lock(mutex_);
  switch (id) {
    case wire::NatnetMessage::kConnect: {
      client_ = from;
      have_client_ = true;
      if (options_.answer_connect) {
        wire::NatnetServerInfo info;
        info.app_name.assign("Motive");
        info.app_version = {3, 1, 0, 0};
        info.natnet_version = {options_.version.major, options_.version.minor, 0, 0};
        info.high_res_clock_frequency = options_.clock_hz;
        info.data_port = 1511;
        info.multicast = options_.multicast;
        info.multicast_group = {239, 255, 42, 99};
        const auto reply = wire::encode_server_info(info);
        ::sendto(fd_, reply.data(), reply.size(), 0, reinterpret_cast<const sockaddr*>(&from),
                 sizeof from);
      }
      ++connects;
      break;
    }
    case wire::NatnetMessage::kRequestModelDef: {
      if (options_.answer_model_requests) {
        std::vector<std::uint8_t> reply(65536);
        const auto n = wire::encode_modeldef(bodies_, options_.version, reply);
        if (n) {
          ::sendto(fd_, reply.data(), *n, 0, reinterpret_cast<const sockaddr*>(&from), sizeof from);
        }
      }
      ++model_requests;
      break;
    }
    case wire::NatnetMessage::kKeepAlive:
      ++keepalives;
      break;
    case wire::NatnetMessage::kDisconnect:
      ++disconnects;
      break;
    default:
      break;
  }
  changed_.notify_all();
}

void FakeMotive::send_to_client(std::span<const std::uint8_t> bytes) {
  sockaddr_in to{};
  {
    std::lock_guard lock(mutex_);
    if (!have_client_) throw std::logic_error("FakeMotive: no CONNECT yet");
    to = client_;
  }
  ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
}

void FakeMotive::send_to_port(std::uint16_t port, std::span<const std::uint8_t> bytes) {
  const sockaddr_in to = loopback(port);
  ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
}

void FakeMotive::send_to_group(const std::string& group, std::uint16_t port,
                               std::span<const std::uint8_t> bytes) {
  sockaddr_in to = loopback(port);
  ::inet_pton(AF_INET, group.c_str(), &to.sin_addr);
  ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
}

std::vector<std::uint8_t> frame_datagram(wire::NatnetVersion version, std::int32_t number,
                                         std::span<const wire::NatnetRigidBody> bodies,
                                         std::int16_t params) {
  wire::NatnetFrameContent c;
  c.frame_number = number;
  c.rigid_bodies = bodies;
  c.camera_mid_exposure = 1000;
  c.camera_data_received = 3000;
  c.transmit = 5000;  // 4 ms after mid-exposure at 1 MHz
  c.params = params;
  std::vector<std::uint8_t> out(8192);
  const auto n = wire::encode_frame(c, version, out);
  if (!n) throw std::logic_error(n.error().message);
  out.resize(*n);
  return out;
}

wire::NatnetRigidBody tracked(std::int32_t id, wire::NatnetVec3 position) {
  wire::NatnetRigidBody b;
  b.id = id;
  b.position = position;
  b.params = 1;
  return b;
}

}  // namespace hoop::io::testing
