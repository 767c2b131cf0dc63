// hoopd's telemetry topics: writers with the QoS the header's table gives, samples built from
// plain values.

#include "io/dds/telemetry_publisher.hpp"

#include <utility>

#include "io/dds/dds_entities.hpp"
#include "io/dds/ros_conversions.hpp"

namespace hoop::io {

namespace {
Result<DdsEntity> make_writer(const DdsParticipant& participant, DdsEntity& topic_out,
                              const dds_topic_descriptor_t& type, const std::string& name,
                              const dds_qos_t& qos) {
  auto topic = create_topic(participant, type, name);
  if (!topic) return topic.error();
  auto writer = create_writer(participant, *topic, qos, name);
  if (!writer) return writer.error();
  topic_out = std::move(topic).value();
  return writer;
}
}  // namespace

Result<std::unique_ptr<TelemetryPublisher>> TelemetryPublisher::open(int domain,
                                                                     std::string_view vehicle,
                                                                     TimeBase time_base) {
  auto token = ros_name_token(vehicle);
  if (!token) return Error{"DDS telemetry: " + token.error().message};
  auto participant = DdsParticipant::create(domain);
  if (!participant) return Error{"DDS telemetry: " + participant.error().message};
  std::unique_ptr<TelemetryPublisher> pub(new TelemetryPublisher(
      std::move(participant).value(), "rt/hoopd/" + *token + "/", time_base));

  struct Spec {
    Channel* channel;
    const dds_topic_descriptor_t* type;
    const char* suffix;
    DdsQos qos;
  };
  Spec specs[] = {
      {&pub->quad_pose_, &dds_msg::kPoseStampedDesc, "quad_pose", sensor_qos(1, kPoseDeadlineNs)},
      {&pub->hoop_pose_, &dds_msg::kPoseStampedDesc, "hoop_pose", sensor_qos(1, kPoseDeadlineNs)},
      {&pub->plan_, &dds_msg::kPathDesc, "plan", reliable_qos(1)},
      {&pub->state_, &dds_msg::kStateDesc, "state", reliable_qos(1, Durability::kTransientLocal)},
      {&pub->trial_, &dds_msg::kTrialResultDesc, "trial",
       reliable_qos(kTrialHistory, Durability::kTransientLocal)},
  };
  for (Spec& spec : specs) {
    auto writer = make_writer(pub->participant_, spec.channel->topic, *spec.type,
                              pub->prefix_ + spec.suffix, *spec.qos);
    if (!writer) return Error{"DDS telemetry: " + writer.error().message};
    spec.channel->writer = std::move(writer).value();
  }
  return pub;
}

TelemetryPublisher::TelemetryPublisher(DdsParticipant participant, std::string prefix,
                                       TimeBase time_base)
    : participant_(std::move(participant)), prefix_(std::move(prefix)), time_base_(time_base) {}

// Members go in reverse order: writers before their topics, all before the participant.
TelemetryPublisher::~TelemetryPublisher() = default;

bool TelemetryPublisher::write(const Channel& channel, const void* sample) {
  return counted_write(channel.writer, sample, stats_);
}

bool TelemetryPublisher::publish_poses(double stamp_s, const flight::BodyPose& quad,
                                       const flight::BodyPose& hoop) {
  dds_msg::PoseStamped msg{};
  msg.header.stamp = ros_time(wall_ns_of(time_base_, stamp_s));
  msg.header.frame_id = frame_id_.data();
  bool ok = true;
  if (quad.valid) {
    msg.pose = ros_pose(quad);
    ok = write(quad_pose_, &msg) && ok;
  }
  if (hoop.valid) {
    msg.pose = ros_pose(hoop);
    ok = write(hoop_pose_, &msg) && ok;
  }
  return ok;
}

bool TelemetryPublisher::publish_plan(double stamp_s, std::span<const Eigen::Vector3d> points) {
  dds_msg::Path msg{};
  msg.header.stamp = ros_time(wall_ns_of(time_base_, stamp_s));
  msg.header.frame_id = frame_id_.data();
  plan_poses_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    dds_msg::PoseStamped& pose = plan_poses_[i];
    pose = dds_msg::PoseStamped{};
    pose.header = msg.header;
    pose.pose.position = {points[i].x(), points[i].y(), points[i].z()};
    pose.pose.orientation = {0.0, 0.0, 0.0, 1.0};  // a path of positions: attitude unknown
  }
  msg.poses._buffer = plan_poses_.data();
  msg.poses._length = static_cast<std::uint32_t>(plan_poses_.size());
  msg.poses._maximum = msg.poses._length;
  msg.poses._release = false;  // ours: Cyclone only reads it
  return write(plan_, &msg);
}

bool TelemetryPublisher::publish_state(const StateSample& sample) {
  state_name_ = sample.state;
  dds_msg::State msg{};
  msg.header.stamp = ros_time(wall_ns_of(time_base_, sample.time_s));
  msg.header.frame_id = frame_id_.data();
  msg.state = state_name_.data();
  msg.daemon_time = sample.time_s;
  msg.armed = sample.armed;
  msg.flying = sample.flying;
  msg.link_alive = sample.link_alive;
  msg.link_quality = sample.link_quality;
  msg.battery_voltage = sample.battery_v;
  msg.mocap_fresh = sample.mocap_fresh;
  msg.mocap_age = sample.mocap_age_s;
  return write(state_, &msg);
}

bool TelemetryPublisher::publish_trial(const TrialSample& sample) {
  outcome_ = sample.outcome;
  dds_msg::TrialResult msg{};
  msg.header.stamp = ros_time(wall_ns_of(time_base_, sample.time_s));
  msg.header.frame_id = frame_id_.data();
  msg.index = sample.index;
  msg.outcome = outcome_.data();
  msg.crossed = sample.crossed;
  msg.crossing_error = sample.crossing_error_m;
  msg.crossing_time = sample.crossing_time_s;
  msg.replans = sample.replans;
  return write(trial_, &msg);
}

int TelemetryPublisher::quad_pose_subscribers() const {
  dds_publication_matched_status_t status{};
  if (dds_get_publication_matched_status(quad_pose_.writer.get(), &status) != DDS_RETCODE_OK) {
    return 0;
  }
  return static_cast<int>(status.current_count);
}

}  // namespace hoop::io
