// The flight log loses nothing without a word (issue 13, defect 6): one file per flight even
// when a Disarmed spell is shorter than a row, names that never collide, rows on disk within a
// second, a full disk cut back to whole rows and counted, and every trial in trials.jsonl.

#include "daemon/log_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "daemon/flight_log_columns.hpp"
#include "tests/daemon/runtime_rig.hpp"

namespace hoop::daemon {
namespace {

using namespace testing;
namespace fs = std::filesystem;

struct TempDir {
  TempDir() {
    char name[] = "/tmp/hoopd-log-XXXXXX";
    path = ::mkdtemp(name);
  }
  ~TempDir() { fs::remove_all(path); }
  std::vector<std::string> files(const std::string& ext = ".csv") const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path)) {
      if (e.path().extension() == ext) out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  std::string path;
};

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(FlightLogFile, NamesNeverCollide) {
  TempDir dir;
  auto a = FlightLogFile::create(dir.path, "cf1-20261217T000000.000Z-f1", "h\n");
  auto b = FlightLogFile::create(dir.path, "cf1-20261217T000000.000Z-f1", "h\n");
  ASSERT_TRUE(a) << a.error().message;
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_NE(a->path(), b->path());
  EXPECT_EQ(b->path(), dir.path + "/cf1-20261217T000000.000Z-f1-2.csv");
}

// A disk that takes 30 bytes more and then refuses: the file keeps whole rows only, the rows
// it lost are counted with the error, and once there is room again rows are written again.
TEST(FlightLogFile, AFullDiskLosesWholeRowsAndSaysHowMany) {
  TempDir dir;
  std::size_t room = 1000;
  WriteCall disk = [&](int fd, const void* data, std::size_t size) -> ssize_t {
    if (room == 0) {
      errno = ENOSPC;
      return -1;
    }
    const std::size_t n = std::min(room, size);
    room -= n;
    return ::write(fd, data, n);
  };
  auto created = FlightLogFile::create(dir.path, "f", "header\n", disk);
  ASSERT_TRUE(created);
  auto file = std::make_unique<FlightLogFile>(std::move(created).value());
  room = 30;
  for (int i = 0; i < 5; ++i) file->add("row " + std::to_string(i) + " 0123456789\n");  // 17 B
  EXPECT_FALSE(file->flush());
  EXPECT_EQ(file->counts().rows_written, 1u) << "one whole row fitted in 30 bytes";
  EXPECT_EQ(file->counts().rows_lost, 4u);
  EXPECT_EQ(file->counts().write_errors, 1u);
  EXPECT_EQ(file->counts().last_error, "No space left on device");
  EXPECT_EQ(read(file->path()), "header\nrow 0 0123456789\n") << "no row cut in the middle";
  room = 1000;
  file->add("row 5 0123456789\n");
  EXPECT_TRUE(file->flush());
  EXPECT_EQ(read(file->path()), "header\nrow 0 0123456789\nrow 5 0123456789\n");
  EXPECT_EQ(file->counts().rows_written, 2u);
}

struct Logged {
  explicit Logged(RuntimeLimits limits = hoop::testing::shipped_limits()) : rig(link, limits) {}
  FakeLink link;
  Rig rig;
  TempDir dir;
  LogWriter writer{rig.runtime, dir.path, "cf1", [](const TrialRecord& trial) {
                     io::Json j = io::Json::object();
                     j["number"] = trial.number;
                     return j;
                   }};
  double t = 0.0;
};

TEST(LogWriter, EachFlightHasItsOwnFileEvenWhenDisarmedForLessThanARow) {
  RuntimeLimits thinned = hoop::testing::shipped_limits();
  thinned.telemetry_every = 2;  // logging.telemetry_rate_hz at half the control rate
  Logged l{thinned};
  const Eigen::Vector3d floor(-1, 0, 0);
  l.rig.steady(floor, 10, l.t);
  ASSERT_TRUE(l.rig.command(Event::kArm, l.t).ok);
  l.rig.steady(floor, 10, l.t);
  l.writer.drain(0.0);
  // Disarm and arm again inside one telemetry period (a row every 2 ticks).
  ASSERT_TRUE(l.rig.command(Event::kDisarm, l.t).ok);
  ASSERT_TRUE(l.rig.command(Event::kArm, l.t).ok);
  l.rig.steady(floor, 10, l.t);
  ASSERT_TRUE(l.rig.command(Event::kDisarm, l.t).ok);
  l.rig.steady(floor, 4, l.t);
  l.writer.drain(5.0);
  const auto files = l.dir.files();
  ASSERT_EQ(files.size(), 2u);
  EXPECT_NE(files[0].find("-f1"), std::string::npos);
  EXPECT_NE(files[1].find("-f2"), std::string::npos);
  for (const auto& f : files) {
    const std::string text = read(f);
    EXPECT_EQ(text.rfind("t,flight,state,", 0), 0u);
    EXPECT_GE(lines(text), 4) << f;
  }
  EXPECT_EQ(l.writer.status().files, 2u);
  EXPECT_EQ(l.writer.status().rows_lost, 0u);
}

TEST(LogWriter, RowsReachTheDiskWithinASecond) {
  Logged l;
  const Eigen::Vector3d floor(-1, 0, 0);
  l.rig.steady(floor, 10, l.t);
  ASSERT_TRUE(l.rig.command(Event::kArm, l.t).ok);
  l.rig.steady(floor, 10, l.t);
  l.writer.drain(10.0);  // opens the file, header and the rows so far flushed (first flush due)
  const auto files = l.dir.files();
  ASSERT_EQ(files.size(), 1u);
  const int first = lines(read(files[0]));
  l.rig.steady(floor, 20, l.t);
  l.writer.drain(10.5);
  EXPECT_EQ(lines(read(files[0])), first) << "buffered: half a second since the last flush";
  l.writer.drain(11.0);
  const int every = hoop::testing::shipped_limits().telemetry_every;
  ASSERT_EQ(every, 1) << "the shipped rates log every tick";
  EXPECT_EQ(lines(read(files[0])), first + 20 / every) << "a second since the last flush";
}

// A flight's rows carry what the pipeline decided, in the columns the header names
// (daemon/flight_log_columns.hpp): on the ground none of the loop's values, in the take-off
// the estimate it flew on, its reference and the thrust it commanded.
TEST(LogWriter, RowsRecordWhatThePipelineDecided) {
  Logged l;
  const Eigen::Vector3d floor(-1, 0, 0);
  l.rig.steady(floor, 10, l.t);
  ASSERT_TRUE(l.rig.command(Event::kArm, l.t).ok);
  l.rig.steady(floor, 4, l.t);
  ASSERT_TRUE(l.rig.command(Event::kTakeoff, l.t).ok);
  l.rig.steady(floor, 4, l.t);
  l.writer.drain(5.0);
  const auto files = l.dir.files();
  ASSERT_EQ(files.size(), 1u);
  std::istringstream text(read(files[0]));
  std::string line;
  std::getline(text, line);
  EXPECT_EQ(line + "\n", flight_log_header());
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
  const auto column = [&](const std::string& name) {
    const auto at =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    if (at == names.size()) throw std::runtime_error("no column " + name);
    return at;
  };
  for (const char* name : {"state", "ref_z", "cmd_thrust_n", "est_z", "link_alive"}) {
    ASSERT_NO_THROW(column(name));
  }
  bool armed = false, taking_off = false;
  while (std::getline(text, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string v; std::getline(ss, v, ',');) f.push_back(v);
    f.resize(names.size());  // trailing empty fields
    if (f[column("state")] == "Armed") {
      armed = true;
      EXPECT_EQ(f[column("ref_z")], "") << line;
      EXPECT_EQ(f[column("cmd_thrust_n")], "0.0000") << line;
    } else if (f[column("state")] == "TakingOff") {
      taking_off = true;
      EXPECT_NEAR(std::stod(f[column("est_z")]), 0.0, 0.01) << line;
      EXPECT_GE(std::stod(f[column("ref_z")]), 0.0) << line;
      EXPECT_GT(std::stod(f[column("cmd_thrust_n")]), 0.2) << line;
      EXPECT_EQ(f[column("link_alive")], "1") << line;
    }
  }
  EXPECT_TRUE(armed && taking_off);
}

TEST(LogWriter, EveryTrialGoesToTrialsJsonl) {
  Logged l;
  TrialRecord t;
  t.number = 7;
  l.rig.runtime.seed_last_trial(t);
  l.writer.drain(0.0);
  const std::string text = read(l.dir.path + "/trials.jsonl");
  ASSERT_EQ(lines(text), 1);
  EXPECT_NE(text.find(R"("number":7)"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("vehicle":"cf1")"), std::string::npos) << text;
  EXPECT_EQ(l.writer.status().trials_written, 1u);
}

TEST(LogWriter, ADirectoryThatCannotBeWrittenIsCountedAndSaid) {
  FakeLink link;
  Rig rig(link);
  LogWriter writer(rig.runtime, "/proc/no-such-dir/logs", "cf1", {});
  double t = 0.0;
  rig.steady({-1, 0, 0}, 5, t);
  ASSERT_TRUE(rig.command(Event::kArm, t).ok);
  rig.steady({-1, 0, 0}, 5, t);
  writer.drain(0.0);
  EXPECT_GE(writer.status().write_errors, 1u);
  EXPECT_NE(writer.status().last_error.find("/proc/no-such-dir/logs"), std::string::npos)
      << writer.status().last_error;
}

}  // namespace
}  // namespace hoop::daemon
