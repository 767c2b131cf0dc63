#pragma once
// Pure conversions between hoopd's values and the ROS 2 messages on DDS: times, poses, and the
// names ROS 2 allows in topics. No I/O except wall_ns_of(), which reads the clocks.

#include <cstdint>
#include <string>
#include <string_view>

#include "core/flight/mocap_frame.hpp"
#include "core/util/result.hpp"
#include "io/dds/dds_msgs.hpp"
#include "io/monotonic_clock.hpp"

namespace hoop::io {

// builtin_interfaces/Time from nanoseconds since the Unix epoch: sec is the floor, nanosec in
// 0..999999999 (so a negative time has nanosec counted forward from the floor, as rclcpp does).
dds_msg::Time ros_time(std::int64_t ns);
std::int64_t ros_time_ns(const dds_msg::Time& time);

// CLOCK_REALTIME now, in ns: ROS time (the publisher's wall clock).
std::int64_t wall_now_ns();
// The wall-clock instant of daemon time `daemon_s` (seconds on `time_base`), through the
// offset between CLOCK_REALTIME and CLOCK_MONOTONIC read now (so a wall-clock step shows up in
// later stamps, never in the daemon's own times).
std::int64_t wall_ns_of(const TimeBase& time_base, double daemon_s);

dds_msg::Pose ros_pose(const flight::BodyPose& body);
// A pose as the pipeline takes it: valid when every number is finite and the quaternion is
// not degenerate (norm 0.5..1.5; it is then normalised). Mocap bridges send NaN or a zero
// quaternion for a body they lost.
flight::BodyPose body_pose(const dds_msg::Pose& pose);

// The ROS 2 name token for vehicle `name` in topic names: config names are [A-Za-z0-9_-] and
// ROS 2 tokens [A-Za-z0-9_], not starting with a digit. '-' becomes '_' (so "cf-1" and "cf_1"
// share topics: don't fly both); anything else that does not fit is an error naming it.
Result<std::string> ros_name_token(std::string_view name);

// The PoseStamped topic of one body (io/dds/README.md): TOPIC with "{body}" replaced by the
// body's name when it contains "{body}", else TOPIC/<body>/pose, vrpn_mocap's convention
// (rt/vrpn_mocap + cf1 -> rt/vrpn_mocap/cf1/pose).
std::string pose_stamped_topic(std::string_view topic, std::string_view body);

}  // namespace hoop::io
