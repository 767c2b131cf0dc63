// One connection's traffic: framing what arrives, answering it, and handing the replies to
// the socket without ever waiting for it.

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "daemon/control/control_server.hpp"
#include "daemon/control/server_client.hpp"

namespace hoop::control_socket {

using server_detail::Clock;

namespace {

constexpr std::size_t kReadChunk = 16 * 1024;
// A flood of bad lines is logged by its first few and a count, not line by line.
constexpr int kLoggedBadRequests = 5;

// Asked every few hundred milliseconds by status --watch: logged at debug, not info.
bool is_query(Command command) {
  return command == Command::kStatus || command == Command::kStats || command == Command::kTrial;
}

}  // namespace

bool ControlServer::backed_up(const Client& client) const {
  return client.out.size() >= options_.max_pending_output;
}

void ControlServer::serve(Client& client, short revents) {
  if (client.dead) return;
  if (revents & POLLNVAL) {
    close_client(client, LogLevel::kError, "invalid descriptor");
    return;
  }
  if ((revents & POLLOUT) && !flush(client)) return;
  // Requests left over from the last turn's share, unless the replies still back up.
  if (!client.dead && !client.unread.empty() && !backed_up(client)) {
    pump(client, std::move(client.unread));
  }
  if (!client.dead && !client.closing && !backed_up(client) && client.unread.empty() &&
      (revents & (POLLIN | POLLHUP | POLLERR))) {
    read_from(client);
  }
}

void ControlServer::read_from(Client& client) {
  std::array<char, kReadChunk> buffer;
  const ssize_t n = ::recv(client.fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
    close_client(client, LogLevel::kDebug, std::string("gone: ") + std::strerror(errno));
    return;
  }
  if (n == 0) {
    if (client.framer.mid_line()) {
      say(LogLevel::kInfo, "control: " + client.name +
                               " hung up in the middle of a line; that request does not run");
    }
    client.closing = true;
    flush(client);
    return;
  }
  client.last_input = now();
  pump(client, std::string(buffer.data(), static_cast<std::size_t>(n)));
}

// Frames and answers `bytes` while the replies fit and this turn's share of requests lasts,
// handing the replies to the socket as they grow; what is left waits in client.unread.
void ControlServer::pump(Client& client, std::string bytes) {
  std::string_view rest = bytes;
  int lines = 0;
  while (!client.dead) {
    const std::size_t taken = client.framer.feed(
        rest,
        [&](std::string_view line) { return handle_line(client, line) && ++lines < kLinesPerTurn; },
        [&] {
          return reject(client,
                        "request too long: more than " + std::to_string(options_.max_line) +
                            " bytes without a newline; the line is skipped",
                        std::nullopt);
        });
    rest.remove_prefix(taken);
    if (!flush(client) || rest.empty() || backed_up(client) || lines >= kLinesPerTurn) break;
  }
  if (!client.dead) client.unread = std::string(rest);
}

bool ControlServer::handle_line(Client& client, std::string_view line) {
  if (line.find_first_not_of(" \t\r") == std::string_view::npos) return true;  // blank lines
  if (client.emergency && client.closing) return false;  // its one request was answered
  auto request = parse_request(line);
  if (client.emergency) client.closing = true;  // one request in an emergency slot
  if (!request) return reject(client, request.error().message, request.error().id);
  const Command command = request->command;
  if (client.emergency && command != Command::kKill && command != Command::kLand) {
    return reject(client,
                  "too many clients (" + std::to_string(options_.max_clients) +
                      "): only kill and land are accepted until one leaves",
                  request->id);
  }
  Reply reply;
  try {
    reply = handler_.handle(*request, client.peer);
  } catch (const std::exception& e) {
    say(LogLevel::kError, "control: " + std::string(to_string(command)) + " from " + client.name +
                              " failed: " + e.what());
    reply = error_reply(std::string("internal error: ") + e.what());
  }
  std::string text = encode_reply(reply, request->id);
  if (text.size() > kMaxReplyBytes) {
    say(LogLevel::kError, "control: the reply to " + std::string(to_string(command)) + " is " +
                              std::to_string(text.size()) + " bytes, over the protocol's " +
                              std::to_string(kMaxReplyBytes));
    text = encode_reply(error_reply("internal error: the reply was too large"), request->id);
  }
  say(is_query(command) && reply.ok ? LogLevel::kDebug : LogLevel::kInfo,
      "control: " + std::string(to_string(command)) + " from " + client.name + ": " +
          (reply.ok ? "accepted" : "refused: " + reply.error) +
          (reply.state.empty() ? "" : " (" + reply.state + ")"),
      !is_query(command));
  return queue(client, text);
}

bool ControlServer::reject(Client& client, const std::string& error,
                           std::optional<std::uint64_t> id) {
  if (++client.bad_requests <= kLoggedBadRequests) {
    say(LogLevel::kWarning, "control: bad request from " + client.name + ": " + error);
  }
  return queue(client, encode_reply(error_reply(error), id));
}

// Appends one reply; false when framing should pause because the replies have backed up.
bool ControlServer::queue(Client& client, const std::string& line) {
  if (client.out.empty()) client.last_output = now();
  client.out += line;
  client.out += '\n';
  return !backed_up(client);
}

// Hands the socket what it takes; false when the client is gone.
bool ControlServer::flush(Client& client) {
  std::size_t sent = 0;
  while (sent < client.out.size()) {
    const ssize_t n = ::send(client.fd, client.out.data() + sent, client.out.size() - sent,
                             MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      break;
    } else {
      close_client(client, LogLevel::kDebug, std::string("gone: ") + std::strerror(errno));
      return false;
    }
  }
  if (sent > 0) {
    client.out.erase(0, sent);
    client.last_output = now();
  }
  if (client.closing && client.out.empty()) {
    close_client(client, LogLevel::kDebug, "closed the connection");
    return false;
  }
  return true;
}

void ControlServer::close_client(Client& client, LogLevel level, const std::string& why) {
  if (client.dead) return;
  ::close(client.fd);
  client.dead = true;
  say(level, "control: " + client.name + ": " + why);
  if (client.bad_requests > kLoggedBadRequests) {
    say(LogLevel::kWarning, "control: " + client.name + " sent " +
                                std::to_string(client.bad_requests) + " bad requests (the first " +
                                std::to_string(kLoggedBadRequests) + " are logged)");
  }
}

}  // namespace hoop::control_socket
