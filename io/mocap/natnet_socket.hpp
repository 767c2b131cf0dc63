#pragma once
// The UDP sockets of the natnet:// source: set-up with errors that name what failed and the
// errno text (bad iface, data port in use, multicast join refused), and a non-blocking receive
// that stamps each datagram with its kernel arrival time on CLOCK_MONOTONIC, so that a
// backlog drained late still carries the times its datagrams arrived.

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "core/util/result.hpp"

namespace hoop::io::natnet_net {

// An owned socket descriptor.
class UdpSocket {
 public:
  UdpSocket() = default;
  explicit UdpSocket(int fd) : fd_(fd) {}
  UdpSocket(UdpSocket&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  int fd() const { return fd_; }
  // The local port it is bound to (0 if it is not).
  std::uint16_t local_port() const;

 private:
  int fd_ = -1;
};

// "a.b.c.d" as an address; nothing if it is not a dotted IPv4 address.
std::optional<in_addr> parse_ipv4(const std::string& text);

// A host name or address to an IPv4 address (getaddrinfo), for the server's command port.
Result<sockaddr_in> resolve_ipv4(const std::string& host, std::uint16_t port);

// The command socket: non-blocking, bound to an ephemeral port on `iface` (any if empty).
Result<UdpSocket> open_command_socket(const std::string& iface, int receive_buffer_bytes);

// The data socket: non-blocking, SO_REUSEADDR (several clients on one host share the port),
// bound to `port`. Multicast: bound to the group and joined on `iface` (the interface the
// group's route picks if empty). Unicast: bound to `iface` (any if empty).
Result<UdpSocket> open_data_socket(bool multicast, const std::string& group,
                                   const std::string& iface, std::uint16_t port,
                                   int receive_buffer_bytes);

struct Received {
  std::size_t size = 0;
  std::int64_t receive_ns = 0;  // CLOCK_MONOTONIC, when the kernel took the datagram
};

// One waiting datagram into `buffer`, without blocking; nothing when none is waiting or on an
// error (a datagram larger than the buffer is dropped: NatNet's never are).
std::optional<Received> receive_datagram(int fd, std::span<std::uint8_t> buffer);

// Sends without blocking; false if the socket would not take it.
bool send_datagram(int fd, const sockaddr_in& to, std::span<const std::uint8_t> bytes);

std::string to_string(const sockaddr_in& address);

}  // namespace hoop::io::natnet_net
