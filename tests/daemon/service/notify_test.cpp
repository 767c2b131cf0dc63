#include "daemon/service/notify.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

namespace hoop::daemon {
namespace {

// Plays the service manager: a datagram socket bound where NOTIFY_SOCKET points, as systemd
// binds /run/systemd/notify. Each test gets a fresh directory and environment.
class ServiceNotifyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/hoop-notify-XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
    path_ = dir_ + "/notify";
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    ASSERT_GE(fd_, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    ASSERT_LT(path_.size(), sizeof addr.sun_path);
    std::memcpy(addr.sun_path, path_.c_str(), path_.size() + 1);
    ASSERT_EQ(bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
    // A missing message fails the test instead of hanging it.
    timeval timeout{2, 0};
    ASSERT_EQ(setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout), 0);
    unsetenv("NOTIFY_SOCKET");
    unsetenv("WATCHDOG_USEC");
    unsetenv("WATCHDOG_PID");
  }
  void TearDown() override {
    if (fd_ >= 0) close(fd_);
    std::filesystem::remove_all(dir_);
    unsetenv("NOTIFY_SOCKET");
    unsetenv("WATCHDOG_USEC");
    unsetenv("WATCHDOG_PID");
  }

  void point_at_socket() { setenv("NOTIFY_SOCKET", path_.c_str(), 1); }

  std::optional<std::string> receive() {
    char buffer[4096];
    const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
    if (n < 0) return std::nullopt;
    return std::string(buffer, static_cast<std::size_t>(n));
  }

  std::string dir_;
  std::string path_;
  int fd_ = -1;
};

TEST_F(ServiceNotifyTest, SendsTheProtocolsExactMessages) {
  point_at_socket();
  ServiceNotifier notifier;
  EXPECT_TRUE(notifier.supervised());

  EXPECT_TRUE(notifier.ready());
  EXPECT_EQ(receive(), "READY=1");
  EXPECT_TRUE(notifier.status("flying trial 3"));
  EXPECT_EQ(receive(), "STATUS=flying trial 3");
  EXPECT_TRUE(notifier.watchdog());
  EXPECT_EQ(receive(), "WATCHDOG=1");
  EXPECT_TRUE(notifier.stopping());
  EXPECT_EQ(receive(), "STOPPING=1");
  EXPECT_EQ(notifier.last_error(), 0);
}

TEST_F(ServiceNotifyTest, ReloadingCarriesTheMonotonicTime) {
  point_at_socket();
  ServiceNotifier notifier;
  EXPECT_TRUE(notifier.reloading());
  const std::optional<std::string> message = receive();
  ASSERT_TRUE(message.has_value());
  const std::string prefix = "RELOADING=1\nMONOTONIC_USEC=";
  ASSERT_EQ(message->substr(0, prefix.size()), prefix);
  const std::string usec = message->substr(prefix.size());
  ASSERT_FALSE(usec.empty());
  EXPECT_EQ(usec.find_first_not_of("0123456789"), std::string::npos) << usec;
}

TEST_F(ServiceNotifyTest, StatusCannotInjectOtherAssignments) {
  point_at_socket();
  ServiceNotifier notifier;
  EXPECT_TRUE(notifier.status("armed\nREADY=1"));
  EXPECT_EQ(receive(), "STATUS=armed READY=1");
  EXPECT_TRUE(notifier.status(std::string_view("a\0b", 3)));
  EXPECT_EQ(receive(), "STATUS=a b");
}

TEST_F(ServiceNotifyTest, WithoutAManagerEveryCallIsAQuietNoOp) {
  ServiceNotifier notifier;
  EXPECT_FALSE(notifier.supervised());
  EXPECT_FALSE(notifier.ready());
  EXPECT_FALSE(notifier.reloading());
  EXPECT_FALSE(notifier.status("x"));
  EXPECT_FALSE(notifier.watchdog());
  EXPECT_FALSE(notifier.stopping());
  EXPECT_EQ(notifier.last_error(), 0);
  EXPECT_FALSE(notifier.watchdog_enabled());
  EXPECT_EQ(notifier.watchdog_interval_s(), 0.0);
}

TEST_F(ServiceNotifyTest, AFailedSendIsReportedNotThrown) {
  const std::string gone = dir_ + "/nobody-listens";
  setenv("NOTIFY_SOCKET", gone.c_str(), 1);
  ServiceNotifier notifier;
  EXPECT_TRUE(notifier.supervised());
  EXPECT_FALSE(notifier.ready());
  EXPECT_LT(notifier.last_error(), 0);
}

TEST_F(ServiceNotifyTest, WatchdogIntervalComesFromTheEnvironment) {
  setenv("WATCHDOG_USEC", "2000000", 1);
  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  ServiceNotifier notifier;
  EXPECT_TRUE(notifier.watchdog_enabled());
  EXPECT_DOUBLE_EQ(notifier.watchdog_interval_s(), 2.0);
}

TEST_F(ServiceNotifyTest, WatchdogWithoutPidStillCounts) {
  // systemd always sets WATCHDOG_PID, but sd_watchdog_enabled accepts its absence.
  setenv("WATCHDOG_USEC", "500000", 1);
  ServiceNotifier notifier;
  EXPECT_TRUE(notifier.watchdog_enabled());
  EXPECT_DOUBLE_EQ(notifier.watchdog_interval_s(), 0.5);
}

TEST_F(ServiceNotifyTest, AnotherProcesssWatchdogIsNotOurs) {
  setenv("WATCHDOG_USEC", "2000000", 1);
  setenv("WATCHDOG_PID", std::to_string(getpid() + 1).c_str(), 1);
  ServiceNotifier notifier;
  EXPECT_FALSE(notifier.watchdog_enabled());
  EXPECT_EQ(notifier.watchdog_interval_s(), 0.0);
}

TEST_F(ServiceNotifyTest, NoWatchdogWhenUnset) {
  point_at_socket();
  ServiceNotifier notifier;
  EXPECT_FALSE(notifier.watchdog_enabled());
  EXPECT_EQ(notifier.watchdog_interval_s(), 0.0);
}

}  // namespace
}  // namespace hoop::daemon
