// DdsPoseSource against publishers that behave like the ROS 2 mocap bridges:
// motion_capture_tracking (NamedPoseArray on rt/poses, reliable keep-last 1) and vrpn_mocap
// (one PoseStamped topic per body). Publishers share this process except in the last test,
// which runs one in a child process over the loopback discovery configuration.

#include "io/dds/dds_pose_source.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io/dds/ros_conversions.hpp"
#include "tests/io/dds/dds_test_support.hpp"

extern char** environ;

namespace hoop::io {
namespace {

using testing::make_participant;
using testing::test_domain;
using testing::TestWriter;
using testing::unique_topic;

using Bodies = std::vector<std::pair<std::string, flight::BodyPose>>;

flight::BodyPose pose_at(double x, double yaw = 0.0) {
  flight::BodyPose body;
  body.valid = true;
  body.position = {x, -1.0, 1.25};
  body.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return body;
}

// A NamedPoseArray as motion_capture_tracking fills it: frame "world", one entry per tracked
// rigid body, stamped with the publisher's wall clock.
bool write_array(TestWriter<dds_msg::NamedPoseArray>& writer, std::int64_t stamp_ns,
                 Bodies bodies) {
  std::string frame = "world";
  std::vector<dds_msg::NamedPose> poses;
  for (auto& [name, body] : bodies) poses.push_back({name.data(), ros_pose(body)});
  dds_msg::NamedPoseArray msg{};
  msg.header.stamp = ros_time(stamp_ns);
  msg.header.frame_id = frame.data();
  msg.poses._buffer = poses.data();
  msg.poses._length = static_cast<std::uint32_t>(poses.size());
  msg.poses._maximum = msg.poses._length;
  return writer.write(msg);
}

bool write_stamped(TestWriter<dds_msg::PoseStamped>& writer, std::int64_t stamp_ns,
                   const flight::BodyPose& body) {
  std::string frame = "world";
  dds_msg::PoseStamped msg{};
  msg.header.stamp = ros_time(stamp_ns);
  msg.header.frame_id = frame.data();
  msg.pose = ros_pose(body);
  return writer.write(msg);
}

uri::DdsEndpoint endpoint(std::string topic,
                          uri::DdsPoseType type = uri::DdsPoseType::kNamedPoseArray) {
  return uri::DdsEndpoint{std::move(topic), test_domain(), type};
}

class DdsPoseSourceTest : public ::testing::Test {
 protected:
  std::unique_ptr<DdsPoseSource> open(const uri::DdsEndpoint& e) {
    auto source = DdsPoseSource::open(e, "cf1", "hoop", base_);
    if (!source) throw std::runtime_error(source.error().message);
    return std::move(source).value();
  }
  double now() const { return base_.seconds(monotonic_ns()); }

  TimeBase base_{monotonic_ns()};
  DdsParticipant participant_ = make_participant();
};

TEST_F(DdsPoseSourceTest, NamedPoseArrayGivesBothBodies) {
  auto source = open(endpoint("rt/poses"));
  // motion_capture_tracking's default writer QoS.
  TestWriter<dds_msg::NamedPoseArray> mocap(participant_, dds_msg::kNamedPoseArrayDesc, "rt/poses",
                                            *reliable_qos(1));
  ASSERT_TRUE(mocap.wait_matched());
  EXPECT_EQ(source->matched_publishers(), 1);
  ASSERT_TRUE(write_array(
      mocap, wall_now_ns(),
      {{"other", pose_at(9.0)}, {"hoop", pose_at(2.0, 0.3)}, {"cf1", pose_at(1.0, -0.2)}}));
  const auto frame = source->receive(2.0);
  ASSERT_TRUE(frame.has_value());
  ASSERT_TRUE(frame->quad.valid);
  ASSERT_TRUE(frame->hoop.valid);
  EXPECT_EQ(frame->quad.position, pose_at(1.0).position);
  EXPECT_EQ(frame->hoop.position, pose_at(2.0).position);
  EXPECT_TRUE(frame->quad.attitude.isApprox(pose_at(0.0, -0.2).attitude));
  EXPECT_TRUE(frame->hoop.attitude.isApprox(pose_at(0.0, 0.3).attitude));
  EXPECT_EQ(source->stats().frames, 1u);
  EXPECT_EQ(source->dds_stats().samples, 1u);
}

TEST_F(DdsPoseSourceTest, BodyMissingFromTheArrayIsInvalid) {
  auto source = open(endpoint("rt/poses"));
  TestWriter<dds_msg::NamedPoseArray> mocap(participant_, dds_msg::kNamedPoseArrayDesc, "rt/poses",
                                            *reliable_qos(1));
  ASSERT_TRUE(mocap.wait_matched());
  ASSERT_TRUE(write_array(mocap, wall_now_ns(), {{"cf1", pose_at(1.0)}}));
  ASSERT_TRUE(write_array(mocap, wall_now_ns(), {}));
  const auto quad_only = source->receive(2.0);
  ASSERT_TRUE(quad_only.has_value());
  EXPECT_TRUE(quad_only->quad.valid);
  EXPECT_FALSE(quad_only->hoop.valid);
  // A frame that tracked nothing of ours is still a frame: the mocap is alive.
  const auto none = source->receive(2.0);
  ASSERT_TRUE(none.has_value());
  EXPECT_FALSE(none->quad.valid);
  EXPECT_FALSE(none->hoop.valid);
}

// Keep-last 1 on the reader would keep only the newest of these; every one must come out.
TEST_F(DdsPoseSourceTest, BurstWaitingInTheReaderComesOutWholeAndInOrder) {
  auto source = open(endpoint("rt/poses"));
  TestWriter<dds_msg::NamedPoseArray> mocap(participant_, dds_msg::kNamedPoseArrayDesc, "rt/poses",
                                            *reliable_qos(1));
  ASSERT_TRUE(mocap.wait_matched());
  constexpr int kBurst = 12;
  for (int i = 0; i < kBurst; ++i) {
    ASSERT_TRUE(write_array(mocap, wall_now_ns(), {{"cf1", pose_at(i)}}));
  }
  for (int i = 0; i < kBurst; ++i) {
    const auto frame = source->receive(2.0);
    ASSERT_TRUE(frame.has_value()) << "frame " << i;
    EXPECT_EQ(frame->quad.position.x(), i);
  }
  EXPECT_FALSE(source->receive(0.02).has_value());
  EXPECT_EQ(source->stats().late, 0u);
}

TEST_F(DdsPoseSourceTest, EverySampleAt200HzArrivesInOrder) {
  auto source = open(endpoint("rt/poses"));
  TestWriter<dds_msg::NamedPoseArray> mocap(participant_, dds_msg::kNamedPoseArrayDesc, "rt/poses",
                                            *reliable_qos(1));
  ASSERT_TRUE(mocap.wait_matched());
  constexpr int kCount = 200;  // 1 s at 200 Hz
  std::thread publisher([&] {
    auto next = std::chrono::steady_clock::now();
    for (int i = 0; i < kCount; ++i) {
      write_array(mocap, wall_now_ns(), {{"hoop", pose_at(-i)}, {"cf1", pose_at(i)}});
      next += std::chrono::microseconds(5000);
      std::this_thread::sleep_until(next);
    }
  });
  std::vector<double> xs;
  double last_capture = -1e9;
  while (static_cast<int>(xs.size()) < kCount) {
    const auto frame = source->receive(1.0);
    if (!frame) break;
    xs.push_back(frame->quad.position.x());
    EXPECT_EQ(frame->hoop.position.x(), -frame->quad.position.x());
    EXPECT_GE(frame->capture_time, last_capture);
    last_capture = frame->capture_time;
  }
  publisher.join();
  ASSERT_EQ(static_cast<int>(xs.size()), kCount);
  for (int i = 0; i < kCount; ++i) ASSERT_EQ(xs[i], i) << "frame " << i;
  EXPECT_EQ(source->stats().frames, static_cast<std::uint64_t>(kCount));
  EXPECT_EQ(source->stats().late, 0u);
}

TEST_F(DdsPoseSourceTest, CaptureTimeIsReceiveTimeLessTheStampsAge) {
  auto source = open(endpoint("rt/poses"));
  TestWriter<dds_msg::NamedPoseArray> mocap(participant_, dds_msg::kNamedPoseArrayDesc, "rt/poses",
                                            *reliable_qos(1));
  ASSERT_TRUE(mocap.wait_matched());
  // Seen by the cameras 30 ms before it was published (the clocks agree: same host).
  const double before = now();
  ASSERT_TRUE(write_array(mocap, wall_now_ns() - 30'000'000, {{"cf1", pose_at(0.0)}}));
  const auto frame = source->receive(2.0);
  const double after = now();
  ASSERT_TRUE(frame.has_value());
  EXPECT_GE(frame->capture_time, before - 0.030 - 0.001);
  EXPECT_LE(frame->capture_time, after - 0.030 + 0.001);
  EXPECT_EQ(source->dds_stats().unsynchronised_stamps, 0u);
}

TEST_F(DdsPoseSourceTest, StampFromAnUnsynchronisedClockFallsBackToReceiveTime) {
  auto source = open(endpoint("rt/poses"));
  TestWriter<dds_msg::NamedPoseArray> mocap(participant_, dds_msg::kNamedPoseArrayDesc, "rt/poses",
                                            *reliable_qos(1));
  ASSERT_TRUE(mocap.wait_matched());
  const double before = now();
  ASSERT_TRUE(write_array(mocap, 0, {{"cf1", pose_at(0.0)}}));  // a publisher at 1970
  const auto frame = source->receive(2.0);
  const double after = now();
  ASSERT_TRUE(frame.has_value());
  EXPECT_GE(frame->capture_time, before);
  EXPECT_LE(frame->capture_time, after);
  EXPECT_EQ(source->dds_stats().unsynchronised_stamps, 1u);
}

TEST_F(DdsPoseSourceTest, PoseStampedReadsOneTopicPerBody) {
  const std::string prefix = unique_topic("rt/vrpn_mocap");
  auto source = open(endpoint(prefix, uri::DdsPoseType::kPoseStamped));
  EXPECT_EQ(source->reader_count(), 2);
  EXPECT_EQ(source->topics()[0], prefix + "/cf1/pose");
  EXPECT_EQ(source->topics()[1], prefix + "/hoop/pose");
  TestWriter<dds_msg::PoseStamped> quad(participant_, dds_msg::kPoseStampedDesc,
                                        prefix + "/cf1/pose", *sensor_qos(1));
  TestWriter<dds_msg::PoseStamped> hoop(participant_, dds_msg::kPoseStampedDesc,
                                        prefix + "/hoop/pose", *sensor_qos(1));
  ASSERT_TRUE(quad.wait_matched());
  ASSERT_TRUE(hoop.wait_matched());
  EXPECT_EQ(source->matched_publishers(), 2);
  // The quad's sample is written first but was captured later: frames come in capture order.
  const std::int64_t wall = wall_now_ns();
  ASSERT_TRUE(write_stamped(quad, wall - 5'000'000, pose_at(1.0)));
  ASSERT_TRUE(write_stamped(hoop, wall - 15'000'000, pose_at(2.0)));
  const auto first = source->receive(2.0);
  const auto second = source->receive(2.0);
  ASSERT_TRUE(first.has_value());
  ASSERT_TRUE(second.has_value());
  EXPECT_TRUE(first->hoop.valid);
  EXPECT_FALSE(first->quad.valid);
  EXPECT_EQ(first->hoop.position.x(), 2.0);
  EXPECT_TRUE(second->quad.valid);
  EXPECT_FALSE(second->hoop.valid);
  EXPECT_EQ(second->quad.position.x(), 1.0);
  EXPECT_NEAR(second->capture_time - first->capture_time, 0.010, 0.001);
}

TEST_F(DdsPoseSourceTest, TimesOutWhenNothingArrives) {
  auto source = open(endpoint(unique_topic("rt/silent")));
  const double start = now();
  EXPECT_FALSE(source->receive(0.05).has_value());
  const double waited = now() - start;
  EXPECT_GE(waited, 0.045);
  EXPECT_LT(waited, 0.5);
  EXPECT_EQ(source->dds_stats().errors, 0u);
}

TEST(DdsPoseSourceOpen, RefusesBadEndpoints) {
  const TimeBase base{};
  const auto empty = DdsPoseSource::open(uri::DdsEndpoint{"", 0, {}}, "cf1", "hoop", base);
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("topic is empty"), std::string::npos);
  const auto domain =
      DdsPoseSource::open(uri::DdsEndpoint{"rt/poses", 300, {}}, "cf1", "hoop", base);
  ASSERT_FALSE(domain.ok());
  EXPECT_NE(domain.error().message.find("0..232, found 300"), std::string::npos)
      << domain.error().message;
  const auto negative =
      DdsPoseSource::open(uri::DdsEndpoint{"rt/poses", -1, {}}, "cf1", "hoop", base);
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error().message.find("found -1"), std::string::npos);
  const auto same = DdsPoseSource::open(uri::DdsEndpoint{"rt/poses", 0, {}}, "cf1", "cf1", base);
  ASSERT_FALSE(same.ok());
  EXPECT_NE(same.error().message.find("both 'cf1'"), std::string::npos);
  const auto no_name = DdsPoseSource::open(uri::DdsEndpoint{"rt/poses", 0, {}}, "", "hoop", base);
  ASSERT_FALSE(no_name.ok());
}

TEST(DdsPoseSourceOpen, RefusesATopicNameDdsRejects) {
  const auto bad = DdsPoseSource::open(
      uri::DdsEndpoint{"rt/mocap", test_domain(), uri::DdsPoseType::kPoseStamped}, "cf 1", "hoop",
      TimeBase{});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("'rt/mocap/cf 1/pose'"), std::string::npos)
      << bad.error().message;
}

// A real second process, as motion_capture_tracking is: discovery over loopback (unicast,
// tests/io/dds/loopback.xml), then 200 samples at 200 Hz, every one received in order.
TEST(DdsPoseSourceProcess, EverySampleFromAnotherProcessArrivesInOrder) {
  const std::string topic = unique_topic("rt/poses");
  auto opened = DdsPoseSource::open(uri::DdsEndpoint{topic, test_domain(), {}}, "cf1", "hoop",
                                    TimeBase{monotonic_ns()});
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  auto source = std::move(opened).value();

  // The child waits for a byte on stdin before publishing: by then we have matched it, so no
  // best-effort sample is sent before our side knows the writer.
  int go[2];
  ASSERT_EQ(pipe(go), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, go[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, go[1]);
  constexpr int kCount = 200;
  std::string domain = std::to_string(test_domain()), count = std::to_string(kCount);
  std::string program = HOOP_DDS_MOCAP_PUBLISHER;
  char* argv[] = {program.data(), domain.data(), const_cast<char*>(topic.c_str()), count.data(),
                  nullptr};
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, program.c_str(), &actions, nullptr, argv, environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  close(go[0]);

  const bool matched = testing::wait_until([&] { return source->matched_publishers() > 0; });
  EXPECT_TRUE(matched) << "no discovery of the child's writer within 5 s";
  if (matched) {
    EXPECT_EQ(write(go[1], "g", 1), 1);
  }
  close(go[1]);

  std::vector<double> xs;
  while (matched && static_cast<int>(xs.size()) < kCount) {
    const auto frame = source->receive(1.0);
    if (!frame) break;
    ASSERT_TRUE(frame->quad.valid);
    ASSERT_TRUE(frame->hoop.valid);
    xs.push_back(frame->quad.position.x());
  }
  source.reset();  // the child exits when its reader goes away
  int status = 0;
  const bool exited =
      testing::wait_until([&] { return waitpid(child, &status, WNOHANG) == child; });
  if (!exited) {
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
  }
  EXPECT_TRUE(exited);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
  ASSERT_EQ(static_cast<int>(xs.size()), kCount);
  for (int i = 0; i < kCount; ++i) ASSERT_EQ(xs[i], i) << "frame " << i;
}

}  // namespace
}  // namespace hoop::io
