#pragma once
// A mocap frame as plain words, for the lock-free rings (which copy items word by word and so
// take only trivially copyable types; Eigen's vectors are not, formally). `received_ns` is when
// the ingest thread took the frame from its source (CLOCK_MONOTONIC).

#include <cstdint>

#include "core/flight/mocap_frame.hpp"

namespace hoop::daemon {

struct PoseRecord {
  bool valid = false;
  double position[3] = {0, 0, 0};
  double attitude[4] = {1, 0, 0, 0};  // w x y z
};

struct FrameRecord {
  double capture_time = 0.0;
  std::int64_t received_ns = 0;
  PoseRecord quad, hoop;
};

inline PoseRecord to_record(const flight::BodyPose& b) {
  PoseRecord r;
  r.valid = b.valid;
  for (int i = 0; i < 3; ++i) r.position[i] = b.position[i];
  r.attitude[0] = b.attitude.w();
  r.attitude[1] = b.attitude.x();
  r.attitude[2] = b.attitude.y();
  r.attitude[3] = b.attitude.z();
  return r;
}

inline flight::BodyPose from_record(const PoseRecord& r) {
  flight::BodyPose b;
  b.valid = r.valid;
  b.position = {r.position[0], r.position[1], r.position[2]};
  b.attitude = Eigen::Quaterniond(r.attitude[0], r.attitude[1], r.attitude[2], r.attitude[3]);
  return b;
}

inline FrameRecord to_record(const flight::MocapFrame& f, std::int64_t received_ns) {
  return {f.capture_time, received_ns, to_record(f.quad), to_record(f.hoop)};
}

inline flight::MocapFrame from_record(const FrameRecord& r) {
  flight::MocapFrame f;
  f.capture_time = r.capture_time;
  f.quad = from_record(r.quad);
  f.hoop = from_record(r.hoop);
  return f;
}

}  // namespace hoop::daemon
