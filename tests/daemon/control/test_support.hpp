#pragma once
// What the control server tests share: a fresh short socket directory (sockaddr_un allows 108
// bytes), a thread-safe log capture, a raw client with timeouts, a server on its thread, and a
// server turned by hand on a clock of the test's own (timeouts in virtual time).

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "daemon/control/control_server.hpp"

namespace hoop::control_socket::testing {

using namespace std::chrono_literals;

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

class LogCapture {
 public:
  Logger logger();
  std::vector<std::string> lines() const;
  // Whether a line containing `text` arrives before a generous deadline (tests/wait_until.hpp).
  bool wait_for(const std::string& text) const;
  bool contains(const std::string& text) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> lines_;
};

class TestClient {
 public:
  // Connects to `path`, or fails the test and returns an invalid client.
  explicit TestClient(const std::string& path);
  ~TestClient();
  TestClient(const TestClient&) = delete;
  TestClient& operator=(const TestClient&) = delete;

  bool connected() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  bool send(std::string_view bytes);  // all of it, blocking; false if the server hung up
  std::size_t send_some(std::string_view bytes);  // what the socket takes without blocking
  // The next line, without "\n"; nullopt on timeout or end of stream.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout = 60s);
  // Whether the server closes the connection within `timeout` (unread replies are skipped).
  bool closed_by_server(std::chrono::milliseconds timeout = 60s);
  // Sends one request line and parses the reply.
  std::optional<ReceivedReply> call(const std::string& request_line,
                                    std::chrono::milliseconds timeout = 60s);
  void close();

 private:
  int fd_ = -1;
  std::string pending_;
};

// A server running on its own thread; stops and joins on destruction.
class ServerThread {
 public:
  ServerThread(const ControlServerOptions& options, CommandHandler& handler, LogCapture& log);
  ~ServerThread();
  ControlServer& server() { return *server_; }

 private:
  std::unique_ptr<ControlServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A clock that moves only when the test advances it.
class FakeClock {
 public:
  using time_point = std::chrono::steady_clock::time_point;
  void advance(std::chrono::milliseconds by) { now_ += by; }
  std::function<time_point()> function() {
    return [this] { return now_; };
  }

 private:
  time_point now_{std::chrono::hours(1)};
};

// A server with no thread: the test turns its loop (ControlServer::turn), so what happens
// between two turns is exactly what the test did, and the server's timeouts read `clock`.
class ManualServer {
 public:
  ManualServer(ControlServerOptions options, CommandHandler& handler, LogCapture& log,
               FakeClock& clock);
  ControlServer& server() { return *server_; }
  // One turn that does not wait: everything the test's clients sent so far is in the sockets.
  void turn();

 private:
  std::unique_ptr<ControlServer> server_;
};

ControlServerOptions options_in(const TempDir& dir);

}  // namespace hoop::control_socket::testing
