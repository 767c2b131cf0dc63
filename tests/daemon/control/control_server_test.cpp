// The server with well-behaved clients, and its life on the filesystem.

#include "daemon/control/control_server.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "tests/daemon/control/fake_handler.hpp"
#include "tests/daemon/control/test_support.hpp"
#include "tests/wait_until.hpp"

namespace hoop::control_socket::testing {
namespace {

std::string peer_text() {
  return "pid " + std::to_string(::getpid()) + " uid " + std::to_string(::geteuid()) + " gid " +
         std::to_string(::getegid());
}

TEST(ControlServer, AnswersRealClients) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);
  TestClient client(dir.file("c.sock"));
  ASSERT_TRUE(client.connected());

  ASSERT_TRUE(client.send(R"({"v":1,"id":7,"cmd":"arm"})"
                          "\n"));
  EXPECT_EQ(client.read_line(), R"({"v":1,"id":7,"ok":true,"state":"Armed","message":"armed"})");

  const auto refused = client.call(R"({"v":1,"id":8,"cmd":"trigger"})");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->id, 8u);
  EXPECT_FALSE(refused->reply.ok);
  EXPECT_EQ(refused->reply.error,
            "trigger is refused in TakingOff: it is accepted only in Hovering");

  const auto status = client.call(R"({"v":1,"cmd":"status"})");
  ASSERT_TRUE(status);
  EXPECT_EQ(status->id, std::nullopt);
  ASSERT_TRUE(status->reply.data.is_object());
  EXPECT_EQ(status->reply.data.at("state").get<std::string>(), "Hovering");

  EXPECT_EQ(handler.calls(), (std::vector{Command::kArm, Command::kTrigger, Command::kStatus}));
  const auto peer = handler.peers().front();
  EXPECT_EQ(peer.pid, ::getpid());
  EXPECT_EQ(peer.uid, ::geteuid());
  EXPECT_EQ(peer.gid, ::getegid());
}

TEST(ControlServer, AnswersPipelinedRequestsInOrder) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);
  TestClient client(dir.file("c.sock"));
  std::string batch;
  for (int id = 0; id < 50; ++id) {
    batch += encode_request({static_cast<std::uint64_t>(id), kCommands[id % kCommands.size()]});
    batch += id % 2 ? "\r\n" : "\n\n";  // CRLF and blank lines are fine
  }
  ASSERT_TRUE(client.send(batch));
  for (std::uint64_t id = 0; id < 50; ++id) {
    const auto line = client.read_line();
    ASSERT_TRUE(line);
    const auto reply = parse_reply(*line);
    ASSERT_TRUE(reply.ok()) << *line;
    EXPECT_EQ(reply->id, id);
  }
}

TEST(ControlServer, LogsEveryCommandWithThePeer) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);
  TestClient client(dir.file("c.sock"));
  ASSERT_TRUE(client.call(R"({"v":1,"cmd":"arm"})"));
  ASSERT_TRUE(client.call(R"({"v":1,"cmd":"trigger"})"));
  ASSERT_TRUE(client.call(R"({"v":1,"cmd":"fly"})"));
  EXPECT_TRUE(log.wait_for("control: arm from " + peer_text() + ": accepted (Armed)"));
  EXPECT_TRUE(log.wait_for("control: trigger from " + peer_text() +
                           ": refused: trigger is refused in TakingOff: it is accepted only in "
                           "Hovering (TakingOff)"));
  EXPECT_TRUE(log.wait_for("control: bad request from " + peer_text() + ": unknown command 'fly'"));
}

TEST(ControlServer, AHandlerExceptionBecomesAnInternalError) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);
  TestClient client(dir.file("c.sock"));
  const auto reply = client.call(R"({"v":1,"id":1,"cmd":"land"})");
  ASSERT_TRUE(reply);
  EXPECT_FALSE(reply->reply.ok);
  EXPECT_EQ(reply->reply.error, "internal error: the landing planner fell over");
  EXPECT_TRUE(client.call(R"({"v":1,"cmd":"status"})"));  // and the server carries on
}

TEST(ControlServer, TheSocketIsForTheGroupOnly) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ControlServerOptions options = options_in(dir);
  options.path = dir.file("run/c.sock");  // a directory to create
  {
    ServerThread running(options, handler, log);
    struct stat st {};
    ASSERT_EQ(::stat(dir.file("run").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0770u);
    ASSERT_EQ(::stat(options.path.c_str(), &st), 0);
    EXPECT_TRUE(S_ISSOCK(st.st_mode));
    EXPECT_EQ(st.st_mode & 07777, 0660u);
    EXPECT_EQ(st.st_gid, ::getegid());
    EXPECT_TRUE(log.contains("control socket listening on " + options.path));
  }
  EXPECT_FALSE(std::filesystem::exists(options.path)) << "unlinked on destruction";
  EXPECT_TRUE(std::filesystem::exists(dir.file("run"))) << "the directory stays";
}

TEST(ControlServer, AMissingGroupIsOneWarning) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ControlServerOptions options = options_in(dir);
  options.group = "hoop-no-such-group";
  ServerThread running(options, handler, log);
  int warnings = 0;
  for (const auto& line : log.lines()) {
    warnings += line.find("group 'hoop-no-such-group' does not exist") != std::string::npos;
  }
  EXPECT_EQ(warnings, 1);
  TestClient client(options.path);
  EXPECT_TRUE(client.call(R"({"v":1,"cmd":"status"})"));
}

TEST(ControlServer, ASecondServerOnThePathIsRefused) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ServerThread first(options_in(dir), handler, log);
  const auto second = ControlServer::open(options_in(dir), handler, log.logger());
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.error().message, "another hoopd is already listening on " + dir.file("c.sock") +
                                        "; stop it first or use --socket PATH");
  TestClient client(dir.file("c.sock"));  // the first one is undisturbed
  EXPECT_TRUE(client.call(R"({"v":1,"cmd":"status"})"));
}

TEST(ControlServer, AStaleSocketFileIsReplaced) {
  TempDir dir;
  const std::string path = dir.file("c.sock");
  {
    // A daemon that died without cleaning up: the file stays, nobody listens.
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strcpy(address.sun_path, path.c_str());
    ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
    ::close(fd);
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  FakeHandler handler;
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);
  EXPECT_TRUE(log.contains("removed the stale socket " + path));
  TestClient client(path);
  EXPECT_TRUE(client.call(R"({"v":1,"cmd":"status"})"));
}

TEST(ControlServer, RefusesToReplaceWhatIsNotASocket) {
  TempDir dir;
  std::ofstream(dir.file("c.sock")) << "precious";
  FakeHandler handler;
  const auto server = ControlServer::open(options_in(dir), handler, {});
  ASSERT_FALSE(server.ok());
  EXPECT_EQ(server.error().message,
            dir.file("c.sock") + " exists and is not a socket; remove it or use --socket PATH");
  EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("c.sock")));
}

TEST(ControlServer, ErrorsNameThePathAndTheReason) {
  TempDir dir;
  FakeHandler handler;
  ControlServerOptions options = options_in(dir);
  options.path = dir.file("a/b/c.sock");
  auto server = ControlServer::open(options, handler, {});
  ASSERT_FALSE(server.ok());
  EXPECT_EQ(server.error().message,
            "cannot create " + dir.file("a/b") + ": No such file or directory; use --socket PATH");
  options.path = dir.file(std::string(120, 'x'));
  server = ControlServer::open(options, handler, {});
  ASSERT_FALSE(server.ok());
  EXPECT_NE(server.error().message.find("bytes long; a Unix socket path must be shorter than 108"),
            std::string::npos);
}

// The options have no path or client count of their own (the config's control.*): left
// unset, each is refused by name rather than opened somewhere.
TEST(ControlServer, OptionsLeftUnsetAreRefused) {
  FakeHandler handler;
  auto server = ControlServer::open(ControlServerOptions{}, handler, {});
  ASSERT_FALSE(server.ok());
  EXPECT_EQ(server.error().message, "control socket: max_clients must be at least 1, found 0");
  ControlServerOptions options;
  options.max_clients = 8;
  server = ControlServer::open(options, handler, {});
  ASSERT_FALSE(server.ok());
  EXPECT_EQ(server.error().message, "the control socket path is empty");
}

TEST(ControlServer, RunLooksAtStopWithoutAWakeUp) {
  TempDir dir;
  FakeHandler handler;
  auto server = ControlServer::open(options_in(dir), handler, {});
  ASSERT_TRUE(server.ok());
  std::atomic<bool> stop{false}, returned{false}, turning{false};
  std::thread thread([&] {
    turning = true;
    server.value()->run(stop);
    returned = true;
  });
  ASSERT_TRUE(hoop::testing::wait_until([&] { return turning.load(); }));
  stop = true;  // no wake(): the loop looks at least every 100 ms (measured under `timing`)
  EXPECT_TRUE(hoop::testing::wait_until([&] { return returned.load(); }));
  if (!returned) server.value()->wake();  // do not hang the suite on a failure
  thread.join();
}

// In virtual time: the server's clock is the test's, and the test turns its loop.
TEST(ControlServer, ClosesAClientAfterIdleTimeoutWithoutARequestAndNoSooner) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  FakeClock clock;
  ControlServerOptions options = options_in(dir);
  options.idle_timeout_s = 1;
  ManualServer server(options, handler, log, clock);
  TestClient idle(options.path);
  TestClient busy(options.path);
  server.turn();  // both accepted at t = 0
  auto open = [](TestClient& c) {
    pollfd p{c.fd(), POLLIN, 0};
    return ::poll(&p, 1, 0) == 0;  // nothing to read: neither a reply nor the end of stream
  };
  for (int i = 1; i <= 15; ++i) {  // 1.5 s of traffic keeps `busy` open
    clock.advance(100ms);
    ASSERT_TRUE(busy.send(R"({"v":1,"cmd":"status"})"
                          "\n"));
    server.turn();
    ASSERT_TRUE(busy.read_line()) << "reply " << i;
    if (i < 10) {
      EXPECT_TRUE(open(idle)) << "closed after only " << i * 100 << " ms";
    } else if (i == 10) {
      EXPECT_TRUE(idle.closed_by_server()) << "still open after 1 s idle";
    }
  }
  EXPECT_TRUE(open(busy));
  EXPECT_TRUE(log.contains("no request for 1 s; closed"));
  EXPECT_EQ(handler.calls().size(), 15u);
}

}  // namespace
}  // namespace hoop::control_socket::testing
