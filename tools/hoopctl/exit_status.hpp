#pragma once
// hoopctl's exit statuses and how failures map onto them. Pure, so that the mapping (including
// the permission case, which a test running as root cannot provoke) is unit-tested.

#include <string>

#include "daemon/control/protocol.hpp"

namespace hoop::hoopctl {

enum ExitStatus : int {
  kAccepted = 0,
  kRefused = 1,
  kUsage = 2,
  kNotRunning = 3,
  kPermissionDenied = 4,
  kProtocolError = 5,  // or no reply in time
};

struct Failure {
  int status = kProtocolError;
  std::string message;
};

// Why connect() to the socket at `path` failed (its errno), as the operator should read it.
Failure connect_failure(int error_number, const std::string& path);

// Accepted (0), refused (1), or not let in by the daemon's credential check (4).
int reply_status(const control_socket::Reply& reply);

// The "Exit status" section of --help.
std::string exit_status_help();

}  // namespace hoop::hoopctl
