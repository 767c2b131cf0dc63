// CRTP over SocketCAN: the kernel's frame structs to and from the codec's CanFrameData, and
// the CAN_RAW socket set-up (can_pipe.hpp).

#include "io/link/can_pipe.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "core/util/check.hpp"

namespace hoop::io {
namespace {

static_assert(CAN_MTU == 16 && CANFD_MTU == 72, "the datagram sizes can_pipe.hpp documents");

constexpr int kMaxFramesPerReceive = 64;
constexpr int kSendFlags = MSG_DONTWAIT | MSG_NOSIGNAL;
using Datagram = std::array<std::uint8_t, 80>;  // larger than CANFD_MTU: oversize shows

bool is_full(int err) {
  return err == EAGAIN || err == EWOULDBLOCK || err == ENOBUFS;
}

// PipeSend::error is a static string: the reasons a CAN socket stops working for good.
std::string_view failure_reason(int err) {
  switch (err) {
    case ENETDOWN:
      return "CAN interface is down";
    case ENODEV:
    case ENXIO:
      return "CAN interface is gone";
    case EPIPE:
    case ECONNRESET:
      return "CAN socket's peer closed it";
    case EBADF:
    case ENOTSOCK:
      return "CAN socket is closed";
    default:
      return "CAN socket failed";
  }
}

wire::CanLinkIds checked_ids(std::uint32_t id) {
  auto ids = wire::can_link_ids(id);
  HOOP_CHECK(ids.ok(), (ids.ok() ? "" : ids.error().message));
  return *ids;
}

canid_t kernel_id(std::uint32_t id, bool extended) {
  return extended ? (id & CAN_EFF_MASK) | CAN_EFF_FLAG : id & CAN_SFF_MASK;
}

std::size_t to_kernel(const wire::CanFrameData& frame, Datagram& out) {
  if (frame.fd) {
    canfd_frame k{};
    k.can_id = kernel_id(frame.id, frame.extended);
    k.len = frame.len;
    k.flags = CANFD_BRS | CANFD_FDF;  // the data phase at the data bit rate
    std::memcpy(k.data, frame.data.data(), frame.len);
    std::memcpy(out.data(), &k, sizeof k);
    return sizeof k;
  }
  can_frame k{};
  k.can_id = kernel_id(frame.id, frame.extended);
  k.len = frame.len;
  std::memcpy(k.data, frame.data.data(), frame.len);
  std::memcpy(out.data(), &k, sizeof k);
  return sizeof k;
}

enum class Incoming { kFrame, kNotData, kMalformed };

// One datagram into a frame: kNotData for remote and error frames (traffic, not ours to read).
Incoming from_kernel(const Datagram& in, std::size_t size, bool fd_frames,
                     wire::CanFrameData& frame) {
  canid_t id = 0;
  if (size == CAN_MTU) {
    can_frame k{};
    std::memcpy(&k, in.data(), sizeof k);
    if (k.len > CAN_MAX_DLEN) return Incoming::kMalformed;
    id = k.can_id;
    frame.fd = false;
    frame.len = k.len;
    std::memcpy(frame.data.data(), k.data, k.len);
  } else if (size == CANFD_MTU && fd_frames) {
    canfd_frame k{};
    std::memcpy(&k, in.data(), sizeof k);
    if (k.len > CANFD_MAX_DLEN) return Incoming::kMalformed;
    id = k.can_id;
    frame.fd = true;
    frame.len = k.len;
    std::memcpy(frame.data.data(), k.data, k.len);
  } else {
    return Incoming::kMalformed;
  }
  if ((id & (CAN_ERR_FLAG | CAN_RTR_FLAG)) != 0) return Incoming::kNotData;
  frame.extended = (id & CAN_EFF_FLAG) != 0;
  frame.id = frame.extended ? id & CAN_EFF_MASK : id & CAN_SFF_MASK;
  return Incoming::kFrame;
}

bool hung_up(int fd) {
  pollfd p{fd, POLLIN | POLLRDHUP, 0};
  return ::poll(&p, 1, 0) == 1 && (p.revents & (POLLHUP | POLLRDHUP)) != 0;
}

class FdGuard {
 public:
  explicit FdGuard(int fd) : fd_(fd) {}
  ~FdGuard() {
    if (fd_ >= 0) ::close(fd_);
  }
  FdGuard(const FdGuard&) = delete;
  FdGuard& operator=(const FdGuard&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

Error fail(const uri::CanEndpoint& endpoint, const std::string& what) {
  return Error{"can://" + endpoint.ifname + ": " + what};
}

std::string errno_text(int err) {
  return std::strerror(err);
}

}  // namespace

Result<std::unique_ptr<CanPipe>> CanPipe::open(const uri::CanEndpoint& endpoint) {
  const auto ids = wire::can_link_ids(endpoint.id);
  if (!ids) return fail(endpoint, ids.error().message);
  FdGuard sock(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW));
  if (sock.get() < 0) {
    const int err = errno;
    if (err == EAFNOSUPPORT) {
      return fail(endpoint,
                  "this kernel has no SocketCAN (socket(PF_CAN) failed: " + errno_text(err) +
                      "); it needs CONFIG_CAN and CONFIG_CAN_RAW (modprobe can_raw)");
    }
    if (err == EPROTONOSUPPORT) {
      return fail(endpoint,
                  "this kernel has CAN but no raw CAN sockets (socket(PF_CAN, "
                  "SOCK_RAW, CAN_RAW) failed: " +
                      errno_text(err) + "); it needs CONFIG_CAN_RAW (modprobe can_raw)");
    }
    return fail(endpoint, "socket(PF_CAN, SOCK_RAW, CAN_RAW) failed: " + errno_text(err));
  }
  const unsigned index = ::if_nametoindex(endpoint.ifname.c_str());
  if (index == 0) {
    return fail(endpoint, "no network interface named '" + endpoint.ifname +
                              "' (if_nametoindex: " + errno_text(errno) + ")");
  }
  if (endpoint.fd) {
    const int on = 1;
    if (::setsockopt(sock.get(), SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
      return fail(endpoint,
                  "this kernel's raw CAN sockets cannot carry CAN FD frames "
                  "(setsockopt CAN_RAW_FD_FRAMES: " +
                      errno_text(errno) + ")");
    }
    ifreq request{};
    std::snprintf(request.ifr_name, sizeof request.ifr_name, "%s", endpoint.ifname.c_str());
    if (::ioctl(sock.get(), SIOCGIFMTU, &request) == 0 && request.ifr_mtu != CANFD_MTU) {
      return fail(endpoint, "fd=1, but interface '" + endpoint.ifname + "' has MTU " +
                                std::to_string(request.ifr_mtu) +
                                ", not CAN FD's 72 (ip link set " + endpoint.ifname +
                                " type can ... dbitrate ... fd on)");
    }
  }
  // Only the vehicle's data frames: its exact id, in its format, no remote frames.
  const wire::CanAddress from = ids->vehicle_to_host;
  can_filter filter{};
  filter.can_id = kernel_id(from.id, from.extended);
  filter.can_mask = (from.extended ? CAN_EFF_MASK : CAN_SFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG;
  if (::setsockopt(sock.get(), SOL_CAN_RAW, CAN_RAW_FILTER, &filter, sizeof filter) != 0) {
    return fail(endpoint, "setsockopt CAN_RAW_FILTER failed: " + errno_text(errno));
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (::bind(sock.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    return fail(endpoint, "cannot bind to interface '" + endpoint.ifname + "' (" +
                              errno_text(errno) + "): is it a CAN interface, and up?");
  }
  return std::unique_ptr<CanPipe>(
      new CanPipe(sock.release(), CanPipeOptions{endpoint.id, endpoint.fd}, *ids));
}

Result<std::unique_ptr<PacketPipe>> open_can_pipe(const uri::CanEndpoint& endpoint) {
  auto pipe = CanPipe::open(endpoint);
  if (!pipe) return pipe.error();
  return std::unique_ptr<PacketPipe>(std::move(pipe).value());
}

CanPipe::CanPipe(int fd, const CanPipeOptions& options)
    : CanPipe(fd, options, checked_ids(options.id)) {}

CanPipe::CanPipe(int fd, const CanPipeOptions& options, const wire::CanLinkIds& ids)
    : fd_(fd),
      fd_frames_(options.fd),
      encoder_(ids.host_to_vehicle, options.fd),
      reassembler_(ids.vehicle_to_host) {
  HOOP_CHECK(fd >= 0, "fd = " << fd);
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags < 0 || ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK) != 0) {
    failure_ = failure_reason(errno);
  }
}

CanPipe::~CanPipe() {
  ::close(fd_);
}

PipeSend CanPipe::send(const wire::CrtpPacket& packet) {
  PipeSend result;
  if (!failure_.empty()) {
    result.error = failure_;
    return result;
  }
  const wire::CanFrameList frames = encoder_.encode(packet);
  Datagram datagram{};
  for (const wire::CanFrameData& frame : frames.view()) {
    const std::size_t size = to_kernel(frame, datagram);
    while (::send(fd_, datagram.data(), size, kSendFlags) != static_cast<ssize_t>(size)) {
      const int err = errno;
      if (err == EINTR) continue;
      if (is_full(err)) {
        ++stats_.send_full;
      } else {
        failure_ = failure_reason(err);
        result.error = failure_;
      }
      return result;
    }
    ++stats_.frames_out;
  }
  ++stats_.packets_out;
  result.sent = true;
  return result;
}

std::optional<wire::CrtpPacket> CanPipe::receive() {
  if (!failure_.empty()) return std::nullopt;
  Datagram datagram{};
  for (int i = 0; i < kMaxFramesPerReceive; ++i) {
    const ssize_t size = ::recv(fd_, datagram.data(), datagram.size(), MSG_DONTWAIT | MSG_TRUNC);
    if (size < 0) {
      const int err = errno;
      if (err == EINTR) continue;
      if (err != EAGAIN && err != EWOULDBLOCK) failure_ = failure_reason(err);
      return std::nullopt;
    }
    // A raw CAN socket never yields an empty datagram; a stream-like peer (socketpair) that
    // closed does.
    if (size == 0 && hung_up(fd_)) {
      failure_ = failure_reason(EPIPE);
      return std::nullopt;
    }
    wire::CanFrameData frame;
    switch (from_kernel(datagram, static_cast<std::size_t>(size), fd_frames_, frame)) {
      case Incoming::kMalformed:
        ++stats_.malformed;
        continue;
      case Incoming::kNotData:
        ++stats_.not_data;
        continue;
      case Incoming::kFrame:
        break;
    }
    ++stats_.frames_in;
    if (auto packet = reassembler_.feed(frame)) return packet;
  }
  return std::nullopt;
}

CanPipeStats CanPipe::stats() const {
  CanPipeStats stats = stats_;
  stats.reassembly = reassembler_.counters();
  return stats;
}

}  // namespace hoop::io
