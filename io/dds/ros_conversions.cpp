// Times, poses and ROS 2 names for the DDS topics.

#include "io/dds/ros_conversions.hpp"

#include <cmath>
#include <ctime>

namespace hoop::io {

namespace {
constexpr std::int64_t kNsPerS = 1'000'000'000;

std::int64_t clock_ns(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

bool is_ascii_alnum(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}
}  // namespace

dds_msg::Time ros_time(std::int64_t ns) {
  std::int64_t sec = ns / kNsPerS;
  std::int64_t rem = ns % kNsPerS;
  if (rem < 0) {
    rem += kNsPerS;
    sec -= 1;
  }
  return dds_msg::Time{static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(rem)};
}

std::int64_t ros_time_ns(const dds_msg::Time& time) {
  return static_cast<std::int64_t>(time.sec) * kNsPerS + static_cast<std::int64_t>(time.nanosec);
}

std::int64_t wall_now_ns() {
  return clock_ns(CLOCK_REALTIME);
}

std::int64_t wall_ns_of(const TimeBase& time_base, double daemon_s) {
  const std::int64_t mono = clock_ns(CLOCK_MONOTONIC);
  const std::int64_t wall = clock_ns(CLOCK_REALTIME);
  const auto daemon_ns =
      time_base.epoch_ns + static_cast<std::int64_t>(std::llround(daemon_s * 1e9));
  return wall + (daemon_ns - mono);
}

dds_msg::Pose ros_pose(const flight::BodyPose& body) {
  dds_msg::Pose pose{};
  pose.position = {body.position.x(), body.position.y(), body.position.z()};
  const Eigen::Quaterniond& q = body.attitude;
  pose.orientation = {q.x(), q.y(), q.z(), q.w()};
  return pose;
}

flight::BodyPose body_pose(const dds_msg::Pose& pose) {
  flight::BodyPose body;
  body.position = {pose.position.x, pose.position.y, pose.position.z};
  const Eigen::Quaterniond q(pose.orientation.w, pose.orientation.x, pose.orientation.y,
                             pose.orientation.z);
  const double norm = q.norm();
  const bool finite = body.position.allFinite() && std::isfinite(norm);
  body.valid = finite && norm >= 0.5 && norm <= 1.5;
  body.attitude = body.valid ? q.normalized() : Eigen::Quaterniond::Identity();
  return body;
}

Result<std::string> ros_name_token(std::string_view name) {
  if (name.empty()) return Error{"vehicle name for DDS topics is empty"};
  std::string token(name);
  for (std::size_t i = 0; i < token.size(); ++i) {
    char& c = token[i];
    if (c == '-') c = '_';
    if (!is_ascii_alnum(c) && c != '_') {
      return Error{"vehicle name '" + std::string(name) + "' has '" + std::string(1, name[i]) +
                   "' at " + std::to_string(i) + ": DDS topic names take [A-Za-z0-9_-]"};
    }
  }
  if (token.front() >= '0' && token.front() <= '9') {
    return Error{"vehicle name '" + std::string(name) +
                 "' starts with a digit: ROS 2 topic name tokens may not"};
  }
  return token;
}

std::string pose_stamped_topic(std::string_view topic, std::string_view body) {
  constexpr std::string_view kPlaceholder = "{body}";
  std::string out(topic);
  if (const auto at = out.find(kPlaceholder); at != std::string::npos) {
    out.replace(at, kPlaceholder.size(), body);
    return out;
  }
  return out + "/" + std::string(body) + "/pose";
}

}  // namespace hoop::io
