#pragma once
// `hoopsim serve --dds-poses TOPIC`: the world's mocap frames on DDS as Crazyswarm2's
// motion_capture_tracking publishes /poses, so that a dds:// hoopd (or ROS 2 tooling) reads
// the simulated world as it would read the real bridge. One NamedPoseArray per mocap frame on
// TOPIC (e.g. rt/poses):
//   header.stamp     the wall-clock (ROS) time of the frame's capture
//   header.frame_id  "world"
//   poses            one NamedPose per valid body, named as the NatNet side names it
//                    (ServedBodies: the config's transports.quad_body / hoop_body), the pose in
//                    the world frame (Z-up, m)
// Writer QoS: reliable, keep-last 1 (motion_capture_tracking's default), and an offered 10 ms
// deadline so that Crazyswarm2-style subscribers, which request one, are not refused.
//
// For the serve loop's one thread. A write neither allocates here (the sample is on the
// stack, its strings owned by this object) nor blocks: keep-last history never waits for a
// reader.

#include <cstdint>
#include <memory>
#include <string>

#include "core/flight/mocap_frame.hpp"
#include "core/util/result.hpp"
#include "io/dds/dds_entities.hpp"
#include "io/dds/dds_participant.hpp"
#include "tools/hoopsim/serve/natnet_frames.hpp"

namespace hoop::tools {

using DdsPosePublisherStats = io::DdsWriteStats;

class DdsPosePublisher {
 public:
  static constexpr std::int64_t kDeadlineNs = 10'000'000;  // offered: Crazyswarm2 asks 10 ms

  // Its own participant on `domain` (0..232), a writer on `topic`. Errors name the topic and
  // the domain.
  static Result<std::unique_ptr<DdsPosePublisher>> open(const std::string& topic, int domain,
                                                        const ServedBodies& bodies);
  ~DdsPosePublisher();
  DdsPosePublisher(const DdsPosePublisher&) = delete;
  DdsPosePublisher& operator=(const DdsPosePublisher&) = delete;

  // One sample of `frame`'s valid bodies (possibly none), stamped `capture_wall_ns`
  // (CLOCK_REALTIME ns). False if the write failed (counted in stats()).
  bool publish(const flight::MocapFrame& frame, std::int64_t capture_wall_ns);

  const std::string& topic() const { return topic_; }
  int domain() const { return participant_.domain(); }
  const DdsPosePublisherStats& stats() const { return stats_; }
  // Readers matched right now (tests and start-up checks).
  int subscribers() const;

 private:
  DdsPosePublisher(io::DdsParticipant participant, std::string topic, const ServedBodies& bodies);

  io::DdsParticipant participant_;  // destroyed last, with everything under it
  io::DdsEntity topic_entity_, writer_;
  std::string topic_;
  // The sample's C strings are char*: these are their storage.
  std::string frame_id_ = "world";
  std::string quad_name_, hoop_name_;
  DdsPosePublisherStats stats_;
};

}  // namespace hoop::tools
