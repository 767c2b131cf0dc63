#pragma once
// The daemon's control socket server (protocol.hpp): a single thread that multiplexes a few
// operator connections with poll(). It parses, authorises and hands each command to a
// CommandHandler; what a command means is the handler's business.
//
// Nothing a client does can stall the loop or grow memory without bound: sockets are
// non-blocking, a request line is bounded (over-long ones are answered and skipped), unsent
// output is bounded (at max_pending_output the server stops reading that client's requests
// until it takes its replies, so a client may pipeline as deep as it likes; one that takes
// none for unread_timeout_s is disconnected), each client gets at most kLinesPerTurn requests
// answered per turn of the loop (so one that pipelines deep cannot hold up the others), clients
// are bounded, and idle clients are closed.
//
// `kill` and `land` get through whatever the other clients do (docs/operating.md "Who may do
// what"): when max_clients ordinary clients are connected, a new connection takes one of
// kEmergencySlots extra places, evicting the oldest such connection when they are all taken.
// There it may send one request: kill or land are answered, anything else is told the table is
// full; then it is closed. A request already waiting when the connection is accepted is read
// at once, so a kill sent with its connect is answered in the turn that accepts it.

#include <poll.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/util/result.hpp"
#include "daemon/control/log.hpp"
#include "daemon/control/peer.hpp"
#include "daemon/control/protocol.hpp"
#include "daemon/control/socket_file.hpp"

namespace hoop::control_socket {

// The path, the group and the most clients are the config's (config::control_socket_settings:
// control.*, or hoopd --socket), none of their own: an empty path and a most under 1 are
// refused; an empty group is the daemon's own primary one. The rest have no config key: they
// are the protocol's bounds.
struct ControlServerOptions {
  std::string path;
  std::string group;
  int max_clients = 0;
  std::size_t max_line = kMaxRequestBytes;
  std::size_t max_pending_output = kMaxReplyBytes;
  double idle_timeout_s = 300;   // no request for this long: closed
  double unread_timeout_s = 10;  // replies waiting, none taken for this long: closed
  // The clock of those timeouts: empty is steady_clock's (the daemon); tests pass their own
  // and turn the loop by hand (ControlServer::turn), so timeouts are tested in virtual time.
  std::function<std::chrono::steady_clock::time_point()> clock;
};

class CommandHandler {
 public:
  virtual ~CommandHandler() = default;
  // Called on the server thread, one command at a time. Should answer quickly: every client
  // waits while it runs. An exception becomes an "internal error" reply.
  virtual Reply handle(const Request& request, const PeerCredentials& peer) = 0;
};

class ControlServer {
 public:
  static constexpr int kEmergencySlots = 2;
  static constexpr int kLinesPerTurn = 16;

  // Binds the socket (see listen_on() for what happens to the path); the handler and the server
  // must outlive run(). `log` may be empty.
  static Result<std::unique_ptr<ControlServer>> open(const ControlServerOptions& options,
                                                     CommandHandler& handler, Logger log);
  ~ControlServer();  // closes every connection and unlinks the socket file
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  // Serves until `stop` is true, which is noticed within 100 ms, or at once after wake().
  // Call from one thread at a time.
  void run(const std::atomic<bool>& stop);
  // One turn of run()'s loop: waits up to `max_wait` (less when a timeout falls due sooner)
  // for the sockets, serves what is ready, and closes what has timed out. False after a poll
  // error (logged), when run() would return.
  bool turn(std::chrono::milliseconds max_wait);

  // Makes run() look at `stop` now. Safe from any thread and from a signal handler.
  void wake();

  const std::string& path() const { return options_.path; }

 private:
  struct Client;
  ControlServer(const ControlServerOptions& options, CommandHandler& handler, Logger log,
                ListeningSocket socket, int wake_fd, AccessPolicy policy);

  void accept_clients();
  void accept_emergency(int fd, const PeerCredentials& peer);
  void turn_away(int fd, const PeerCredentials& peer, const std::string& error, bool refused);
  void serve(Client& client, short revents);
  void read_from(Client& client);
  void pump(Client& client, std::string bytes);
  bool handle_line(Client& client, std::string_view line);
  bool reject(Client& client, const std::string& error, std::optional<std::uint64_t> id);
  bool queue(Client& client, const std::string& line);
  bool flush(Client& client);
  bool backed_up(const Client& client) const;
  void close_stale(Client& client);
  void close_client(Client& client, LogLevel level, const std::string& why);
  int poll_timeout_ms(std::chrono::milliseconds max_wait) const;
  std::chrono::steady_clock::time_point now() const;
  // `essential`: an operator's command and its outcome, never left out by the rate limit.
  void say(LogLevel level, const std::string& text, bool essential = false) const;

  ControlServerOptions options_;
  CommandHandler& handler_;
  Logger log_;
  ListeningSocket socket_;
  int wake_fd_;
  AccessPolicy policy_;
  std::string idle_text_;  // "300 s", for the log
  std::vector<std::unique_ptr<Client>> clients_;
  std::vector<pollfd> fds_;  // turn()'s, kept to reuse its storage
  // The log's rate limit (say()).
  mutable double log_tokens_ = 50.0;
  mutable std::chrono::steady_clock::time_point log_refilled_{};
  mutable std::uint64_t log_suppressed_ = 0;
};

}  // namespace hoop::control_socket
