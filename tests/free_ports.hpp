#pragma once
// UDP ports on loopback for tests that hand a port to a process they start. The kernel picks
// them (a bind to port 0 returns one nobody holds) and they are released for the child to
// bind. Ports derived from the pid collided: with each other's schemes, with the kernel's
// ephemeral range (32768-60999 here), and with Cyclone DDS, whose participants in domain d
// take 7400 + 250 d + {0, 1, 10 + 2 i, 11 + 2 i} (the DDSI-RTPS default port mapping; i is
// the participant's index). The per-pid test domains 1..100 reach 32411: a serve test's CRTP
// port 28911 was domain 86's first user unicast port, and the test failed "in use". Between
// the release and the child's bind another socket could take the port; the kernel starts its
// search for a free ephemeral port at a random place, so that is unlikely, and a child that
// cannot bind says so (exit 2 with the address).

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace hoop::testing {

// `count` consecutive UDP ports on loopback that nobody held a moment ago (NatNet's data port
// is its command port + 1, so callers need runs). The kernel picks the first (a bind to port
// 0); the rest are tried after it, and another pick is asked for if one of them is taken.
inline std::uint16_t free_udp_block(int count) {
  if (count < 1 || count > 64) {
    throw std::invalid_argument("free_udp_block: count must be 1..64, found " +
                                std::to_string(count));
  }
  const auto bind_to = [](int fd, std::uint16_t port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(port);
    return ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  };
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::vector<int> fds;
    const auto release = [&fds] {
      for (const int fd : fds) ::close(fd);
    };
    const int first = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (first < 0)
      throw std::runtime_error(std::string("free_udp_block: socket: ") + std::strerror(errno));
    fds.push_back(first);
    sockaddr_in a{};
    socklen_t len = sizeof a;
    if (!bind_to(first, 0) || ::getsockname(first, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      release();
      throw std::runtime_error(std::string("free_udp_block: bind: ") + std::strerror(errno));
    }
    const int base = ntohs(a.sin_port);
    bool whole = base + count - 1 <= 65535;
    for (int k = 1; whole && k < count; ++k) {
      const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
      if (fd < 0) break;
      fds.push_back(fd);
      whole = bind_to(fd, static_cast<std::uint16_t>(base + k));
    }
    release();
    if (whole && static_cast<int>(fds.size()) == count) return static_cast<std::uint16_t>(base);
  }
  throw std::runtime_error("free_udp_block: no run of " + std::to_string(count) +
                           " free ports in 200 tries");
}

inline std::uint16_t free_udp_port() {
  return free_udp_block(1);
}

}  // namespace hoop::testing
