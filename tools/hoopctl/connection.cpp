#include "tools/hoopctl/connection.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "daemon/control/protocol.hpp"

namespace hoop::hoopctl {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string seconds(double s) {
  std::string text = std::to_string(s);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text + " s";
}

Failure gone() {
  return {kNotRunning, "hoopd is not running (it closed the connection)"};
}

}  // namespace

Result<Connection, Failure> Connection::open(const std::string& path, double timeout_s) {
  sockaddr_un address{};
  if (path.size() >= sizeof address.sun_path) return connect_failure(ENAMETOOLONG, path);
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return Failure{kProtocolError, std::string("socket: ") + std::strerror(errno)};
  // A Unix connect() blocks only while the daemon's backlog is full; SO_SNDTIMEO bounds that.
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(timeout_s);
  tv.tv_usec = static_cast<suseconds_t>((timeout_s - std::floor(timeout_s)) * 1e6);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    const int err = errno;
    ::close(fd);
    return connect_failure(err, path);
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  return Connection(fd, path);
}

Connection::Connection(Connection&& other) noexcept
    : fd_(other.fd_),
      path_(std::move(other.path_)),
      pending_(std::move(other.pending_)),
      interrupted_(other.interrupted_) {
  other.fd_ = -1;
}

Connection::~Connection() {
  if (fd_ >= 0) ::close(fd_);
}

Result<bool, Failure> Connection::wait(short events, double deadline_s) {
  while (true) {
    const double left = deadline_s - now_s();
    if (left <= 0) return Failure{kProtocolError, ""};
    pollfd p{fd_, events, 0};
    const int rc = ::poll(&p, 1, static_cast<int>(std::ceil(left * 1000)));
    if (rc > 0) return true;
    if (rc < 0 && errno == EINTR && interrupted_ && interrupted_->load()) {
      return Failure{kAccepted, "interrupted"};
    }
    if (rc < 0 && errno != EINTR) {
      return Failure{kProtocolError, std::string("poll: ") + std::strerror(errno)};
    }
  }
}

Result<std::string, Failure> Connection::call(const std::string& request, double timeout_s) {
  const double deadline = now_s() + timeout_s;
  const auto waited = [&](short events) -> Result<bool, Failure> {
    auto r = wait(events, deadline);
    if (!r && r.error().message.empty()) {
      return Failure{kProtocolError,
                     "no reply from hoopd on " + path_ + " within " + seconds(timeout_s)};
    }
    return r;
  };
  const std::string line = request + "\n";
  for (std::size_t sent = 0; sent < line.size();) {
    const ssize_t n = ::send(fd_, line.data() + sent, line.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
    } else if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
      if (auto w = waited(POLLOUT); !w) return w.error();
    } else {
      // The daemon may have answered and hung up before reading us (a refusal, or too many
      // clients): its reply is still there to read.
      break;
    }
  }
  char buffer[16 * 1024];
  while (true) {
    if (const auto newline = pending_.find('\n'); newline != std::string::npos) {
      std::string reply = pending_.substr(0, newline);
      pending_.erase(0, newline + 1);
      return reply;
    }
    if (pending_.size() > control_socket::kMaxReplyBytes) {
      return Failure{kProtocolError, "protocol error: a reply longer than " +
                                         std::to_string(control_socket::kMaxReplyBytes) + " bytes"};
    }
    if (auto w = waited(POLLIN); !w) return w.error();
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n > 0) {
      pending_.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      return gone();
    }
  }
}

}  // namespace hoop::hoopctl
