// The fault relay itself (udp_relay.hpp), between two sockets of this test on loopback: what
// passes and what does not, both ways, for each fault.

#include "tests/faults/udp_relay.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <optional>

#include "tests/wait_until.hpp"

namespace {

using hoop::testing::UdpRelay;

// A socket on a free loopback port (no fixed port: tests run side by side).
int bound() {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
  return fd;
}

int port_of(int fd) {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

void send_to(int fd, int port, std::uint8_t byte) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(sendto(fd, &byte, 1, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a), 1);
}

// The next datagram's byte, or nothing within `ms` (a bound on a hang, not a measurement:
// the relay forwards within its 1 ms poll; "nothing" cases are made certain by a marker
// datagram sent after them, which must come first).
std::optional<std::uint8_t> next(int fd, int ms = 5000) {
  pollfd p{fd, POLLIN, 0};
  if (poll(&p, 1, ms) != 1) return std::nullopt;
  std::uint8_t b = 0;
  if (recv(fd, &b, 1, 0) != 1) return std::nullopt;
  return b;
}

struct Rig {
  Rig() : client(bound()), server(bound()), relay(0, port_of(server)) {}
  ~Rig() {
    close(client);
    close(server);
  }
  // The first datagram up: the server learns where the relay writes from, the relay its client.
  void open() {
    up(0);
    ASSERT_EQ(at_server_noting_sender(), 0);
  }
  // Client to server through the relay, and the server's answer back (to the relay's port).
  void up(std::uint8_t b) { send_to(client, relay.port(), b); }
  std::optional<std::uint8_t> at_server() { return next(server); }
  void down(std::uint8_t b) {
    // The server answers whoever wrote to it: the relay's upstream socket.
    ASSERT_TRUE(last_from);
    ASSERT_EQ(
        sendto(server, &b, 1, 0, reinterpret_cast<const sockaddr*>(&*last_from), sizeof *last_from),
        1);
  }
  std::optional<std::uint8_t> at_server_noting_sender() {
    pollfd p{server, POLLIN, 0};
    if (poll(&p, 1, 5000) != 1) return std::nullopt;
    std::uint8_t b = 0;
    sockaddr_in from{};
    socklen_t len = sizeof from;
    if (recvfrom(server, &b, 1, 0, reinterpret_cast<sockaddr*>(&from), &len) != 1) return {};
    last_from = from;
    return b;
  }
  int client, server;
  UdpRelay relay;
  std::optional<sockaddr_in> last_from;
};

TEST(UdpRelay, PassesBothWaysUntouchedWithoutFaults) {
  Rig r;
  r.open();
  r.down(2);
  EXPECT_EQ(next(r.client), 2) << "back to the client that wrote";
}

TEST(UdpRelay, ACutDropsEverythingAndClearingRestoresIt) {
  Rig r;
  r.open();
  r.relay.set(UdpRelay::kUp, hoop::testing::cut());
  r.up(2);
  // Faults apply when the relay reads a datagram: clear only once it has read this one.
  ASSERT_TRUE(
      hoop::testing::wait_until([&] { return r.relay.counts(UdpRelay::kUp).dropped == 1; }));
  r.relay.clear();
  r.up(3);
  EXPECT_EQ(r.at_server(), 3) << "2 was dropped";
  EXPECT_EQ(r.relay.counts(UdpRelay::kUp).dropped, 1u);
}

TEST(UdpRelay, DuplicatesAndReordersWhenAsked) {
  Rig r;
  r.open();
  r.relay.set(UdpRelay::kDown, hoop::testing::duplicated());
  r.down(7);
  EXPECT_EQ(next(r.client), 7);
  EXPECT_EQ(next(r.client), 7);
  r.relay.set(UdpRelay::kDown, hoop::testing::reordered());
  r.down(8);
  r.down(9);
  EXPECT_EQ(next(r.client), 9);
  EXPECT_EQ(next(r.client), 8);
}

TEST(UdpRelay, LossDropsAboutItsShare) {
  Rig r;
  r.open();
  r.relay.set(UdpRelay::kUp, hoop::testing::lossy(0.5));
  for (std::uint64_t i = 0; i < 400; ++i) {
    r.up(1);
    // One at a time: a burst would overflow the sockets' buffers, a loss of the kernel's own.
    ASSERT_TRUE(hoop::testing::wait_until([&] {
      const auto c = r.relay.counts(UdpRelay::kUp);
      return c.passed + c.dropped == i + 2;
    }));
  }
  r.relay.clear();
  r.up(2);
  int got = 0;
  for (auto b = r.at_server(); b && *b != 2; b = r.at_server()) ++got;
  const auto counts = r.relay.counts(UdpRelay::kUp);
  EXPECT_EQ(counts.dropped + static_cast<std::uint64_t>(got), 400u);
  EXPECT_GT(got, 120);
  EXPECT_LT(got, 280);
}

}  // namespace
