// CRTP over UDP: the daemon's connected pipe and the vehicle's bound server (udp_pipe.hpp).

#include "io/link/udp_pipe.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <unistd.h>

#include "core/util/check.hpp"

namespace hoop::io {
namespace {

constexpr std::size_t kMaxDatagram = 1 + wire::kCrtpMaxPayload;
// Datagrams one receive() looks at before giving the thread back (a flood of malformed ones
// must not hold the radio thread).
constexpr int kMaxDatagramsPerReceive = 64;
constexpr int kSendFlags = MSG_DONTWAIT | MSG_NOSIGNAL;

std::string uri_text(const uri::UdpEndpoint& endpoint) {
  return "udp://" + endpoint.host + ":" + std::to_string(endpoint.port);
}

// ICMP "unreachable" reports that a connected UDP socket returns from a later call: the peer
// is not (yet) there, which is no reason to give up the socket.
bool is_unreachable(int err) {
  return err == ECONNREFUSED || err == EHOSTUNREACH || err == ENETUNREACH || err == EHOSTDOWN;
}

bool is_full(int err) {
  return err == EAGAIN || err == EWOULDBLOCK || err == ENOBUFS;
}

// PipeSend::error is a static string: the reasons a UDP socket stops working for good.
std::string_view failure_reason(int err) {
  switch (err) {
    case EBADF:
    case ENOTSOCK:
      return "UDP socket is closed";
    case ENETDOWN:
      return "UDP: the network interface is down";
    case EPERM:
    case EACCES:
      return "UDP: sending is not permitted (firewall?)";
    default:
      return "UDP socket failed";
  }
}

bool set_nonblocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL);
  return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

// One datagram into a packet; false when it cannot be one (0 or more than 31 bytes).
bool to_packet(const std::uint8_t* bytes, ssize_t size, wire::CrtpPacket& packet) {
  if (size < 1 || static_cast<std::size_t>(size) > kMaxDatagram) return false;
  packet.header = bytes[0];
  packet.size = static_cast<std::uint8_t>(size - 1);
  std::copy_n(bytes + 1, packet.size, packet.payload.begin());
  return true;
}

std::size_t to_datagram(const wire::CrtpPacket& packet, std::array<std::uint8_t, 64>& out) {
  HOOP_CHECK(packet.size <= wire::kCrtpMaxPayload,
             "CRTP payload of " << int{packet.size} << " bytes");
  out[0] = packet.header;
  std::copy_n(packet.payload.begin(), packet.size, out.begin() + 1);
  return 1 + std::size_t{packet.size};
}

struct AddressList {
  addrinfo* head = nullptr;
  ~AddressList() {
    if (head != nullptr) ::freeaddrinfo(head);
  }
};

Error resolve_error(const uri::UdpEndpoint& endpoint, int gai) {
  return Error{uri_text(endpoint) + ": cannot resolve host '" + endpoint.host + "' (" +
               ::gai_strerror(gai) + ")"};
}

}  // namespace

// --- UdpPipe ------------------------------------------------------------------------------

Result<std::unique_ptr<UdpPipe>> UdpPipe::open(const uri::UdpEndpoint& endpoint) {
  if (endpoint.port == 0) return Error{uri_text(endpoint) + ": port 0 is no peer's port"};
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_protocol = IPPROTO_UDP;
  hints.ai_flags = AI_NUMERICSERV;
  AddressList addresses;
  const std::string port = std::to_string(endpoint.port);
  if (const int gai = ::getaddrinfo(endpoint.host.c_str(), port.c_str(), &hints, &addresses.head);
      gai != 0) {
    return resolve_error(endpoint, gai);
  }
  int last_errno = 0;
  for (const addrinfo* a = addresses.head; a != nullptr; a = a->ai_next) {
    const int fd =
        ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) {
      last_errno = errno;
      continue;
    }
    if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) return std::make_unique<UdpPipe>(fd);
    last_errno = errno;
    ::close(fd);
  }
  return Error{uri_text(endpoint) + ": cannot connect a UDP socket to '" + endpoint.host + "' (" +
               std::strerror(last_errno) + ")"};
}

Result<std::unique_ptr<PacketPipe>> open_udp_pipe(const uri::UdpEndpoint& endpoint) {
  auto pipe = UdpPipe::open(endpoint);
  if (!pipe) return pipe.error();
  return std::unique_ptr<PacketPipe>(std::move(pipe).value());
}

UdpPipe::UdpPipe(int fd) : fd_(fd) {
  HOOP_CHECK(fd >= 0, "fd = " << fd);
  if (!set_nonblocking(fd_)) failure_ = failure_reason(errno);
}

UdpPipe::~UdpPipe() {
  ::close(fd_);
}

PipeSend UdpPipe::send(const wire::CrtpPacket& packet) {
  PipeSend result;
  if (!failure_.empty()) {
    result.error = failure_;
    return result;
  }
  std::array<std::uint8_t, 64> datagram{};
  const std::size_t size = to_datagram(packet, datagram);
  // A pending ICMP error fails the next send without sending it (and clears the error), so
  // one more try sends this packet; EINTR likewise.
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (::send(fd_, datagram.data(), size, kSendFlags) == static_cast<ssize_t>(size)) {
      ++stats_.datagrams_out;
      result.sent = true;
      return result;
    }
    const int err = errno;
    if (err == EINTR) continue;
    if (is_unreachable(err)) {
      ++stats_.refused;
      continue;
    }
    if (is_full(err)) {
      ++stats_.send_full;
      return result;
    }
    failure_ = failure_reason(err);
    result.error = failure_;
    return result;
  }
  return result;
}

std::optional<wire::CrtpPacket> UdpPipe::receive() {
  if (!failure_.empty()) return std::nullopt;
  std::array<std::uint8_t, 64> datagram{};
  for (int i = 0; i < kMaxDatagramsPerReceive; ++i) {
    // MSG_TRUNC: the datagram's real size, so an oversized one is seen as such.
    const ssize_t size = ::recv(fd_, datagram.data(), datagram.size(), MSG_DONTWAIT | MSG_TRUNC);
    if (size < 0) {
      const int err = errno;
      if (err == EINTR) continue;
      if (is_unreachable(err)) {
        ++stats_.refused;
        continue;
      }
      if (err != EAGAIN && err != EWOULDBLOCK) failure_ = failure_reason(err);
      return std::nullopt;
    }
    wire::CrtpPacket packet;
    if (!to_packet(datagram.data(), size, packet)) {
      ++stats_.malformed;
      continue;
    }
    ++stats_.datagrams_in;
    return packet;
  }
  return std::nullopt;
}

// --- UdpCrtpServer ------------------------------------------------------------------------

Result<std::unique_ptr<UdpCrtpServer>> UdpCrtpServer::bind(const uri::UdpEndpoint& endpoint) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_protocol = IPPROTO_UDP;
  hints.ai_flags = AI_NUMERICSERV | AI_PASSIVE;
  AddressList addresses;
  const std::string port = std::to_string(endpoint.port);
  const char* host = endpoint.host.empty() ? nullptr : endpoint.host.c_str();
  if (const int gai = ::getaddrinfo(host, port.c_str(), &hints, &addresses.head); gai != 0) {
    return resolve_error(endpoint, gai);
  }
  int last_errno = 0;
  for (const addrinfo* a = addresses.head; a != nullptr; a = a->ai_next) {
    const int fd =
        ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) {
      last_errno = errno;
      continue;
    }
    sockaddr_storage bound{};
    socklen_t bound_size = sizeof bound;
    if (::bind(fd, a->ai_addr, a->ai_addrlen) == 0 &&
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &bound_size) == 0) {
      const std::uint16_t bound_port =
          bound.ss_family == AF_INET6
              ? ntohs(reinterpret_cast<const sockaddr_in6*>(&bound)->sin6_port)
              : ntohs(reinterpret_cast<const sockaddr_in*>(&bound)->sin_port);
      return std::unique_ptr<UdpCrtpServer>(new UdpCrtpServer(fd, bound_port));
    }
    last_errno = errno;
    ::close(fd);
  }
  return Error{uri_text(endpoint) + ": cannot bind a UDP socket (" + std::strerror(last_errno) +
               ")"};
}

UdpCrtpServer::~UdpCrtpServer() {
  ::close(fd_);
}

std::optional<wire::CrtpPacket> UdpCrtpServer::receive(std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  std::array<std::uint8_t, 64> datagram{};
  while (true) {
    sockaddr_storage from{};
    socklen_t from_size = sizeof from;
    const ssize_t size = ::recvfrom(fd_, datagram.data(), datagram.size(), MSG_DONTWAIT | MSG_TRUNC,
                                    reinterpret_cast<sockaddr*>(&from), &from_size);
    if (size >= 0) {
      wire::CrtpPacket packet;
      if (!to_packet(datagram.data(), size, packet)) {
        ++malformed_;
        continue;
      }
      ++datagrams_in_;
      const std::lock_guard lock(peer_mutex_);
      peer_ = from;
      peer_size_ = from_size;
      return packet;
    }
    const int err = errno;
    if (err == EINTR) continue;
    if (is_unreachable(err)) {
      ++refused_;
      continue;
    }
    if (err != EAGAIN && err != EWOULDBLOCK) return std::nullopt;
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    ::poll(&p, 1, static_cast<int>(std::min<std::chrono::milliseconds::rep>(left.count(), 60000)));
  }
}

bool UdpCrtpServer::send_to_peer(const wire::CrtpPacket& packet) {
  sockaddr_storage to{};
  socklen_t to_size = 0;
  {
    const std::lock_guard lock(peer_mutex_);
    to = peer_;
    to_size = peer_size_;
  }
  if (to_size == 0) return false;
  std::array<std::uint8_t, 64> datagram{};
  const std::size_t size = to_datagram(packet, datagram);
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (::sendto(fd_, datagram.data(), size, kSendFlags, reinterpret_cast<const sockaddr*>(&to),
                 to_size) == static_cast<ssize_t>(size)) {
      ++datagrams_out_;
      return true;
    }
    const int err = errno;
    if (err == EINTR) continue;
    if (is_unreachable(err)) {
      ++refused_;
      continue;
    }
    if (is_full(err)) ++send_full_;
    return false;
  }
  return false;
}

bool UdpCrtpServer::has_peer() const {
  const std::lock_guard lock(peer_mutex_);
  return peer_size_ != 0;
}

UdpLinkStats UdpCrtpServer::stats() const {
  return UdpLinkStats{datagrams_in_.load(), datagrams_out_.load(), malformed_.load(),
                      refused_.load(), send_full_.load()};
}

}  // namespace hoop::io
