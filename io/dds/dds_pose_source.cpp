// Mocap frames from ROS 2 pose topics: readers, a waitset, loaned takes (see the header).

#include "io/dds/dds_pose_source.hpp"

#include <utility>

#include "io/dds/dds_entities.hpp"
#include "io/dds/ros_conversions.hpp"

namespace hoop::io {

namespace {
// What one loaned take hands out: the samples' pointers (null on entry: Cyclone lends its own
// buffer) and their infos. Kept on the stack: a few hundred bytes.
struct Loan {
  std::array<void*, DdsPoseSource::kReaderDepth> samples{};
  std::array<dds_sample_info_t, DdsPoseSource::kReaderDepth> infos{};
};
}  // namespace

Result<std::unique_ptr<DdsPoseSource>> DdsPoseSource::open(const uri::DdsEndpoint& endpoint,
                                                           std::string_view quad_body,
                                                           std::string_view hoop_body,
                                                           TimeBase time_base) {
  if (endpoint.topic.empty()) return Error{"dds:// mocap source: the topic is empty"};
  if (quad_body.empty() || hoop_body.empty()) {
    return Error{"dds:// mocap source on '" + endpoint.topic + "': body names must not be empty"};
  }
  if (quad_body == hoop_body) {
    return Error{"dds:// mocap source on '" + endpoint.topic + "': quad and hoop are both '" +
                 std::string(quad_body) + "'"};
  }
  auto participant = DdsParticipant::create(endpoint.domain);
  if (!participant) {
    return Error{"dds:// mocap source on '" + endpoint.topic + "': " + participant.error().message};
  }
  std::unique_ptr<DdsPoseSource> source(
      new DdsPoseSource(std::move(participant).value(), std::string(quad_body),
                        std::string(hoop_body), time_base, endpoint.type));

  const dds_entity_t waitset = dds_create_waitset(source->participant_.handle());
  if (waitset < 0) return dds_error("dds_create_waitset", waitset);
  source->waitset_ = DdsEntity(waitset);

  if (endpoint.type == uri::DdsPoseType::kNamedPoseArray) {
    if (auto e = source->add_reader(endpoint.topic, Role::kBoth)) return *e;
  } else {
    if (auto e = source->add_reader(pose_stamped_topic(endpoint.topic, quad_body), Role::kQuad)) {
      return *e;
    }
    if (auto e = source->add_reader(pose_stamped_topic(endpoint.topic, hoop_body), Role::kHoop)) {
      return *e;
    }
  }
  return source;
}

DdsPoseSource::DdsPoseSource(DdsParticipant participant, std::string quad, std::string hoop,
                             TimeBase time_base, uri::DdsPoseType type)
    : participant_(std::move(participant)),
      quad_name_(std::move(quad)),
      hoop_name_(std::move(hoop)),
      time_base_(time_base),
      type_(type) {}

// Members go in reverse order: the waitset, then each reader's condition, reader and topic,
// and the participant last.
DdsPoseSource::~DdsPoseSource() = default;

std::optional<Error> DdsPoseSource::add_reader(const std::string& topic_name, Role role) {
  const dds_topic_descriptor_t& type = type_ == uri::DdsPoseType::kNamedPoseArray
                                           ? dds_msg::kNamedPoseArrayDesc
                                           : dds_msg::kPoseStampedDesc;
  auto topic = create_topic(participant_, type, topic_name);
  if (!topic) return topic.error();
  // Best-effort matches every publisher (a reliable one delivers best-effort to us); no
  // deadline, so no publisher is refused for offering none. Depth 16: frames wait for the
  // ingest thread instead of being overwritten by the next one.
  const DdsQos qos = sensor_qos(kReaderDepth);
  auto reader = create_reader(participant_, *topic, *qos, topic_name);
  if (!reader) return reader.error();
  const dds_entity_t condition = dds_create_readcondition(reader->get(), DDS_ANY_STATE);
  if (condition < 0)
    return dds_error("dds_create_readcondition on '" + topic_name + "'", condition);
  const dds_return_t rc = dds_waitset_attach(waitset_.get(), condition, reader_count_);
  if (rc < 0) {
    dds_delete(condition);
    return dds_error("dds_waitset_attach for '" + topic_name + "'", rc);
  }
  Reader& slot = readers_[static_cast<std::size_t>(reader_count_)];
  slot.topic = std::move(topic).value();
  slot.reader = std::move(reader).value();
  slot.condition = DdsEntity(condition);
  slot.role = role;
  topic_names_[static_cast<std::size_t>(reader_count_)] = topic_name;
  ++reader_count_;
  return std::nullopt;
}

std::optional<flight::MocapFrame> DdsPoseSource::receive(double timeout_s) {
  const std::int64_t timeout_ns =
      timeout_s > 0.0 ? static_cast<std::int64_t>(timeout_s * 1e9) : std::int64_t{0};
  const std::int64_t deadline = monotonic_ns() + timeout_ns;
  while (batch_next_ >= batch_size_) {
    if (drain() > 0) break;
    const std::int64_t remaining = deadline - monotonic_ns();
    if (remaining <= 0) return std::nullopt;
    const dds_return_t rc = dds_waitset_wait(waitset_.get(), nullptr, 0, remaining);
    if (rc < 0) {
      count_error(rc);
      return std::nullopt;
    }
  }
  const flight::MocapFrame& frame = batch_[static_cast<std::size_t>(batch_next_++)];
  if (frame.capture_time < last_delivered_) {
    late_.fetch_add(1, std::memory_order_relaxed);
  } else {
    last_delivered_ = frame.capture_time;
  }
  frames_.fetch_add(1, std::memory_order_relaxed);
  return frame;
}

int DdsPoseSource::drain() {
  batch_size_ = 0;
  batch_next_ = 0;
  for (int i = 0; i < reader_count_; ++i) take_from(readers_[static_cast<std::size_t>(i)]);
  if (reader_count_ > 1) sort_batch();
  return batch_size_;
}

void DdsPoseSource::take_from(Reader& r) {
  Loan loan;
  const dds_return_t n =
      dds_take(r.reader.get(), loan.samples.data(), loan.infos.data(), kReaderDepth, kReaderDepth);
  if (n < 0) {
    count_error(n);
    return;
  }
  if (n == 0) return;  // no loan is outstanding when nothing was taken
  // One clock reading for the batch: the samples were all waiting when taken.
  const double receive_s = time_base_.seconds(monotonic_ns());
  const std::int64_t wall_ns = wall_now_ns();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // Invalid samples only tell of a writer gone (unregister/dispose): no pose in them.
    if (!loan.infos[k].valid_data) continue;
    samples_.fetch_add(1, std::memory_order_relaxed);
    flight::MocapFrame& frame = batch_[static_cast<std::size_t>(batch_size_++)];
    frame = flight::MocapFrame{};
    if (r.role == Role::kBoth) {
      const auto* msg = static_cast<const dds_msg::NamedPoseArray*>(loan.samples[k]);
      frame.capture_time = capture_time(ros_time_ns(msg->header.stamp), receive_s, wall_ns);
      bool quad_seen = false, hoop_seen = false;
      for (std::uint32_t j = 0; j < msg->poses._length; ++j) {
        const dds_msg::NamedPose& named = msg->poses._buffer[j];
        const std::string_view name = named.name != nullptr ? named.name : "";
        // The first pose of a name counts (a well-formed array has each name once).
        if (!quad_seen && name == quad_name_) {
          frame.quad = body_pose(named.pose);
          quad_seen = true;
        } else if (!hoop_seen && name == hoop_name_) {
          frame.hoop = body_pose(named.pose);
          hoop_seen = true;
        }
      }
    } else {
      const auto* msg = static_cast<const dds_msg::PoseStamped*>(loan.samples[k]);
      frame.capture_time = capture_time(ros_time_ns(msg->header.stamp), receive_s, wall_ns);
      (r.role == Role::kQuad ? frame.quad : frame.hoop) = body_pose(msg->pose);
    }
  }
  const dds_return_t rc = dds_return_loan(r.reader.get(), loan.samples.data(), n);
  if (rc < 0) count_error(rc);
}

double DdsPoseSource::capture_time(std::int64_t stamp_ns, double receive_s, std::int64_t wall_ns) {
  const double age = static_cast<double>(wall_ns - stamp_ns) * 1e-9;
  if (age < -kMaxStampAge || age > kMaxStampAge) {
    unsynchronised_.fetch_add(1, std::memory_order_relaxed);
    return receive_s;
  }
  return age > 0.0 ? receive_s - age : receive_s;
}

void DdsPoseSource::sort_batch() {
  // Insertion sort by capture time: at most 2 * 16 frames, each reader's already in order, and
  // stable (equal times keep the order they were taken in). No allocation, unlike
  // std::stable_sort.
  for (int i = 1; i < batch_size_; ++i) {
    flight::MocapFrame frame = batch_[static_cast<std::size_t>(i)];
    int j = i;
    while (j > 0 && batch_[static_cast<std::size_t>(j - 1)].capture_time > frame.capture_time) {
      batch_[static_cast<std::size_t>(j)] = batch_[static_cast<std::size_t>(j - 1)];
      --j;
    }
    batch_[static_cast<std::size_t>(j)] = frame;
  }
}

void DdsPoseSource::count_error(std::int32_t return_code) {
  errors_.fetch_add(1, std::memory_order_relaxed);
  last_error_.store(return_code, std::memory_order_relaxed);
}

MocapSourceStats DdsPoseSource::stats() const {
  return MocapSourceStats{frames_.load(std::memory_order_relaxed),
                          late_.load(std::memory_order_relaxed)};
}

DdsPoseSourceStats DdsPoseSource::dds_stats() const {
  return DdsPoseSourceStats{
      samples_.load(std::memory_order_relaxed), unsynchronised_.load(std::memory_order_relaxed),
      errors_.load(std::memory_order_relaxed), last_error_.load(std::memory_order_relaxed)};
}

int DdsPoseSource::matched_publishers() const {
  int total = 0;
  for (int i = 0; i < reader_count_; ++i) {
    dds_subscription_matched_status_t status{};
    if (dds_get_subscription_matched_status(readers_[static_cast<std::size_t>(i)].reader.get(),
                                            &status) == DDS_RETCODE_OK) {
      total += static_cast<int>(status.current_count);
    }
  }
  return total;
}

}  // namespace hoop::io
