#include "tools/hoopctl/render.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace hoop::hoopctl {
namespace {

io::Json parse(std::string_view text) {
  auto r = io::parse_json(text);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().to_string());
  return r.ok() ? *r : io::Json();
}

// The status data as the daemon documents it (tools/hoopctl and docs/design.md).
constexpr std::string_view kFullStatus = R"({"state":"Hovering","uptime_s":12.3,
 "config":"config/sim.yaml",
 "realtime":{"fifo":false,"memory_locked":false,
             "warnings":["SCHED_FIFO refused (EPERM): running at normal priority"]},
 "quad":{"tracked":true,"age_ms":3.1,"position":[0.5,-1,1.25]},
 "hoop":{"tracked":false,"age_ms":250,"position":[2,0,1.5]},
 "link":{"uri":"sim://","alive":true,"quality":0.98,"sent":1234,"lost":12,"battery_v":4.1},
 "mocap":{"uri":"sim://","frames":1234,"dropped":0},
 "tasks":[{"name":"control","period_ms":10,"runs":1234,"overruns":0,
           "run_us":{"min":1,"mean":2,"p50":2,"p99":5,"max":9},
           "wake_us":{"min":1,"mean":2,"p50":2,"p99":5,"max":9},
           "interval_ms":{"min":9.9,"mean":10,"p50":10,"p99":10.1,"max":10.3}},
          {"name":"planner","period_ms":50,"runs":247,"overruns":3,
           "run_us":{"p50":290,"p99":1210.5,"max":4000}}],
 "last_trial":{"outcome":"clean","error_cm":3.2,"crossed":true,"contact":false,"replans":14,
               "at_s":20.5}})";

TEST(HoopctlRender, TheFullStatusFitsOneScreen) {
  const std::string screen = render_status(parse(kFullStatus));
  EXPECT_EQ(screen,
            "hoopd      Hovering  up 12.3 s  config config/sim.yaml\n"
            "real time  SCHED_FIFO no, memory locked no\n"
            "  warning: SCHED_FIFO refused (EPERM): running at normal priority\n"
            "quad       tracked  3.1 ms old  at (0.50, -1.00, 1.25) m\n"
            "hoop       LOST  250 ms old  at (2.00, 0.00, 1.50) m\n"
            "link       sim://  alive  quality 98 %  sent 1234  lost 12  battery 4.10 V\n"
            "mocap      sim://  frames 1234  dropped 0\n"
            "tasks\n"
            "  task     period  runs  overruns         run µs      wake µs    interval ms\n"
            "                                     p50/p99/max  p50/p99/max    min/p99/max\n"
            "  control   10 ms  1234         0          2/5/9        2/5/9  9.9/10.1/10.3\n"
            "  planner   50 ms   247         3  290/1210/4000        -/-/-          -/-/-\n"
            "last trial clean, error 3.2 cm, crossed, no contact, 14 replans, at 20.5 s\n");
  std::size_t lines = 0, widest = 0, start = 0;
  for (std::size_t end; (end = screen.find('\n', start)) != std::string::npos; start = end + 1) {
    ++lines;
    widest = std::max(widest, end - start);
  }
  EXPECT_LE(lines, 24u);
  EXPECT_LE(widest, 81u);  // bytes; "µ" is two of them
}

TEST(HoopctlRender, ARadioLinkShowsItsRatesAndSignal) {
  const std::string screen = render_status(parse(
      R"({"link":{"uri":"radio://0/80/2M/E7E7E7E7E7","alive":true,"quality":0.91,"sent":5000,)"
      R"("lost":450,"up_per_s":480.4,"down_per_s":130.6,"rssi_dbm":-47,"battery_v":3.95}})"));
  EXPECT_NE(screen.find("link       radio://0/80/2M/E7E7E7E7E7  alive  quality 91 %  sent 5000  "
                        "lost 450  480/s up, 131/s down  RSSI -47 dBm  battery 3.95 V\n"),
            std::string::npos)
      << screen;
}

TEST(HoopctlRender, MissingKeysAreLeftOut) {
  EXPECT_EQ(render_status(io::Json::object()), "hoopd      ?\n");
  EXPECT_EQ(
      render_status(parse(
          R"({"state":"Armed","quad":{"tracked":true},"link":{"alive":false},"last_trial":null})")),
      "hoopd      Armed\n"
      "quad       tracked\n"
      "link       DOWN\n"
      "last trial no trial flown yet\n");
  EXPECT_EQ(render_status(io::Json(3)), "no status\n");
}

TEST(HoopctlRender, WrongTypesAreToleratedToo) {
  const std::string screen =
      render_status(parse(R"({"state":5,"uptime_s":"long","quad":"here","hoop":{"tracked":"yes",)"
                          R"("position":[1,2]},"link":{"quality":"good","sent":"many"},"tasks":{},)"
                          R"("realtime":{"warnings":"none"},"last_trial":[1]})"));
  EXPECT_EQ(screen,
            "hoopd      ?\n"
            "real time\n"
            "hoop\n"
            "link       sent -\n"
            "tasks\n"
            "  no tasks\n"
            "last trial no trial flown yet\n");
}

TEST(HoopctlRender, UptimeReadsInTheLargestSensibleUnits) {
  const auto head = [](double up) {
    io::Json data = io::Json::object();
    data["state"] = "Disarmed";
    data["uptime_s"] = up;
    return render_status(data);
  };
  EXPECT_EQ(head(0.04), "hoopd      Disarmed  up 0.0 s\n");
  EXPECT_EQ(head(75), "hoopd      Disarmed  up 1 min 15 s\n");
  EXPECT_EQ(head(7300), "hoopd      Disarmed  up 2 h 1 min\n");
  EXPECT_EQ(head(90000), "hoopd      Disarmed  up 1 d 1 h\n");
}

TEST(HoopctlRender, TheStatsTable) {
  const io::Json data = parse(kFullStatus);
  const std::string table = render_tasks(data.at("tasks"));
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "task     period  runs  overruns         run µs      wake µs    interval ms");
  EXPECT_EQ(table.find("exception"), std::string::npos) << "none caught: no line";
  io::Json caught = data.at("tasks");
  caught[1]["exceptions"] = 2;
  const std::string with = render_tasks(caught);
  EXPECT_EQ(with.substr(with.rfind('\n', with.size() - 2) + 1),
            "planner: 2 exception(s) caught by the scheduler (the log has them)\n");
  EXPECT_EQ(render_tasks(io::Json::array()), "no tasks\n");
  EXPECT_EQ(render_tasks(io::Json()), "no tasks\n");
}

TEST(HoopctlRender, TheTrialLine) {
  EXPECT_EQ(render_trial(io::Json()), "no trial flown yet\n");
  EXPECT_EQ(render_trial(parse(R"({"outcome":"missed","crossed":false,"contact":true})")),
            "missed, did not cross, touched the hoop\n");
  EXPECT_EQ(render_trial(io::Json::object()), "a trial (no details)\n");
}

TEST(HoopctlRender, NumbersAreShort) {
  const auto f = [](const io::Json& j) { return format_number(&j); };
  EXPECT_EQ(format_number(nullptr), "-");
  EXPECT_EQ(f("7"), "-");
  EXPECT_EQ(f(1234), "1234");
  EXPECT_EQ(f(1210.4), "1210");
  EXPECT_EQ(f(10.3), "10.3");
  EXPECT_EQ(f(10.0), "10");
  EXPECT_EQ(f(0.125), "0.125");
  EXPECT_EQ(f(-2.5), "-2.5");
  EXPECT_EQ(f(9.87654), "9.88");
}

TEST(HoopctlRender, TheAnswerToEachCommand) {
  using control_socket::Command;
  control_socket::Reply reply;
  reply.ok = true;
  reply.state = "Armed";
  reply.message = "armed";
  EXPECT_EQ(render_answer(Command::kArm, reply), "armed\n");
  reply.message.clear();
  reply.state = "Disarmed";
  EXPECT_EQ(render_answer(Command::kDisarm, reply), "ok (Disarmed)\n");
  reply.state.clear();
  EXPECT_EQ(render_answer(Command::kKill, reply), "ok\n");
  reply.state = "Hovering";
  EXPECT_EQ(render_answer(Command::kStatus, reply), "hoopd  Hovering\n");
  EXPECT_EQ(render_answer(Command::kTrial, reply), "no trial flown yet\n");
  EXPECT_EQ(render_answer(Command::kStats, reply), "no tasks\n");
  reply.data = parse(kFullStatus);
  EXPECT_EQ(render_answer(Command::kStatus, reply), render_status(reply.data));
  EXPECT_EQ(render_answer(Command::kStats, reply), render_tasks(reply.data.at("tasks")));
  reply.data = parse(kFullStatus).at("last_trial");
  EXPECT_EQ(render_answer(Command::kTrial, reply),
            "clean, error 3.2 cm, crossed, no contact, 14 replans, at 20.5 s\n");
}

}  // namespace
}  // namespace hoop::hoopctl
