// hoopd with its real transports against `hoopsim serve` as a separate process over loopback:
// NatNet frames in and CRTP over UDP out, then poses over DDS as motion_capture_tracking
// publishes them, with the daemon's own DDS telemetry read by a ROS 2-style subscriber. Each
// flies a whole trial in real time through hoopctl; the result is compared with the world's
// truth (hoopsim serve's result line) and with the in-process sim:// run of the same seed.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "io/dds/dds_entities.hpp"
#include "io/dds/dds_msgs.hpp"
#include "tests/free_ports.hpp"
#include "tests/integration/process_rig.hpp"
#include "tests/io/dds/dds_test_support.hpp"
#include "tests/tools/hoopsim_process.hpp"

namespace {

using hoop::testing::Daemon;
using hoop::testing::Output;
using hoop::testing::read_file;
using Hoopsim = hoop::testing::HoopsimProcess;
using namespace std::chrono_literals;

// Ports of this process's own (tests run in parallel): NatNet command, NatNet data, CRTP.
struct Ports {
  int natnet, data, crtp;
};
Ports ports() {
  const int base = hoop::testing::free_udp_block(3);
  return {base, base + 1, base + 2};
}

// tests/integration/sim_ci.yaml with other transports (and more): the site both processes use.
std::string write_config(const std::string& dir, const std::string& name,
                         const std::string& transports, const std::string& extra = "") {
  std::string text = read_file(HOOP_SOURCE_DIR "/tests/integration/sim_ci.yaml");
  const auto at = text.find("transports:");
  const auto end = text.find("\ntrial:", at);
  text = text.substr(0, at) + "transports:\n" + transports + text.substr(end) + extra;
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// hoopsim serve's "result ..." line as key=value pairs.
std::map<std::string, std::string> result_of(const std::string& out) {
  std::map<std::string, std::string> kv;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("result ", 0) != 0) continue;
    std::istringstream words(line.substr(7));
    std::string w;
    while (words >> w) {
      const auto eq = w.find('=');
      if (eq != std::string::npos) kv[w.substr(0, eq)] = w.substr(eq + 1);
    }
  }
  return kv;
}

struct Trial {
  std::string outcome;
  double error_cm = NAN;
  bool crossed = false;
};

// Arm, take off, trigger once hovering, wait for the daemon's trial record.
Trial fly(Daemon& d) {
  Trial t;
  EXPECT_TRUE(d.wait_up()) << d.log();
  // The link's connect sequence and the first frames take a moment: arm when it is accepted.
  const bool armed = hoop::testing::wait_until([&] { return d.ctl("arm").rc == 0; });
  EXPECT_TRUE(armed) << d.ctl("status").text << d.log();
  if (!armed) return t;
  EXPECT_EQ(d.ctl("takeoff").rc, 0);
  EXPECT_TRUE(d.wait_state("Hovering")) << d.log();
  EXPECT_EQ(d.ctl("trigger").rc, 0);
  EXPECT_TRUE(d.wait_trial()) << d.log();
  const Output o = d.ctl("--json trial");
  const auto reply = hoop::control_socket::parse_reply(o.text.substr(0, o.text.find('\n')));
  if (!reply) return t;
  const hoop::io::Json& data = reply->reply.data;
  if (const auto* v = hoop::io::find_member(data, "outcome")) t.outcome = v->get<std::string>();
  if (const auto* v = hoop::io::find_member(data, "error_cm")) t.error_cm = v->get<double>();
  if (const auto* v = hoop::io::find_member(data, "crossed")) t.crossed = v->get<bool>();
  std::printf("trial: %s\n", o.text.c_str());
  return t;
}

std::string scratch() {
  char dir[] = "/tmp/hoop-tp-XXXXXX";
  return mkdtemp(dir);
}

TEST(TransportsProcess, FliesATrialAgainstHoopsimServeOverNatnetAndUdp) {
  const std::string dir = scratch();
  const Ports p = ports();
  const std::string cfg =
      write_config(dir, "hoopsim.yaml",
                   "  mocap: \"natnet://127.0.0.1:" + std::to_string(p.data) +
                       "?cmd=" + std::to_string(p.natnet) + "\"\n  link: \"udp://127.0.0.1:" +
                       std::to_string(p.crtp) + "\"\n  trigger_param: \"hoopsim.throw\"\n");
  Hoopsim sim({"serve", "--config", cfg, "--natnet", "127.0.0.1:" + std::to_string(p.natnet),
               "--crtp", "udp://127.0.0.1:" + std::to_string(p.crtp), "--seed", "1"});
  ASSERT_TRUE(sim.wait_for("listening")) << sim.out();

  Daemon d(cfg);
  const Trial over_the_wire = fly(d);
  ASSERT_TRUE(sim.wait_for("result ")) << sim.out();
  const auto truth = result_of(sim.out());
  ASSERT_TRUE(truth.count("outcome") && truth.count("error")) << sim.out();
  // The daemon's score (from the NatNet frames it received) against the world's truth.
  EXPECT_TRUE(over_the_wire.crossed) << sim.out();
  EXPECT_EQ(over_the_wire.outcome, truth.at("outcome")) << sim.out();
  EXPECT_NEAR(over_the_wire.error_cm, std::stod(truth.at("error")) * 100.0, 2.0) << sim.out();
  EXPECT_NE(sim.out().find("throw at"), std::string::npos) << "the trigger reached the world";
  EXPECT_NE(d.log().find("mocap:"), std::string::npos) << "the NatNet handshake is logged";
  EXPECT_EQ(d.ctl("land").rc, 0);
  EXPECT_TRUE(d.wait_state("Disarmed")) << d.log();
  EXPECT_EQ(d.stop(), 0) << d.log();

  // The same seed in-process (sim://): the same world, flown without the wire, agrees within
  // noise (real time is not reproducible to the millimetre: the host schedules each run).
  const std::string in_process =
      write_config(dir, "sim.yaml", "  mocap: \"sim://\"\n  link: \"sim://\"\n");
  Daemon s(in_process);
  const Trial reference = fly(s);
  EXPECT_TRUE(reference.crossed);
  EXPECT_LT(over_the_wire.error_cm, 44.0) << "through the ring";
  EXPECT_NEAR(over_the_wire.error_cm, reference.error_cm, 10.0)
      << "NatNet+UDP " << over_the_wire.outcome << " " << over_the_wire.error_cm << " cm, sim:// "
      << reference.outcome << " " << reference.error_cm << " cm";
}

// The daemon flies from NamedPoseArray samples on a DDS topic, as motion_capture_tracking
// publishes them (hoopsim serve --dds-poses: reliable, keep-last 1), and a ROS 2-style
// subscriber reads its telemetry: the quad's pose with a 10 ms deadline requested (as
// Crazyswarm2 asks), the state (transient-local: a late joiner gets it) and the trial.
TEST(TransportsProcess, FliesFromDdsPosesAndPublishesTelemetry) {
  namespace dds = hoop::io::testing;
  namespace msg = hoop::io::dds_msg;
  const std::string dir = scratch();
  const Ports p = ports();
  const int domain = dds::test_domain();
  const std::string topic = dds::unique_topic("rt/poses");
  const std::string cfg =
      write_config(dir, "dds.yaml",
                   "  mocap: \"dds://" + topic + "?domain=" + std::to_string(domain) +
                       "\"\n  link: \"udp://127.0.0.1:" + std::to_string(p.crtp) +
                       "\"\n  trigger_param: \"hoopsim.throw\"\n",
                   "telemetry:\n  dds: true\n  domain: " + std::to_string(domain) + "\n");
  Hoopsim sim({"serve", "--config", cfg, "--natnet", "127.0.0.1:" + std::to_string(p.natnet),
               "--crtp", "udp://127.0.0.1:" + std::to_string(p.crtp), "--seed", "1", "--dds-poses",
               topic, "--dds-domain", std::to_string(domain)});
  ASSERT_TRUE(sim.wait_for("publishing dds")) << sim.out();

  const hoop::io::DdsParticipant participant = dds::make_participant();
  dds::TestReader<msg::PoseStamped> quad(participant, msg::kPoseStampedDesc,
                                         "rt/hoopd/cf1/quad_pose",
                                         *hoop::io::sensor_qos(8, 10'000'000));
  Daemon d(cfg);
  ASSERT_TRUE(d.wait_up()) << d.log();
  ASSERT_TRUE(quad.wait_matched(1, 10.0)) << d.log();
  EXPECT_EQ(quad.incompatible_qos().total_count, 0u) << "the 10 ms deadline is offered";
  int poses = 0;
  double z = NAN;
  quad.take(
      [&](const msg::PoseStamped& m) {
        ++poses;
        z = m.pose.position.z;
        EXPECT_STREQ(m.header.frame_id, "world");
      },
      5.0, 50);
  EXPECT_GE(poses, 50) << "the quad's pose, from the DDS mocap, republished";
  EXPECT_GE(z, -0.05) << "on or above the floor";
  EXPECT_LT(z, 3.0);

  const Trial trial = fly(d);
  ASSERT_TRUE(sim.wait_for("result ")) << sim.out();
  const auto truth = result_of(sim.out());
  ASSERT_TRUE(truth.count("outcome") && truth.count("error")) << sim.out();
  EXPECT_TRUE(trial.crossed) << sim.out();
  EXPECT_EQ(trial.outcome, truth.at("outcome")) << sim.out();
  EXPECT_NEAR(trial.error_cm, std::stod(truth.at("error")) * 100.0, 2.0) << sim.out();

  // Late joiners: the state and the trial are kept for them (transient-local).
  dds::TestReader<msg::State> state(
      participant, msg::kStateDesc, "rt/hoopd/cf1/state",
      *hoop::io::reliable_qos(1, hoop::io::Durability::kTransientLocal));
  std::string last_state;
  EXPECT_GE(state.take([&](const msg::State& m) { last_state = m.state; }, 5.0, 1), 1);
  EXPECT_EQ(last_state, d.state());
  dds::TestReader<msg::TrialResult> trials(
      participant, msg::kTrialResultDesc, "rt/hoopd/cf1/trial",
      *hoop::io::reliable_qos(10, hoop::io::Durability::kTransientLocal));
  std::string outcome;
  double error = NAN;
  EXPECT_GE(trials.take(
                [&](const msg::TrialResult& m) {
                  outcome = m.outcome;
                  error = m.crossing_error;
                },
                5.0, 1),
            1);
  EXPECT_EQ(outcome, trial.outcome);
  EXPECT_NEAR(error * 100.0, trial.error_cm, 0.01);
  EXPECT_EQ(d.stop(), 0) << d.log();  // lands first
}

}  // namespace
