#pragma once
// hoopd's telemetry on DDS as ROS 2 topics, namespaced by the vehicle so that several daemons
// share a domain (io/dds/README.md has the table). For VEHICLE = ros_name_token(vehicle name):
//
//   rt/hoopd/VEHICLE/quad_pose  geometry_msgs/PoseStamped  best-effort, keep-last 1,
//   rt/hoopd/VEHICLE/hoop_pose                              deadline 10 ms offered
//   rt/hoopd/VEHICLE/plan       nav_msgs/Path              reliable, keep-last 1
//   rt/hoopd/VEHICLE/state      hoopd/State                reliable, transient-local, last 1
//   rt/hoopd/VEHICLE/trial      hoopd/TrialResult          reliable, transient-local, last 10
//
// The poses offer a 10 ms deadline because Crazyswarm2-style subscribers request one (a
// writer offering none is refused by them); when the daemon publishes slower than 100 Hz,
// or a body is lost, Cyclone only notes a missed deadline. Header stamps are wall-clock
// (ROS) time of the daemon time given (wall_ns_of), frame_id "world".
//
// For one non-real-time thread (the daemon's telemetry ring consumer): it allocates, and a
// reliable write may block up to 100 ms on a stuck reader.

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/flight/mocap_frame.hpp"
#include "core/util/result.hpp"
#include "io/dds/dds_entities.hpp"
#include "io/dds/dds_participant.hpp"
#include "io/monotonic_clock.hpp"

// The generated C type of a Path's elements (io/dds/dds_msgs.hpp has it; only the .cpp needs
// it complete).
struct geometry_msgs_msg_dds__PoseStamped_;

namespace hoop::io {

// The daemon at one instant, as plain values (hoopd/State).
struct StateSample {
  double time_s = 0.0;  // daemon seconds
  std::string state;    // trial state name, e.g. "Hovering"
  bool armed = false;
  bool flying = false;
  bool link_alive = false;
  double link_quality = 0.0;  // 0..1
  double battery_v = 0.0;     // V; NaN when not known
  bool mocap_fresh = false;
  double mocap_age_s = 0.0;  // s since the last frame's capture; NaN before the first
};

// How a trial ended (hoopd/TrialResult).
struct TrialSample {
  double time_s = 0.0;  // daemon seconds when it ended
  int index = 0;
  std::string outcome;  // clean, clipped_through, clipped_miss, miss, aborted
  bool crossed = false;
  double crossing_error_m = 0.0;
  double crossing_time_s = 0.0;  // daemon seconds
  int replans = 0;
};

using TelemetryStats = DdsWriteStats;

class TelemetryPublisher {
 public:
  static constexpr std::int64_t kPoseDeadlineNs = 10'000'000;  // offered on the pose topics
  static constexpr int kTrialHistory = 10;

  // Its own participant on `domain`; `vehicle` as in the config ([A-Za-z0-9_-], '-' -> '_').
  // Daemon times given to publish_*() are seconds on `time_base`.
  static Result<std::unique_ptr<TelemetryPublisher>> open(int domain, std::string_view vehicle,
                                                          TimeBase time_base);
  ~TelemetryPublisher();

  // Either pose is skipped when not valid. False if a write failed.
  bool publish_poses(double stamp_s, const flight::BodyPose& quad, const flight::BodyPose& hoop);
  bool publish_plan(double stamp_s, std::span<const Eigen::Vector3d> points);
  bool publish_state(const StateSample& sample);
  bool publish_trial(const TrialSample& sample);

  // "rt/hoopd/cf1/" for vehicle cf1: the prefix of every topic above.
  const std::string& topic_prefix() const { return prefix_; }
  TelemetryStats stats() const { return stats_; }
  // Readers matched on the quad pose topic right now (start-up checks and tests).
  int quad_pose_subscribers() const;

 private:
  struct Channel {
    DdsEntity topic;
    DdsEntity writer;
  };
  TelemetryPublisher(DdsParticipant participant, std::string prefix, TimeBase time_base);
  bool write(const Channel& channel, const void* sample);

  DdsParticipant participant_;  // destroyed last, with everything under it
  std::string prefix_;
  TimeBase time_base_;
  Channel quad_pose_, hoop_pose_, plan_, state_, trial_;
  std::string frame_id_ = "world";  // C strings in samples are char*: this is their storage
  std::string state_name_, outcome_;
  std::vector<geometry_msgs_msg_dds__PoseStamped_> plan_poses_;  // the Path's elements, reused
  TelemetryStats stats_;
};

}  // namespace hoop::io
