#include "tools/hoopctl/exit_status.hpp"

#include <cerrno>
#include <cstring>

namespace hoop::hoopctl {

Failure connect_failure(int error_number, const std::string& path) {
  switch (error_number) {
    case ENOENT:
    case ENOTDIR:
      return {kNotRunning, "hoopd is not running (no socket at " + path + ")"};
    case ECONNREFUSED:
      return {kNotRunning, "hoopd is not running (nothing listens on " + path + ")"};
    case EACCES:
    case EPERM:
      return {kPermissionDenied,
              "permission denied on " + path +
                  ": join group hoop (sudo usermod -aG hoop $USER, then log in again)"};
    case EAGAIN:
    case ETIMEDOUT:
      return {kProtocolError, "hoopd at " + path + " is not accepting connections (timed out)"};
    case ENAMETOOLONG:
      return {kUsage, "socket path too long: " + path};
    default:
      return {kProtocolError, "cannot connect to " + path + ": " + std::strerror(error_number)};
  }
}

int reply_status(const control_socket::Reply& reply) {
  if (reply.ok) return kAccepted;
  if (reply.error.rfind(control_socket::kNotAuthorisedPrefix, 0) == 0) return kPermissionDenied;
  return kRefused;
}

std::string exit_status_help() {
  return "Exit status:\n"
         "  0  the daemon accepted the command\n"
         "  1  the daemon refused it (the reason is printed)\n"
         "  2  usage error\n"
         "  3  hoopd is not running (no socket, nothing listening, or it went away)\n"
         "  4  permission denied (join group hoop: sudo usermod -aG hoop $USER, then log in "
         "again)\n"
         "  5  protocol error, or no reply within --timeout\n"
         "status --watch exits 0 on Ctrl-C.";
}

}  // namespace hoop::hoopctl
