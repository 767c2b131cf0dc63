#pragma once
// Mocap frames from ROS 2 pose topics on DDS (dds://TOPIC?domain=N&type=...), so hoopd flies
// from the same stream as Crazyswarm2 and ROS 2 tools:
//
//   type=named_pose_array  one reader on TOPIC (motion_capture_tracking's rt/poses, type
//                          NamedPoseArray): the quad and hoop picked out by name. One frame
//                          per sample; a body absent from the array is invalid in that frame.
//   type=pose_stamped      one reader per body on pose_stamped_topic(TOPIC, body) (vrpn_mocap:
//                          rt/vrpn_mocap/<body>/pose, or TOPIC with "{body}" in it). One frame
//                          per sample, with only that body valid.
//
// Readers are best-effort (matching reliable and best-effort publishers alike), keep-last 16,
// no deadline requested. Each receive() returns the oldest sample not yet returned: samples
// are taken in batches (all that are waiting, oldest first; across the pose_stamped readers,
// in capture-time order), so none is dropped unless 16 pile up in one reader.
//
// capture_time (daemon seconds on `time_base`): the receive time (when taken from the reader)
// minus the age the header stamp gives, age = wall clock now - stamp, when that age is within
// ±0.5 s, i.e. when publisher and daemon clocks plausibly agree (same host, or NTP/PTP);
// a negative age (the publisher's clock slightly ahead) counts as 0. Otherwise the receive time
// alone (counted in DdsPoseSourceStats::unsynchronised_stamps).
//
// Allocation: samples are loaned from the reader (dds_take into null pointers) and converted in
// place, so hoopd allocates nothing per sample. Cyclone itself allocates and frees the
// sample's strings and sequences (frame_id, names, the pose array) while deserialising, and
// buffers in its receive threads.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/flight/mocap_frame.hpp"
#include "core/uri/endpoint.hpp"
#include "core/util/result.hpp"
#include "io/dds/dds_participant.hpp"
#include "io/mocap_source.hpp"
#include "io/monotonic_clock.hpp"

namespace hoop::io {

struct DdsPoseSourceStats {
  std::uint64_t samples = 0;                // data samples taken from the readers
  std::uint64_t unsynchronised_stamps = 0;  // header stamp not trusted: receive time used
  std::uint64_t errors = 0;                 // failed waits or takes
  std::int32_t last_error = 0;              // dds_return_t of the last failure (dds_strretcode)
};

class DdsPoseSource final : public MocapSource {
 public:
  static constexpr int kReaderDepth = 16;
  static constexpr double kMaxStampAge = 0.5;  // s, |wall now - header stamp| still trusted

  static Result<std::unique_ptr<DdsPoseSource>> open(const uri::DdsEndpoint& endpoint,
                                                     std::string_view quad_body,
                                                     std::string_view hoop_body,
                                                     TimeBase time_base);
  ~DdsPoseSource() override;

  std::optional<flight::MocapFrame> receive(double timeout_s) override;
  MocapSourceStats stats() const override;
  DdsPoseSourceStats dds_stats() const;
  // The topics read, e.g. {"rt/poses"} or {"rt/vrpn_mocap/cf1/pose", "rt/vrpn_mocap/hoop/pose"}.
  const std::array<std::string, 2>& topics() const { return topic_names_; }
  int reader_count() const { return reader_count_; }
  // Readers' matched publishers right now (for start-up checks and tests).
  int matched_publishers() const;

 private:
  enum class Role { kBoth, kQuad, kHoop };
  struct Reader {
    DdsEntity topic;
    DdsEntity reader;
    DdsEntity condition;
    Role role = Role::kBoth;
  };

  DdsPoseSource(DdsParticipant participant, std::string quad, std::string hoop, TimeBase time_base,
                uri::DdsPoseType type);
  std::optional<Error> add_reader(const std::string& topic, Role role);
  // Takes what is waiting in every reader into batch_, oldest first. Returns the count.
  int drain();
  void take_from(Reader& reader);
  double capture_time(std::int64_t stamp_ns, double receive_s, std::int64_t wall_ns);
  void sort_batch();
  void count_error(std::int32_t return_code);

  // Destroyed last: deleting the participant deletes all the entities below as well.
  DdsParticipant participant_;
  std::string quad_name_, hoop_name_;
  TimeBase time_base_;
  uri::DdsPoseType type_;
  std::array<std::string, 2> topic_names_;
  std::array<Reader, 2> readers_;
  int reader_count_ = 0;
  DdsEntity waitset_;

  std::array<flight::MocapFrame, 2 * kReaderDepth> batch_{};
  int batch_size_ = 0, batch_next_ = 0;
  double last_delivered_ = -1e300;

  std::atomic<std::uint64_t> frames_{0}, late_{0}, samples_{0}, unsynchronised_{0}, errors_{0};
  std::atomic<std::int32_t> last_error_{0};
};

}  // namespace hoop::io
