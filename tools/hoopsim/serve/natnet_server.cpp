// hoopsim serve's NatNet command socket and frame fan-out (natnet_server.hpp).

#include "tools/hoopsim/serve/natnet_server.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>

#include "io/wire/natnet_message.hpp"

namespace hoop::tools {

namespace wire = io::wire;

namespace {

constexpr int kMaxRequestsPerService = 64;  // a flood of requests must not hold the loop
constexpr int kSendFlags = MSG_DONTWAIT | MSG_NOSIGNAL;

}  // namespace

Result<std::unique_ptr<NatnetServer>> NatnetServer::open(const NatnetListen& listen,
                                                         const ServedBodies& bodies, Log log) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return Error{"--natnet: cannot open a UDP socket: " + std::string(strerror(errno))};
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(listen.port);
  // Commands come to the server's own address; a multicast group is where frames go, not an
  // address to receive unicast commands on.
  at.sin_addr.s_addr = listen.multicast ? htonl(INADDR_ANY) : listen.ip.s_addr;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0) {
    const int err = errno;
    ::close(fd);
    std::string text = "--natnet " + listen.text() + ": cannot bind the NatNet command port (" +
                       std::strerror(err) + ")";
    if (err == EADDRINUSE) text += ": is another hoopsim serve, or Motive, running on it?";
    return Error{text};
  }
  if (listen.multicast) {
    const unsigned char ttl = 1, loop = 1;  // this LAN, and members on this host
    ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  }
  return std::unique_ptr<NatnetServer>(new NatnetServer(fd, listen, bodies, std::move(log)));
}

NatnetServer::NatnetServer(int fd, const NatnetListen& listen, const ServedBodies& bodies, Log log)
    : fd_(fd), listen_(listen), log_(std::move(log)), buffer_(wire::kNatnetMaxDatagram + 1) {
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len) == 0) {
    port_ = ntohs(bound.sin_port);
  }
  listen_.port = port_;  // an ephemeral port: the data port follows the real one
  group_.sin_family = AF_INET;
  group_.sin_addr = listen_.ip;
  group_.sin_port = htons(listen_.data_port());
  modeldef_.resize(4096);
  const auto descriptions = model_descriptions(bodies);
  const auto n = wire::encode_modeldef(descriptions, kServeNatnetVersion, modeldef_);
  modeldef_.resize(n ? *n : 0);  // two short names always fit
}

NatnetServer::~NatnetServer() {
  ::close(fd_);
}

void NatnetServer::service(double t) {
  for (int i = 0; i < kMaxRequestsPerService; ++i) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buffer_.data(), buffer_.size(), MSG_DONTWAIT,
                                 reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) {
      if (errno == EINTR) continue;
      break;  // EAGAIN: nothing more; other errors (ICMP reports) carry no request
    }
    ++stats_.requests;
    answer({buffer_.data(), static_cast<std::size_t>(n)}, from, t);
  }
  // Multicast clients send no KEEPALIVE (they need none): only unicast ones expire.
  if (!listen_.multicast && t >= next_expiry_) {
    next_expiry_ = t + 0.5;
    for (const auto& gone : clients_.expire(t)) {
      log_("client gone " + to_text(gone) + " (silent for " +
           std::to_string(static_cast<int>(NatnetClients::kDefaultTimeoutS)) + " s)");
    }
  }
}

void NatnetServer::answer(std::span<const std::uint8_t> datagram, const sockaddr_in& from,
                          double t) {
  const auto header = wire::decode_header(datagram);
  if (!header) {
    ++stats_.malformed;
    return;
  }
  switch (static_cast<wire::NatnetMessage>(header->message_id)) {
    case wire::NatnetMessage::kConnect: {
      if (clients_.connect(from, t)) log_("client connected " + to_text(from));
      const auto info = wire::encode_server_info(server_info(listen_));
      send_to(from, info);
      return;
    }
    case wire::NatnetMessage::kRequestModelDef:
      clients_.heard(from, t);
      send_to(from, modeldef_);
      return;
    case wire::NatnetMessage::kKeepAlive:
      clients_.heard(from, t);
      return;
    case wire::NatnetMessage::kDisconnect:
      if (clients_.disconnect(from)) log_("client disconnected " + to_text(from));
      return;
    default:
      ++stats_.ignored;
      return;
  }
}

void NatnetServer::send_to(const sockaddr_in& to, std::span<const std::uint8_t> bytes) {
  if (::sendto(fd_, bytes.data(), bytes.size(), kSendFlags, reinterpret_cast<const sockaddr*>(&to),
               sizeof to) == static_cast<ssize_t>(bytes.size())) {
    return;
  }
  const int err = errno;
  if (std::has_single_bit(++stats_.send_failures)) {  // the 1st, 2nd, 4th, ...: seen, not a flood
    log_("natnet: cannot send to " + to_text(to) + " (" + std::strerror(err) + "); " +
         std::to_string(stats_.send_failures) + " failed so far");
  }
}

void NatnetServer::send_frame(std::span<const std::uint8_t> datagram) {
  if (listen_.multicast) {
    send_to(group_, datagram);
  } else {
    clients_.for_each([&](const sockaddr_in& c) { send_to(c, datagram); });
  }
  ++stats_.frames_sent;
}

}  // namespace hoop::tools
