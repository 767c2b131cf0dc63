// UDP socket set-up and datagram I/O for the natnet:// source.

#include "io/mocap/natnet_socket.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <utility>

#include "io/monotonic_clock.hpp"

namespace hoop::io::natnet_net {

namespace {

std::string errno_text(int err) {
  return std::strerror(err);
}

sockaddr_in ipv4(in_addr address, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr = address;
  a.sin_port = htons(port);
  return a;
}

Result<UdpSocket> new_socket(int receive_buffer_bytes) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return Error{"cannot open a UDP socket: " + errno_text(errno)};
  UdpSocket s(fd);
  // Room for bursts while the ingest thread is late; the kernel caps it at rmem_max.
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
  const int on = 1;
  // Kernel arrival stamps (CLOCK_REALTIME), mapped to CLOCK_MONOTONIC on receipt.
  ::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
  return s;
}

std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

std::uint16_t UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) return 0;
  return ntohs(a.sin_port);
}

std::optional<in_addr> parse_ipv4(const std::string& text) {
  in_addr a{};
  if (::inet_pton(AF_INET, text.c_str(), &a) != 1) return std::nullopt;
  return a;
}

Result<sockaddr_in> resolve_ipv4(const std::string& host, std::uint16_t port) {
  if (const auto a = parse_ipv4(host)) return ipv4(*a, port);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    return Error{"cannot resolve the NatNet server '" + host + "': " + ::gai_strerror(rc)};
  }
  sockaddr_in a{};
  std::memcpy(&a, found->ai_addr, sizeof a);
  ::freeaddrinfo(found);
  a.sin_port = htons(port);
  return a;
}

Result<UdpSocket> open_command_socket(const std::string& iface, int receive_buffer_bytes) {
  in_addr local{};
  local.s_addr = htonl(INADDR_ANY);
  if (!iface.empty()) {
    const auto a = parse_ipv4(iface);
    if (!a) return Error{"iface=" + iface + " is not an IPv4 address"};
    local = *a;
  }
  auto s = new_socket(receive_buffer_bytes);
  if (!s) return s;
  const sockaddr_in at = ipv4(local, 0);
  if (::bind(s->fd(), reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0) {
    const int err = errno;
    if (err == EADDRNOTAVAIL) {
      return Error{"iface=" + iface +
                   " is not an address of this machine (bind: " + errno_text(err) + ")"};
    }
    return Error{"cannot bind the NatNet command socket to " + to_string(at) + ": " +
                 errno_text(err)};
  }
  return s;
}

Result<UdpSocket> open_data_socket(bool multicast, const std::string& group,
                                   const std::string& iface, std::uint16_t port,
                                   int receive_buffer_bytes) {
  in_addr local{};
  local.s_addr = htonl(INADDR_ANY);
  if (!iface.empty()) {
    const auto a = parse_ipv4(iface);
    if (!a) return Error{"iface=" + iface + " is not an IPv4 address"};
    local = *a;
  }
  in_addr group_address{};
  if (multicast) {
    const auto g = parse_ipv4(group);
    if (!g || (ntohl(g->s_addr) >> 28) != 0xE) {
      return Error{"NatNet multicast group '" + group + "' is not an IPv4 multicast address"};
    }
    group_address = *g;
  }
  auto s = new_socket(receive_buffer_bytes);
  if (!s) return s;
  const int on = 1;
  if (::setsockopt(s->fd(), SOL_SOCKET, SO_REUSEADDR, &on, sizeof on) != 0) {
    return Error{"cannot set SO_REUSEADDR on the NatNet data socket: " + errno_text(errno)};
  }
  // Bound to the group, the socket takes only that group's datagrams (Linux delivers multicast
  // to sockets bound to the group or to any address, never to an interface's address).
  const sockaddr_in at = ipv4(multicast ? group_address : local, port);
  if (::bind(s->fd(), reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0) {
    const int err = errno;
    return Error{"cannot bind the NatNet data port " + to_string(at) + ": " + errno_text(err) +
                 (err == EADDRINUSE ? " (another program holds it without SO_REUSEADDR)" : "")};
  }
  if (multicast) {
    ip_mreq join{};
    join.imr_multiaddr = group_address;
    join.imr_interface = local;
    if (::setsockopt(s->fd(), IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof join) != 0) {
      return Error{"cannot join the NatNet multicast group " + group + " on iface " +
                   (iface.empty() ? std::string("(any)") : iface) + ": " + errno_text(errno)};
    }
  }
  return s;
}

std::optional<Received> receive_datagram(int fd, std::span<std::uint8_t> buffer) {
  iovec iov{buffer.data(), buffer.size()};
  alignas(cmsghdr) unsigned char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd, &msg, MSG_DONTWAIT);
  if (n < 0) return std::nullopt;
  const std::int64_t mono = monotonic_ns();
  if ((msg.msg_flags & MSG_TRUNC) != 0) return std::nullopt;
  Received r{static_cast<std::size_t>(n), mono};
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec stamp{};
      std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
      const std::int64_t age =
          realtime_ns() - (static_cast<std::int64_t>(stamp.tv_sec) * 1'000'000'000 + stamp.tv_nsec);
      // A realtime step between arrival and now would make the age wrong: trust it only
      // within a second. (Linux enables receive stamps host-wide a moment after the first
      // socket asks; datagrams before that are stamped when read, age about 0.)
      if (age > 0 && age < 1'000'000'000) r.receive_ns = mono - age;
    }
  }
  return r;
}

bool send_datagram(int fd, const sockaddr_in& to, std::span<const std::uint8_t> bytes) {
  const ssize_t n = ::sendto(fd, bytes.data(), bytes.size(), MSG_DONTWAIT,
                             reinterpret_cast<const sockaddr*>(&to), sizeof to);
  return n == static_cast<ssize_t>(bytes.size());
}

std::string to_string(const sockaddr_in& address) {
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &address.sin_addr, text, sizeof text);
  return std::string(text) + ":" + std::to_string(ntohs(address.sin_port));
}

}  // namespace hoop::io::natnet_net
