// The fault-injecting UDP relay (udp_relay.hpp).

#include "tests/faults/udp_relay.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace hoop::testing {

namespace {

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

int udp_socket() {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("relay socket: ") + std::strerror(errno));
  return fd;
}

}  // namespace

UdpRelay::UdpRelay(int listen_port, int server_port, std::uint64_t seed) : rng_(seed) {
  front_ = udp_socket();
  back_ = udp_socket();
  const sockaddr_in at = loopback(listen_port);
  if (bind(front_, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0) {
    const std::string why = std::strerror(errno);
    close(front_);
    close(back_);
    throw std::runtime_error("relay bind 127.0.0.1:" + std::to_string(listen_port) + ": " + why);
  }
  sockaddr_in bound{};
  socklen_t bound_len = sizeof bound;
  getsockname(front_, reinterpret_cast<sockaddr*>(&bound), &bound_len);
  port_ = ntohs(bound.sin_port);
  const sockaddr_in server = loopback(server_port);
  if (connect(back_, reinterpret_cast<const sockaddr*>(&server), sizeof server) != 0) {
    close(front_);
    close(back_);
    throw std::runtime_error(std::string("relay connect: ") + std::strerror(errno));
  }
  thread_ = std::thread([this] { run(); });
}

UdpRelay::~UdpRelay() {
  stop_.store(true);
  thread_.join();
  close(front_);
  close(back_);
}

void UdpRelay::set(Direction d, Faults f) {
  std::lock_guard lock(mutex_);
  faults_[d] = std::move(f);
}

RelayCounts UdpRelay::counts(Direction d) const {
  std::lock_guard lock(mutex_);
  return counts_[d];
}

void UdpRelay::run() {
  std::vector<std::uint8_t> buffer(65536);
  while (!stop_.load()) {
    pollfd fds[2] = {{front_, POLLIN, 0}, {back_, POLLIN, 0}};
    poll(fds, 2, 1);  // 1 ms: held datagrams go out on time
    for (int i = 0; i < 2; ++i) {
      if (!(fds[i].revents & POLLIN)) continue;
      for (;;) {
        sockaddr_in from{};
        socklen_t len = sizeof from;
        const ssize_t n = recvfrom(fds[i].fd, buffer.data(), buffer.size(), 0,
                                   reinterpret_cast<sockaddr*>(&from), &len);
        if (n < 0) break;  // EAGAIN, or ECONNREFUSED from a server not yet up
        std::lock_guard lock(mutex_);
        if (i == 0) {
          client_ = from;
          have_client_ = true;
        }
        pass(i == 0 ? kUp : kDown, {buffer.begin(), buffer.begin() + n}, now_ns());
      }
    }
    std::lock_guard lock(mutex_);
    const std::int64_t now = now_ns();
    // In order of due time; stable, so equal delays keep their order.
    std::stable_sort(held_.begin(), held_.end(),
                     [](const Held& a, const Held& b) { return a.due_ns < b.due_ns; });
    auto due = held_.begin();
    while (due != held_.end() && due->due_ns <= now) {
      send(due->direction, due->bytes);
      ++due;
    }
    held_.erase(held_.begin(), due);
  }
}

// Called with the mutex held.
void UdpRelay::pass(Direction d, std::vector<std::uint8_t> bytes, std::int64_t now) {
  const Faults& f = faults_[d];
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (f.cut || (f.loss > 0.0 && u(rng_) < f.loss) || (f.rewrite && !f.rewrite(bytes))) {
    ++counts_[d].dropped;
    return;
  }
  ++counts_[d].passed;
  std::vector<std::vector<std::uint8_t>> out;
  if (f.reorder) {
    if (!slot_full_[d]) {
      reorder_slot_[d] = std::move(bytes);
      slot_full_[d] = true;
      return;
    }
    out.push_back(std::move(bytes));
    out.push_back(std::move(reorder_slot_[d]));
    slot_full_[d] = false;
  } else {
    if (slot_full_[d]) {
      out.push_back(std::move(reorder_slot_[d]));
      slot_full_[d] = false;
    }
    out.push_back(std::move(bytes));
  }
  const std::int64_t due = now + static_cast<std::int64_t>(f.delay_s * 1e9);
  for (auto& b : out) {
    if (f.duplicate) held_.push_back({due, d, b});
    held_.push_back({due, d, std::move(b)});
  }
}

void UdpRelay::send(Direction d, const std::vector<std::uint8_t>& bytes) {
  if (d == kUp) {
    (void)::send(back_, bytes.data(), bytes.size(), 0);
  } else if (have_client_) {
    (void)sendto(front_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&client_),
                 sizeof client_);
  }
}

}  // namespace hoop::testing
