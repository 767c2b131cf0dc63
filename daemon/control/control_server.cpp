#include "daemon/control/control_server.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "daemon/control/server_client.hpp"

namespace hoop::control_socket {

using server_detail::Clock;
using server_detail::describe;
using server_detail::seconds_text;

namespace {

constexpr int kMaxPollWaitMs = 100;
// An emergency slot is for a request sent with the connect, not for waiting in.
constexpr double kEmergencyIdleS = 2.0;
constexpr double kLogBurst = 50.0;      // lines
constexpr double kLogPerSecond = 10.0;  // lines

}  // namespace

Result<std::unique_ptr<ControlServer>> ControlServer::open(const ControlServerOptions& options,
                                                           CommandHandler& handler, Logger log) {
  if (options.max_clients < 1) {
    return Error{"control socket: max_clients must be at least 1, found " +
                 std::to_string(options.max_clients)};
  }
  if (options.max_line < 16) return Error{"control socket: max_line must be at least 16 bytes"};
  if (options.max_pending_output < options.max_line) {
    return Error{"control socket: max_pending_output must be at least max_line"};
  }
  if (!(options.idle_timeout_s > 0)) return Error{"control socket: idle_timeout_s must be > 0"};

  const SocketGroup group = resolve_group(options.group, log);
  const auto socket = listen_on(options.path, group, std::max(16, 2 * options.max_clients), log);
  if (!socket) return socket.error();
  const int wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd < 0) {
    const std::string why = std::strerror(errno);
    ::close(socket->fd);
    remove_socket_file(options.path, *socket);
    return Error{"control socket: cannot create an eventfd: " + why};
  }
  AccessPolicy policy{::geteuid(), group.gid, group.name, &system_groups};
  if (log) {
    log(LogLevel::kInfo,
        "control socket listening on " + options.path + " (mode 0660, group " + group.name + ")");
  }
  return std::unique_ptr<ControlServer>(
      new ControlServer(options, handler, std::move(log), *socket, wake_fd, std::move(policy)));
}

ControlServer::ControlServer(const ControlServerOptions& options, CommandHandler& handler,
                             Logger log, ListeningSocket socket, int wake_fd, AccessPolicy policy)
    : options_(options),
      handler_(handler),
      log_(std::move(log)),
      socket_(socket),
      wake_fd_(wake_fd),
      policy_(std::move(policy)),
      idle_text_(seconds_text(options.idle_timeout_s)) {}

ControlServer::~ControlServer() {
  for (const auto& client : clients_) {
    if (!client->dead) ::close(client->fd);
  }
  ::close(socket_.fd);
  remove_socket_file(options_.path, socket_);
  ::close(wake_fd_);
}

void ControlServer::wake() {
  const std::uint64_t one = 1;
  if (::write(wake_fd_, &one, sizeof one) < 0) {
    // Full counter (EAGAIN): a wake-up is already pending, which is all we want.
  }
}

// The log is rate limited as a whole (a token bucket: kLogBurst lines, kLogPerSecond more each
// second), whatever the clients do: under abuse the journal gets a steady trickle and a count
// of what was left out, not megabytes. Errors the server itself meets, and the operators'
// commands with their outcome (`essential`), are never left out.
void ControlServer::say(LogLevel level, const std::string& text, bool essential) const {
  if (!log_) return;
  if (!essential && level != LogLevel::kError && level != LogLevel::kDebug) {
    const auto t = now();
    log_tokens_ = std::min(
        kLogBurst,
        log_tokens_ + kLogPerSecond * std::chrono::duration<double>(t - log_refilled_).count());
    log_refilled_ = t;
    if (log_tokens_ < 1.0) {
      ++log_suppressed_;
      return;
    }
    log_tokens_ -= 1.0;
    if (log_suppressed_ > 0) {
      log_(LogLevel::kWarning, "control: " + std::to_string(log_suppressed_) +
                                   " log lines left out (more than " +
                                   std::to_string(static_cast<int>(kLogPerSecond)) + " a second)");
      log_suppressed_ = 0;
    }
  }
  log_(level, text);
}

Clock::time_point ControlServer::now() const {
  return options_.clock ? options_.clock() : Clock::now();
}

int ControlServer::poll_timeout_ms(std::chrono::milliseconds max_wait) const {
  const auto now = this->now();
  auto wait = std::max(max_wait, std::chrono::milliseconds(0));
  const auto seconds = [](double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  const auto until = [&](Clock::time_point deadline) {
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(deadline - now);
    wait = std::clamp(ms, std::chrono::milliseconds(0), wait);
  };
  for (const auto& client : clients_) {
    until(client->last_input +
          seconds(client->emergency ? kEmergencyIdleS : options_.idle_timeout_s));
    if (!client->out.empty()) until(client->last_output + seconds(options_.unread_timeout_s));
    // Requests read but not yet answered (the per-turn share ran out): no waiting.
    if (!client->unread.empty() && !backed_up(*client)) wait = std::chrono::milliseconds(0);
  }
  return static_cast<int>(wait.count());
}

void ControlServer::run(const std::atomic<bool>& stop) {
  while (!stop.load()) {
    if (!turn(std::chrono::milliseconds(kMaxPollWaitMs))) return;
  }
}

bool ControlServer::turn(std::chrono::milliseconds max_wait) {
  fds_.clear();
  fds_.push_back({socket_.fd, POLLIN, 0});
  fds_.push_back({wake_fd_, POLLIN, 0});
  for (const auto& client : clients_) {
    // A client whose replies back up is not read: its requests wait in its socket.
    short events = client->closing || backed_up(*client) ? 0 : POLLIN;
    if (!client->out.empty()) events |= POLLOUT;
    fds_.push_back({client->fd, events, 0});
  }
  const int ready = ::poll(fds_.data(), fds_.size(), poll_timeout_ms(max_wait));
  if (ready < 0 && errno != EINTR) {
    say(LogLevel::kError, std::string("control socket: poll: ") + std::strerror(errno));
    return false;
  }
  if (ready < 0) fds_.assign(fds_.size(), {0, 0, 0});  // EINTR: nothing is ready
  if (fds_[1].revents & POLLIN) {
    std::uint64_t count = 0;
    if (::read(wake_fd_, &count, sizeof count) < 0) {
      // EAGAIN: another thread's wake-up was already consumed.
    }
  }
  // Clients first (those with requests left from the last turn's share too, ready or not):
  // accepting appends to clients_, past the entries fds_ describes.
  const std::size_t polled = clients_.size();
  for (std::size_t i = 0; i < polled; ++i) serve(*clients_[i], fds_[i + 2].revents);
  if (fds_[0].revents & POLLIN) accept_clients();
  for (const auto& client : clients_) close_stale(*client);
  std::erase_if(clients_, [](const auto& client) { return client->dead; });
  return true;
}

void ControlServer::accept_clients() {
  while (true) {
    const int fd = ::accept4(socket_.fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EINTR || errno == ECONNABORTED) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) {
        // Out of descriptors, most likely: the connection waits in the backlog; retried on the
        // next wake-up, which comes within 100 ms.
        say(LogLevel::kError, std::string("control socket: accept: ") + std::strerror(errno));
      }
      return;
    }
    const auto peer = peer_credentials(fd);
    if (!peer) {
      say(LogLevel::kWarning, "control socket: dropped a connection: " + peer.error().message);
      ::close(fd);
      continue;
    }
    if (!authorised(*peer, policy_)) {
      turn_away(fd, *peer, refusal_message(*peer, policy_, user_name(peer->uid)), true);
      continue;
    }
    const auto ordinary = std::count_if(clients_.begin(), clients_.end(),
                                        [](const auto& c) { return !c->dead && !c->emergency; });
    if (ordinary >= options_.max_clients) {
      accept_emergency(fd, *peer);
      continue;
    }
    clients_.push_back(std::make_unique<Client>(fd, *peer, options_.max_line, now()));
    say(LogLevel::kDebug, "control: connection from " + clients_.back()->name);
  }
}

// The table of ordinary clients is full: an emergency slot, the oldest one given up if need
// be, and whatever the connection has already sent read now.
void ControlServer::accept_emergency(int fd, const PeerCredentials& peer) {
  std::vector<Client*> held;
  for (const auto& c : clients_) {
    if (!c->dead && c->emergency) held.push_back(c.get());
  }
  if (static_cast<int>(held.size()) >= kEmergencySlots) {
    close_client(*held.front(), LogLevel::kWarning,
                 "evicted from its emergency slot by a newer connection");
  }
  clients_.push_back(std::make_unique<Client>(fd, peer, options_.max_line, now()));
  Client& client = *clients_.back();
  client.emergency = true;
  say(LogLevel::kInfo, "control: " + client.name + " in an emergency slot (" +
                           std::to_string(options_.max_clients) +
                           " clients connected): kill and land only");
  read_from(client);
}

void ControlServer::turn_away(int fd, const PeerCredentials& peer, const std::string& error,
                              bool refused) {
  // Best effort: a fresh socket's buffer takes one short line, and nobody waits for it.
  const std::string line = encode_reply(error_reply(error), std::nullopt) + "\n";
  if (::send(fd, line.data(), line.size(), MSG_NOSIGNAL | MSG_DONTWAIT) < 0) {
    // The peer is gone already; there is no one left to tell.
  }
  ::close(fd);
  say(LogLevel::kWarning, std::string("control: ") + (refused ? "refused " : "turned away ") +
                              describe(peer) + ": " + error);
}

void ControlServer::close_stale(Client& client) {
  if (client.dead) return;
  const auto now = this->now();
  const auto since = [&](Clock::time_point t) {
    return std::chrono::duration<double>(now - t).count();
  };
  if (!client.out.empty() && since(client.last_output) >= options_.unread_timeout_s) {
    close_client(client, LogLevel::kWarning,
                 "does not read its replies (" + std::to_string(client.out.size()) +
                     " bytes unsent for " + seconds_text(options_.unread_timeout_s) +
                     "); disconnected");
  } else if (client.emergency && since(client.last_input) >= kEmergencyIdleS) {
    close_client(client, LogLevel::kInfo, "no request in its emergency slot; closed");
  } else if (since(client.last_input) >= options_.idle_timeout_s) {
    close_client(client, LogLevel::kInfo, "no request for " + idle_text_ + "; closed");
  }
}

}  // namespace hoop::control_socket
