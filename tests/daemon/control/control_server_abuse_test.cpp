// The server against clients that misbehave: floods, endless lines, clients that never read,
// too many clients, clients that die mid-line, and peers it must not let in.

#include <grp.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <random>
#include <vector>

#include "daemon/control/control_server.hpp"
#include "tests/daemon/control/fake_handler.hpp"
#include "tests/daemon/control/test_support.hpp"
#include "tests/wait_until.hpp"

namespace hoop::control_socket::testing {
namespace {

// Lines that are not requests, of every kind the protocol names.
std::string bad_line(int i, std::mt19937& rng) {
  switch (i % 6) {
    case 0:
      return R"({"v":1,"cmd":"fly"})";
    case 1:
      return R"({"v":2,"cmd":"arm"})";
    case 2:
      return "[1,2,3]";
    case 3:
      return R"({"v":1})";
    case 4:
      return "{\"v\":1,\"cmd\":\"arm\"";  // cut short
    default: {
      std::string junk(1 + rng() % 60, ' ');
      for (char& c : junk) {
        do c = static_cast<char>(rng() % 256);
        while (c == '\n');
      }
      return junk;
    }
  }
}

TEST(ControlServerAbuse, AFloodOfBadLinesIsAnsweredAndTheConnectionStaysUsable) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);
  TestClient client(dir.file("c.sock"));
  constexpr int kLines = 5000;
  std::mt19937 rng(11);
  std::string flood;
  int expected = 0;
  for (int i = 0; i < kLines; ++i) {
    const std::string line = bad_line(i, rng);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank: no reply
    flood += line + "\n";
    ++expected;
  }
  // One writer, one reader, as a client that pipelines would be.
  std::thread writer([&] { EXPECT_TRUE(client.send(flood)); });
  int errors = 0;
  for (; errors < expected; ++errors) {
    const auto line = client.read_line();
    if (!line) break;
    const auto reply = parse_reply(*line);
    ASSERT_TRUE(reply.ok()) << *line;
    ASSERT_FALSE(reply->reply.ok) << *line;
    ASSERT_FALSE(reply->reply.error.empty());
  }
  writer.join();
  EXPECT_EQ(errors, expected);
  const auto good = client.call(R"({"v":1,"id":99,"cmd":"arm"})");
  ASSERT_TRUE(good);
  EXPECT_EQ(good->id, 99u);
  EXPECT_TRUE(good->reply.ok);
  EXPECT_EQ(handler.calls(), std::vector{Command::kArm});
  // The log has the first few and not thousands of lines.
  EXPECT_LT(log.lines().size(), 20u);
}

TEST(ControlServerAbuse, AnOverlongLineIsAnsweredAtOnceAndSkipped) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);
  TestClient client(dir.file("c.sock"));
  ASSERT_TRUE(client.send(std::string(5000, 'x')));  // no newline yet
  const auto early = client.read_line();
  ASSERT_TRUE(early) << "answered before the newline arrives";
  EXPECT_EQ(*early, R"({"v":1,"id":null,"ok":false,"error":"request too long: more than 1024 )"
                    R"(bytes without a newline; the line is skipped"})");
  ASSERT_TRUE(
      client.send(std::string(100000, 'y') + R"({"v":1,"cmd":"arm"})" + "\n"));  // still that line
  const auto next = client.call(R"({"v":1,"id":2,"cmd":"status"})");
  ASSERT_TRUE(next);
  EXPECT_EQ(next->id, 2u) << "nothing in between: the tail of the long line was skipped";
  EXPECT_EQ(handler.calls(), std::vector{Command::kStatus});

  // Exactly 1024 bytes is a line, and a request.
  std::string padded = R"({"v":1,"id":3,"cmd":"status"})";
  padded += std::string(1024 - padded.size(), ' ');
  const auto at_limit = client.call(padded);
  ASSERT_TRUE(at_limit);
  EXPECT_TRUE(at_limit->reply.ok);
}

// In virtual time, turned by hand: another client's request is answered in the very turn
// that finds it, however far the hog's replies have backed up, and the hog is dropped once it
// has taken none for unread_timeout_s.
TEST(ControlServerAbuse, AClientThatNeverReadsDoesNotDelayOthers) {
  TempDir dir;
  FakeHandler handler(8000);  // stats replies of about 8 kB
  LogCapture log;
  FakeClock clock;
  ControlServerOptions options = options_in(dir);
  options.unread_timeout_s = 1;
  ManualServer server(options, handler, log, clock);
  TestClient hog(options.path);
  TestClient other(options.path);
  server.turn();         // both accepted
  std::string requests;  // 44 kB, asking for 16 MB of replies
  for (int i = 0; i < 2000; ++i)
    requests += R"({"v":1,"cmd":"stats"})"
                "\n";
  // What the socket takes without blocking: enough for the first turn to back the hog up.
  ASSERT_GE(hog.send_some(requests), 16'384u);
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(other.send(R"({"v":1,"cmd":"status"})"
                           "\n"));
    server.turn();
    pollfd p{other.fd(), POLLIN, 0};
    ASSERT_EQ(::poll(&p, 1, 0), 1) << "request " << i << " not answered in its turn";
    const auto line = other.read_line();
    ASSERT_TRUE(line);
    EXPECT_NE(line->find(R"("ok":true)"), std::string::npos) << *line;
    clock.advance(40ms);  // 0.8 s in all: under the hog's timeout
  }
  EXPECT_FALSE(log.contains("does not read its replies"));
  clock.advance(300ms);
  server.turn();
  EXPECT_TRUE(log.contains("does not read its replies"));
  EXPECT_TRUE(hog.closed_by_server());
  ASSERT_TRUE(other.send(R"({"v":1,"cmd":"status"})"
                         "\n"));
  server.turn();
  EXPECT_TRUE(other.read_line());
}

TEST(ControlServerAbuse, AClientMayPipelineMoreThanTheBuffersHold) {
  TempDir dir;
  FakeHandler handler(8000);
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);
  TestClient client(dir.file("c.sock"));
  constexpr int kRequests = 200;  // 1.6 MB of replies, asked for before reading any
  std::string requests;
  for (int i = 0; i < kRequests; ++i) requests += encode_request({i, Command::kStats}) + "\n";
  ASSERT_TRUE(client.send(requests));
  for (std::uint64_t i = 0; i < kRequests; ++i) {
    const auto line = client.read_line();
    ASSERT_TRUE(line) << "reply " << i;
    ASSERT_EQ(parse_reply(*line)->id, i);
  }
}

TEST(ControlServerAbuse, OneClientTooManyIsToldSoUnlessItAsksForKillOrLand) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ControlServerOptions options = options_in(dir);
  options.max_clients = 2;
  ServerThread running(options, handler, log);
  auto first = std::make_unique<TestClient>(options.path);
  TestClient second(options.path);
  ASSERT_TRUE(first->call(R"({"v":1,"cmd":"status"})"));  // both accepted by now
  ASSERT_TRUE(second.call(R"({"v":1,"cmd":"status"})"));
  TestClient third(options.path);
  const auto refused = third.call(R"({"v":1,"id":3,"cmd":"status"})");
  ASSERT_TRUE(refused);
  EXPECT_FALSE(refused->reply.ok);
  EXPECT_EQ(refused->reply.error,
            "too many clients (2): only kill and land are accepted until one leaves");
  EXPECT_EQ(refused->id, 3u);
  EXPECT_TRUE(third.closed_by_server()) << "one request in an emergency slot";
  TestClient killer(options.path);
  const auto killed = killer.call(R"({"v":1,"cmd":"kill"})");
  ASSERT_TRUE(killed);
  EXPECT_TRUE(killed->reply.ok);
  EXPECT_TRUE(killer.closed_by_server());
  EXPECT_TRUE(log.wait_for("in an emergency slot (2 clients connected): kill and land only"));

  first.reset();  // a place frees up, once the server has seen the hang-up
  EXPECT_TRUE(hoop::testing::wait_until([&] {
    TestClient fourth(options.path);
    const auto reply = fourth.call(R"({"v":1,"cmd":"status"})");
    return reply && reply->reply.ok;
  })) << "the server never noticed the first client leave";
}

// Issue 13: eight local clients locked everyone out of kill and land. In virtual time, turned
// by hand: with every ordinary place held by idle clients, by clients dribbling a byte at a
// time, and by clients pipelining hundreds of requests, a kill sent with its connect is
// answered in the very turn that accepts it, and so is a land.
TEST(ControlServerAbuse, KillAndLandGetThroughWhateverTheOtherClientsDo) {
  TempDir dir;
  FakeHandler handler(2000);  // status replies of about 2 kB
  LogCapture log;
  FakeClock clock;
  ControlServerOptions options = options_in(dir);  // max_clients 8, as shipped
  ManualServer server(options, handler, log, clock);
  std::vector<std::unique_ptr<TestClient>> others;
  for (int i = 0; i < options.max_clients; ++i) {
    others.push_back(std::make_unique<TestClient>(options.path));
  }
  server.turn();  // all eight accepted
  std::string flood;
  for (int i = 0; i < 400; ++i)
    flood += R"({"v":1,"cmd":"status"})"
             "\n";
  for (int i = 0; i < 3; ++i) others[static_cast<std::size_t>(i)]->send_some(flood);
  for (int i = 3; i < 6; ++i) others[static_cast<std::size_t>(i)]->send_some("{");
  server.turn();
  for (const char* command : {"kill", "land", "kill"}) {
    TestClient urgent(options.path);
    ASSERT_TRUE(urgent.send(std::string(R"({"v":1,"cmd":")") + command + "\"}\n"));
    server.turn();  // accepts it, reads it, answers it
    pollfd p{urgent.fd(), POLLIN, 0};
    ASSERT_EQ(::poll(&p, 1, 0), 1) << command << " not answered in the turn that accepted it";
    const auto line = urgent.read_line();
    ASSERT_TRUE(line);
    // The fake handler accepts kill and throws on land: either way the handler answered.
    EXPECT_EQ(line->find("too many clients"), std::string::npos) << *line;
    if (std::string_view(command) == "kill") {
      EXPECT_NE(line->find(R"("ok":true)"), std::string::npos) << *line;
    }
    for (int i = 3; i < 6; ++i) others[static_cast<std::size_t>(i)]->send_some("\"");
    clock.advance(std::chrono::milliseconds(1000));  // one byte a second from the dribblers
    server.turn();
  }
  const auto calls = handler.calls();
  EXPECT_EQ(std::count(calls.begin(), calls.end(), Command::kKill), 2);
  EXPECT_EQ(std::count(calls.begin(), calls.end(), Command::kLand), 1);
}

// An emergency slot is a place to send a request, not to wait: the oldest gives way to a new
// connection when both are taken, and one that sends nothing is closed after 2 s.
TEST(ControlServerAbuse, EmergencySlotsCannotBeHeld) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  FakeClock clock;
  ControlServerOptions options = options_in(dir);
  options.max_clients = 1;
  ManualServer server(options, handler, log, clock);
  TestClient ordinary(options.path);
  server.turn();
  TestClient squatter1(options.path), squatter2(options.path);
  server.turn();  // both in the two emergency slots, sending nothing
  TestClient late(options.path);
  ASSERT_TRUE(late.send(R"({"v":1,"cmd":"kill"})"
                        "\n"));
  server.turn();
  EXPECT_TRUE(squatter1.closed_by_server()) << "the oldest emergency connection gives way";
  const auto line = late.read_line();
  ASSERT_TRUE(line);
  EXPECT_NE(line->find(R"("ok":true)"), std::string::npos);
  clock.advance(std::chrono::milliseconds(2000));
  server.turn();
  EXPECT_TRUE(squatter2.closed_by_server()) << "2 s without a request";
  EXPECT_TRUE(log.contains("evicted from its emergency slot by a newer connection"));
  pollfd p{ordinary.fd(), POLLIN, 0};
  EXPECT_EQ(::poll(&p, 1, 0), 0) << "the ordinary client is untouched";
}

// Connects and writes `bytes` from a child process that is then killed. The child calls only
// async-signal-safe functions, as a child of a threaded process must.
void from_a_killed_child(const std::string& path, const std::string& bytes) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) _exit(1);
    if (::write(fd, bytes.data(), bytes.size()) < 0) _exit(1);
    if (::write(ready[1], "k", 1) < 0) _exit(1);
    ::pause();
    _exit(0);
  }
  ::close(ready[1]);
  char c = 0;
  EXPECT_EQ(::read(ready[0], &c, 1), 1);
  ::close(ready[0]);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
}

TEST(ControlServerAbuse, AClientKilledMidLineRunsNothing) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);
  from_a_killed_child(dir.file("c.sock"), R"({"v":1,"cmd":"ar)");
  from_a_killed_child(dir.file("c.sock"), R"({"v":1,"cmd":"arm"})");  // whole, but no newline
  EXPECT_TRUE(log.wait_for("hung up in the middle of a line; that request does not run"));
  TestClient client(dir.file("c.sock"));
  EXPECT_TRUE(client.call(R"({"v":1,"cmd":"status"})"));
  EXPECT_EQ(handler.calls(), std::vector{Command::kStatus});
}

TEST(ControlServerAbuse, APeerOutsideTheGroupIsRefusedEvenWhenTheFileLetsItIn) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to become another user";
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  ServerThread running(options_in(dir), handler, log);  // the group: root's primary group
  // A mistake an operator could make: the file opened to everyone.
  ASSERT_EQ(::chmod(dir.path().c_str(), 0755), 0);
  ASSERT_EQ(::chmod(dir.file("c.sock").c_str(), 0666), 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, dir.file("c.sock").c_str(), sizeof address.sun_path - 1);
  int out[2];
  ASSERT_EQ(::pipe(out), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // nobody:nogroup, without root's supplementary groups; then report the reply line.
    if (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0) _exit(2);
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) _exit(3);
    const char request[] = "{\"v\":1,\"cmd\":\"kill\"}\n";
    // The server may refuse and close before the request is written: the write then fails
    // (EPIPE, not SIGPIPE), and the refusal it sent is still there to read.
    ::signal(SIGPIPE, SIG_IGN);
    if (::write(fd, request, sizeof request - 1) < 0 && errno != EPIPE && errno != ECONNRESET) {
      _exit(4);
    }
    char reply[512];
    ssize_t n = 0, got = 0;
    while ((n = ::read(fd, reply + got, sizeof reply - 1 - static_cast<std::size_t>(got))) > 0) {
      got += n;
    }
    if (::write(out[1], reply, static_cast<std::size_t>(got)) < 0) _exit(5);
    _exit(0);
  }
  ::close(out[1]);
  std::string reply;
  char buffer[512];
  for (ssize_t n; (n = ::read(out[0], buffer, sizeof buffer)) > 0;) {
    reply.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(out[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(reply.rfind(R"({"v":1,"id":null,"ok":false,"error":"not authorised: uid 65534 is )"
                        R"(not in group )",
                        0),
            0u)
      << reply;
  EXPECT_NE(reply.find("(sudo usermod -aG "), std::string::npos) << reply;
  EXPECT_NE(reply.find(" nobody)\"}\n"), std::string::npos) << reply;
  EXPECT_TRUE(handler.calls().empty()) << "the kill never reached the handler";
  EXPECT_TRUE(log.wait_for("control: refused pid "));
}

// Issue 13: the log had no global limit (6.2 MB in 3.5 minutes under abuse). In virtual time:
// a hundred clients with five bad lines each make 50 warnings and a count of the rest; a
// second later the count is said and lines flow again; operators' commands always get in.
TEST(ControlServerAbuse, TheLogIsRateLimitedButCommandsAreAlwaysLogged) {
  TempDir dir;
  FakeHandler handler;
  LogCapture log;
  FakeClock clock;
  ControlServerOptions options = options_in(dir);
  ManualServer server(options, handler, log, clock);
  for (int i = 0; i < 100; ++i) {
    TestClient noisy(options.path);
    ASSERT_TRUE(noisy.send("a\nb\nc\nd\ne\n"));
    server.turn();  // accepted
    server.turn();  // read, answered
    noisy.close();
    server.turn();  // gone
  }
  const auto bad = [&] {
    const auto lines = log.lines();
    return std::count_if(lines.begin(), lines.end(), [](const std::string& l) {
      return l.find("bad request") != std::string::npos;
    });
  };
  EXPECT_EQ(bad(), 50);
  TestClient operator_client(options.path);
  ASSERT_TRUE(operator_client.send(R"({"v":1,"cmd":"arm"})"
                                   "\n"));
  server.turn();
  server.turn();
  EXPECT_TRUE(log.contains("control: arm from ")) << "a command is logged, however noisy";
  clock.advance(std::chrono::milliseconds(1000));
  TestClient later(options.path);
  ASSERT_TRUE(later.send("x\n"));
  server.turn();
  server.turn();
  EXPECT_TRUE(log.contains("log lines left out (more than 10 a second)"));
  EXPECT_EQ(bad(), 51);
}

}  // namespace
}  // namespace hoop::control_socket::testing
