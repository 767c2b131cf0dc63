// ROS 2 times, poses and names: the pure conversions under the DDS topics.

#include "io/dds/ros_conversions.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace hoop::io {
namespace {

TEST(RosTime, SplitsNanosecondsIntoSecondsAndNanoseconds) {
  const dds_msg::Time t = ros_time(1'700'000'000'123'456'789);
  EXPECT_EQ(t.sec, 1'700'000'000);
  EXPECT_EQ(t.nanosec, 123'456'789u);
  EXPECT_EQ(ros_time_ns(t), 1'700'000'000'123'456'789);
}

TEST(RosTime, NegativeTimesCountNanosecondsForwardFromTheFloor) {
  // -1.5 s = -2 s + 0.5 s.
  const dds_msg::Time t = ros_time(-1'500'000'000);
  EXPECT_EQ(t.sec, -2);
  EXPECT_EQ(t.nanosec, 500'000'000u);
  EXPECT_EQ(ros_time_ns(t), -1'500'000'000);
}

TEST(WallNsOf, DaemonNowIsWallNow) {
  const TimeBase base{monotonic_ns() - 3'000'000'000};  // the daemon started 3 s ago
  const double now_s = base.seconds(monotonic_ns());
  const std::int64_t wall = wall_now_ns();
  EXPECT_NEAR(static_cast<double>(wall_ns_of(base, now_s) - wall) * 1e-9, 0.0, 0.01);
  // One second earlier in daemon time is one second earlier on the wall.
  EXPECT_NEAR(static_cast<double>(wall_ns_of(base, now_s - 1.0) - wall) * 1e-9, -1.0, 0.01);
}

TEST(BodyPose, RoundTripsThroughTheRosPose) {
  flight::BodyPose body;
  body.valid = true;
  body.position = {1.0, -2.0, 0.5};
  body.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const dds_msg::Pose pose = ros_pose(body);
  // ROS order is x, y, z, w.
  EXPECT_DOUBLE_EQ(pose.orientation.w, std::cos(0.15));
  EXPECT_DOUBLE_EQ(pose.orientation.z, std::sin(0.15));
  const flight::BodyPose back = body_pose(pose);
  EXPECT_TRUE(back.valid);
  EXPECT_EQ(back.position, body.position);
  EXPECT_TRUE(back.attitude.isApprox(body.attitude));
}

TEST(BodyPose, NormalisesANearlyUnitQuaternion) {
  dds_msg::Pose pose{};
  pose.orientation = {0.0, 0.0, 0.0, 1.1};
  const flight::BodyPose body = body_pose(pose);
  EXPECT_TRUE(body.valid);
  EXPECT_DOUBLE_EQ(body.attitude.w(), 1.0);
}

TEST(BodyPose, LostBodiesAreInvalid) {
  dds_msg::Pose zero_quaternion{};  // what some bridges send for an untracked body
  EXPECT_FALSE(body_pose(zero_quaternion).valid);
  dds_msg::Pose nan_position{};
  nan_position.orientation.w = 1.0;
  nan_position.position.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(body_pose(nan_position).valid);
  dds_msg::Pose inf_quaternion{};
  inf_quaternion.orientation.w = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(body_pose(inf_quaternion).valid);
}

TEST(RosNameToken, MapsDashToUnderscore) {
  EXPECT_EQ(ros_name_token("cf1").value(), "cf1");
  EXPECT_EQ(ros_name_token("cf-1_b").value(), "cf_1_b");
}

TEST(RosNameToken, RefusesWhatRos2TopicsCannotHold) {
  const auto empty = ros_name_token("");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("empty"), std::string::npos);
  const auto slash = ros_name_token("cf/1");
  ASSERT_FALSE(slash.ok());
  EXPECT_NE(slash.error().message.find("'/' at 2"), std::string::npos) << slash.error().message;
  const auto digit = ros_name_token("1cf");
  ASSERT_FALSE(digit.ok());
  EXPECT_NE(digit.error().message.find("starts with a digit"), std::string::npos);
}

TEST(PoseStampedTopic, PrefixFollowsVrpnMocap) {
  EXPECT_EQ(pose_stamped_topic("rt/vrpn_mocap", "cf1"), "rt/vrpn_mocap/cf1/pose");
}

TEST(PoseStampedTopic, PlaceholderIsReplaced) {
  EXPECT_EQ(pose_stamped_topic("rt/{body}/pose", "hoop"), "rt/hoop/pose");
  EXPECT_EQ(pose_stamped_topic("rt/optitrack/{body}", "cf2"), "rt/optitrack/cf2");
}

}  // namespace
}  // namespace hoop::io
