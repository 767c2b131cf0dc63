#pragma once
// hoopctl's side of the control socket: connect, send one request line, read one reply line,
// each within a deadline. Blocking I/O driven by poll(), because hoopctl does one thing at a
// time and must never hang on a daemon that stopped answering.

#include <atomic>
#include <string>

#include "core/util/result.hpp"
#include "tools/hoopctl/exit_status.hpp"

namespace hoop::hoopctl {

class Connection {
 public:
  static Result<Connection, Failure> open(const std::string& path, double timeout_s);
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&&) = delete;
  ~Connection();

  // Sends `request` (one line, without "\n") and returns the reply line (without "\n").
  Result<std::string, Failure> call(const std::string& request, double timeout_s);

  // When set, a signal that interrupts a wait ends call() with a failure of status 0 while
  // *flag is true (Ctrl-C ending status --watch).
  void set_interrupt_flag(const std::atomic<bool>* flag) { interrupted_ = flag; }

 private:
  Connection(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  Result<bool, Failure> wait(short events, double deadline_s);

  int fd_;
  std::string path_;
  std::string pending_;  // bytes after the last reply's newline
  const std::atomic<bool>* interrupted_ = nullptr;
};

}  // namespace hoop::hoopctl
