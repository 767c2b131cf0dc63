#include "tests/daemon/control/test_support.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "tests/wait_until.hpp"

namespace hoop::control_socket::testing {

TempDir::TempDir() {
  char name[] = "/tmp/hoopctl-XXXXXX";
  if (::mkdtemp(name) == nullptr) ADD_FAILURE() << "mkdtemp: " << std::strerror(errno);
  path_ = name;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

Logger LogCapture::logger() {
  return [this](LogLevel, std::string_view line) {
    std::lock_guard lock(mutex_);
    lines_.emplace_back(line);
  };
}

std::vector<std::string> LogCapture::lines() const {
  std::lock_guard lock(mutex_);
  return lines_;
}

bool LogCapture::contains(const std::string& text) const {
  std::lock_guard lock(mutex_);
  for (const auto& line : lines_) {
    if (line.find(text) != std::string::npos) return true;
  }
  return false;
}

bool LogCapture::wait_for(const std::string& text) const {
  return hoop::testing::wait_until([&] { return contains(text); });
}

TestClient::TestClient(const std::string& path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
  fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ADD_FAILURE() << "connect " << path << ": " << std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
  }
}

TestClient::~TestClient() {
  close();
}

void TestClient::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool TestClient::send(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

std::size_t TestClient::send_some(std::string_view bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n =
        ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
  return sent;
}

std::optional<std::string> TestClient::read_line(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    if (const auto newline = pending_.find('\n'); newline != std::string::npos) {
      std::string line = pending_.substr(0, newline);
      pending_.erase(0, newline + 1);
      return line;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char buffer[65536];
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;
    pending_.append(buffer, static_cast<std::size_t>(n));
  }
}

bool TestClient::closed_by_server(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    char buffer[65536];
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) return true;
  }
  return false;
}

std::optional<ReceivedReply> TestClient::call(const std::string& request_line,
                                              std::chrono::milliseconds timeout) {
  // A send that fails is no failure yet: a server that turned us away hung up without
  // reading, and its reply is there to read.
  send(request_line + "\n");
  const auto line = read_line(timeout);
  if (!line) return std::nullopt;
  auto reply = parse_reply(*line);
  if (!reply) {
    ADD_FAILURE() << "unparsable reply " << *line << ": " << reply.error();
    return std::nullopt;
  }
  return *reply;
}

ServerThread::ServerThread(const ControlServerOptions& options, CommandHandler& handler,
                           LogCapture& log) {
  auto opened = ControlServer::open(options, handler, log.logger());
  if (!opened) {
    ADD_FAILURE() << opened.error().message;
    return;
  }
  server_ = std::move(opened).value();
  thread_ = std::thread([this] { server_->run(stop_); });
}

ServerThread::~ServerThread() {
  if (!server_) return;
  stop_ = true;
  server_->wake();
  thread_.join();
}

ManualServer::ManualServer(ControlServerOptions options, CommandHandler& handler, LogCapture& log,
                           FakeClock& clock) {
  options.clock = clock.function();
  auto opened = ControlServer::open(options, handler, log.logger());
  if (!opened) {
    ADD_FAILURE() << opened.error().message;
    return;
  }
  server_ = std::move(opened).value();
}

void ManualServer::turn() {
  ASSERT_TRUE(server_);
  ASSERT_TRUE(server_->turn(std::chrono::milliseconds(0)));
}

ControlServerOptions options_in(const TempDir& dir) {
  ControlServerOptions options;
  options.path = dir.file("c.sock");
  options.group = "";       // this process's primary group, without the missing-group warning
  options.max_clients = 8;  // as the shipped config/sim.yaml (control.max_clients)
  return options;
}

}  // namespace hoop::control_socket::testing
