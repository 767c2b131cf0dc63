#include "tools/hoopctl/exit_status.hpp"

#include <gtest/gtest.h>

#include <cerrno>

namespace hoop::hoopctl {
namespace {

TEST(HoopctlExitStatus, ConnectErrorsMapToWhatTheOperatorShouldDo) {
  const std::string path = "/run/hoopd/control.sock";
  struct Case {
    int error_number;
    int status;
    std::string message;
  };
  const Case cases[] = {
      {ENOENT, kNotRunning, "hoopd is not running (no socket at /run/hoopd/control.sock)"},
      {ENOTDIR, kNotRunning, "hoopd is not running (no socket at /run/hoopd/control.sock)"},
      {ECONNREFUSED, kNotRunning,
       "hoopd is not running (nothing listens on /run/hoopd/control.sock)"},
      {EACCES, kPermissionDenied,
       "permission denied on /run/hoopd/control.sock: join group hoop (sudo usermod -aG hoop "
       "$USER, then log in again)"},
      {EPERM, kPermissionDenied,
       "permission denied on /run/hoopd/control.sock: join group hoop (sudo usermod -aG hoop "
       "$USER, then log in again)"},
      {EAGAIN, kProtocolError,
       "hoopd at /run/hoopd/control.sock is not accepting connections (timed out)"},
      {ENAMETOOLONG, kUsage, "socket path too long: /run/hoopd/control.sock"},
      {EIO, kProtocolError, "cannot connect to /run/hoopd/control.sock: Input/output error"},
  };
  for (const auto& c : cases) {
    const Failure f = connect_failure(c.error_number, path);
    EXPECT_EQ(f.status, c.status) << c.error_number;
    EXPECT_EQ(f.message, c.message) << c.error_number;
  }
}

TEST(HoopctlExitStatus, RepliesMapToAcceptedRefusedOrNotLetIn) {
  control_socket::Reply reply;
  reply.ok = true;
  EXPECT_EQ(reply_status(reply), kAccepted);
  reply = control_socket::error_reply(
      "trigger is refused in TakingOff: it is accepted only in Hovering");
  EXPECT_EQ(reply_status(reply), kRefused);
  reply = control_socket::error_reply("not authorised: uid 1000 is not in group hoop (sudo ...)");
  EXPECT_EQ(reply_status(reply), kPermissionDenied);
  reply = control_socket::error_reply("too many clients (8)");
  EXPECT_EQ(reply_status(reply), kRefused);
}

TEST(HoopctlExitStatus, HelpListsEveryStatus) {
  const std::string help = exit_status_help();
  for (const char* line : {"  0  ", "  1  ", "  2  ", "  3  ", "  4  ", "  5  "}) {
    EXPECT_NE(help.find(line), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace hoop::hoopctl
