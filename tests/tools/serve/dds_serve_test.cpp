// `hoopsim serve --dds-poses` as a process, read as Crazyswarm2 and ROS 2 tools would read
// motion_capture_tracking's /poses: NamedPoseArray samples from the same IDL, on a domain and a
// topic of this test process's own (dds_test_support.hpp), over Cyclone on loopback only (the
// child inherits the CYCLONEDDS_URI that dds_test_support.cpp sets before main). Also: a DDS
// set-up error exits 2 with the message.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "io/dds/ros_conversions.hpp"
#include "tests/free_ports.hpp"
#include "tests/io/dds/dds_test_support.hpp"
#include "tests/tools/hoopsim_process.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using hoop::io::dds_msg::NamedPoseArray;
namespace dds_testing = hoop::io::testing;

using Child = hoop::testing::HoopsimProcess;

// A CRTP port nobody holds (tests/free_ports.hpp).
std::string crtp_uri() {
  return "udp://127.0.0.1:" + std::to_string(hoop::testing::free_udp_port());
}

// "mocap=120 Hz" from the world line.
double mocap_rate(const std::string& out) {
  const auto at = out.find(" mocap=");
  return at == std::string::npos ? 0.0 : std::strtod(out.c_str() + at + 7, nullptr);
}

TEST(HoopsimServeDds, PublishesTheMocapFramesAsMotionCaptureTracking) {
  const int domain = dds_testing::test_domain();
  const std::string topic = dds_testing::unique_topic("rt/poses");
  const auto participant = dds_testing::make_participant();
  // A reliable reader matches only a reliable writer; Crazyswarm2's (best-effort, keep-last
  // 1, 10 ms deadline requested) only a writer that offers a deadline of 10 ms or less.
  dds_testing::TestReader<NamedPoseArray> reliable(
      participant, hoop::io::dds_msg::kNamedPoseArrayDesc, topic, *hoop::io::reliable_qos(64));
  dds_testing::TestReader<NamedPoseArray> crazyswarm(participant,
                                                     hoop::io::dds_msg::kNamedPoseArrayDesc, topic,
                                                     *hoop::io::sensor_qos(1, 10'000'000));

  Child sim({"serve", "--natnet", "127.0.0.1:0", "--crtp", crtp_uri(), "--dds-poses", topic,
             "--dds-domain", std::to_string(domain), "--duration", "8"});
  const std::string line = "publishing dds " + topic + " domain " + std::to_string(domain);
  ASSERT_TRUE(sim.wait_for(line)) << sim.out() << sim.err();
  const double rate = mocap_rate(sim.out());
  ASSERT_GT(rate, 0.0) << sim.out();
  ASSERT_TRUE(reliable.wait_matched());
  ASSERT_TRUE(crazyswarm.wait_matched(1, 3.0));
  EXPECT_EQ(crazyswarm.incompatible_qos().total_count, 0u);

  // Discovery done: what comes now comes at the frame rate. Count one second of samples.
  ASSERT_GE(reliable.take([](const NamedPoseArray&) {}, 2.0), 1);
  int samples = 0, quads = 0, hoops = 0, stale_stamps = 0, other_frames = 0;
  std::int64_t first_stamp = std::numeric_limits<std::int64_t>::max(), last_stamp = 0;
  const auto t0 = Clock::now();
  while (Clock::now() - t0 < 1000ms) {
    reliable.take(
        [&](const NamedPoseArray& m) {
          ++samples;
          const std::int64_t stamp = hoop::io::ros_time_ns(m.header.stamp);
          first_stamp = std::min(first_stamp, stamp);
          last_stamp = std::max(last_stamp, stamp);
          if (std::abs(hoop::io::wall_now_ns() - stamp) > 1'000'000'000) ++stale_stamps;
          if (std::string(m.header.frame_id) != "world") ++other_frames;
          for (std::uint32_t i = 0; i < m.poses._length; ++i) {
            const auto& p = m.poses._buffer[i];
            const std::string name = p.name;
            if (name == "hoop") ++hoops;
            if (name != "cf1") continue;
            ++quads;
            // The built-in world starts the quad at (-1, 0, 2), motors off: it falls straight
            // down to the floor (Z up).
            EXPECT_NEAR(p.pose.position.x, -1.0, 0.01);
            EXPECT_NEAR(p.pose.position.y, 0.0, 0.01);
            EXPECT_GE(p.pose.position.z, -0.01);
            EXPECT_LE(p.pose.position.z, 2.01);
            const auto& q = p.pose.orientation;
            EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-6);
          }
        },
        0.05, std::numeric_limits<int>::max());
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_GT(samples, 0.75 * rate * seconds) << rate << " Hz scenario";
  EXPECT_LT(samples, 1.25 * rate * seconds) << rate << " Hz scenario";
  EXPECT_GT(quads, 0.75 * rate * seconds);
  EXPECT_GT(hoops, 0) << "the hoop, held before the throw, is tracked";
  EXPECT_EQ(stale_stamps, 0) << "header stamps are the wall clock of the capture";
  EXPECT_EQ(other_frames, 0);
  // Stamps are capture times, a frame period apart (not send times, which jitter).
  ASSERT_GT(samples, 2);
  EXPECT_NEAR(static_cast<double>(last_stamp - first_stamp) * 1e-9 / (samples - 1), 1.0 / rate,
              0.1 / rate);

  // The Crazyswarm2-style reader got them too.
  EXPECT_GE(crazyswarm.take([](const NamedPoseArray&) {}, 1.0), 1);

  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait_exit(), 0) << sim.err();
}

TEST(HoopsimServeDds, ABadDomainExits2WithTheMessage) {
  Child sim({"serve", "--natnet", "127.0.0.1:0", "--crtp", crtp_uri(), "--dds-poses", "rt/poses",
             "--dds-domain", "300"});
  EXPECT_EQ(sim.wait_exit(), 2) << sim.out() << sim.err();
  EXPECT_NE(sim.err().find("--dds-poses 'rt/poses' on domain 300"), std::string::npos) << sim.err();
  EXPECT_NE(sim.err().find("found 300"), std::string::npos) << sim.err();
  EXPECT_EQ(sim.out().find("publishing dds"), std::string::npos) << sim.out();
}

TEST(HoopsimServeDds, AnEmptyTopicExits2WithTheMessage) {
  Child sim({"serve", "--natnet", "127.0.0.1:0", "--crtp", crtp_uri(), "--dds-poses", ""});
  EXPECT_EQ(sim.wait_exit(), 2) << sim.out() << sim.err();
  EXPECT_NE(sim.err().find("--dds-poses needs a topic name"), std::string::npos) << sim.err();
}

}  // namespace
