// tests/free_ports.hpp, which the fault rig and the process tests take their ports from: a
// run of ports the kernel found free is bindable as a whole once released, and a bad count
// is refused with its value.

#include "tests/free_ports.hpp"

#include <gtest/gtest.h>

#include <set>

namespace {

using hoop::testing::free_udp_block;
using hoop::testing::free_udp_port;

int bound_socket(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

TEST(FreePorts, ABlockOfFiveIsBindableAsAWhole) {
  const std::uint16_t base = free_udp_block(5);
  ASSERT_GT(base, 0);
  ASSERT_LE(base + 4, 65535);
  std::vector<int> fds;
  for (int k = 0; k < 5; ++k) {
    const int fd = bound_socket(static_cast<std::uint16_t>(base + k));
    EXPECT_GE(fd, 0) << "port " << base + k << " of the block was not free";
    if (fd >= 0) fds.push_back(fd);
  }
  for (const int fd : fds) ::close(fd);
}

TEST(FreePorts, APortHeldIsNotHandedOut) {
  const std::uint16_t held = free_udp_port();
  const int fd = bound_socket(held);
  ASSERT_GE(fd, 0);
  std::set<std::uint16_t> seen;
  for (int i = 0; i < 50; ++i) seen.insert(free_udp_port());
  EXPECT_EQ(seen.count(held), 0u);
  ::close(fd);
}

TEST(FreePorts, ACountOutside1To64IsRefusedWithItsValue) {
  try {
    free_udp_block(0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("found 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(free_udp_block(65), std::invalid_argument);
}

}  // namespace
