// hoopsim serve's mocap frames as a NamedPoseArray topic (dds_pose_publisher.hpp).

#include "tools/hoopsim/serve/dds_pose_publisher.hpp"

#include <utility>

#include "io/dds/dds_entities.hpp"
#include "io/dds/dds_msgs.hpp"
#include "io/dds/ros_conversions.hpp"

namespace hoop::tools {

Result<std::unique_ptr<DdsPosePublisher>> DdsPosePublisher::open(const std::string& topic,
                                                                 int domain,
                                                                 const ServedBodies& bodies) {
  if (topic.empty()) return Error{"--dds-poses needs a topic name (e.g. rt/poses), found ''"};
  const std::string where = "--dds-poses '" + topic + "' on domain " + std::to_string(domain);
  auto participant = io::DdsParticipant::create(domain);
  if (!participant) return Error{where + ": " + participant.error().message};
  std::unique_ptr<DdsPosePublisher> pub(
      new DdsPosePublisher(std::move(participant).value(), topic, bodies));

  auto t = io::create_topic(pub->participant_, io::dds_msg::kNamedPoseArrayDesc, topic);
  if (!t) return Error{where + ": " + t.error().message};
  pub->topic_entity_ = std::move(t).value();
  // motion_capture_tracking's default: reliable, keep-last 1, volatile. A reliable writer
  // also serves best-effort readers; the offered deadline lets those that request one match.
  io::DdsQos qos = io::reliable_qos(1);
  dds_qset_deadline(qos.get(), kDeadlineNs);
  auto w = io::create_writer(pub->participant_, pub->topic_entity_, *qos, topic);
  if (!w) return Error{where + ": " + w.error().message};
  pub->writer_ = std::move(w).value();
  return pub;
}

DdsPosePublisher::DdsPosePublisher(io::DdsParticipant participant, std::string topic,
                                   const ServedBodies& bodies)
    : participant_(std::move(participant)),
      topic_(std::move(topic)),
      quad_name_(bodies.quad_name),
      hoop_name_(bodies.hoop_name) {}

// Members go in reverse order: the writer before its topic, both before the participant.
DdsPosePublisher::~DdsPosePublisher() = default;

bool DdsPosePublisher::publish(const flight::MocapFrame& frame, std::int64_t capture_wall_ns) {
  io::dds_msg::NamedPose poses[2]{};
  std::uint32_t n = 0;
  if (frame.quad.valid) {
    poses[n].name = quad_name_.data();
    poses[n].pose = io::ros_pose(frame.quad);
    ++n;
  }
  if (frame.hoop.valid) {
    poses[n].name = hoop_name_.data();
    poses[n].pose = io::ros_pose(frame.hoop);
    ++n;
  }
  io::dds_msg::NamedPoseArray msg{};
  msg.header.stamp = io::ros_time(capture_wall_ns);
  msg.header.frame_id = frame_id_.data();
  msg.poses._buffer = poses;
  msg.poses._length = n;
  msg.poses._maximum = n;
  msg.poses._release = false;  // ours, on the stack: Cyclone only reads it
  return io::counted_write(writer_, &msg, stats_);
}

int DdsPosePublisher::subscribers() const {
  dds_publication_matched_status_t status{};
  if (dds_get_publication_matched_status(writer_.get(), &status) != DDS_RETCODE_OK) return 0;
  return static_cast<int>(status.current_count);
}

}  // namespace hoop::tools
