#include "core/scoring/crossing_scorer.hpp"

#include <algorithm>
#include <cmath>

#include "core/util/check.hpp"

namespace hoop::scoring {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kClean:
      return "clean";
    case Outcome::kClippedThrough:
      return "clipped_through";
    case Outcome::kClippedMiss:
      return "clipped_miss";
    case Outcome::kMiss:
      return "miss";
  }
  return "?";
}

const char* to_string(MissReason r) {
  switch (r) {
    case MissReason::kNone:
      return "";
    case MissReason::kOutsideTheRing:
      return "crossed the hoop's plane outside the ring";
    case MissReason::kNeverReachedThePlane:
      return "never reached the hoop's plane";
  }
  return "?";
}

CrossingScorer::CrossingScorer(double hoop_radius, double tube_radius, double quad_radius)
    : hoop_radius_(hoop_radius), contact_distance_(tube_radius + quad_radius) {
  HOOP_CHECK(hoop_radius > 0 && tube_radius >= 0 && quad_radius >= 0,
             "hoop radius " << hoop_radius << ", tube radius " << tube_radius << ", quad radius "
                            << quad_radius);
}

double CrossingScorer::rim_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre,
                                    const Eigen::Vector3d& normal, double radius) {
  const Eigen::Vector3d w = p - centre;
  const double along = w.dot(normal);
  const double across = (w - along * normal).norm();
  return std::hypot(across - radius, along);
}

void CrossingScorer::update(double t, const Eigen::Vector3d& quad, const Eigen::Vector3d& centre,
                            const Eigen::Vector3d& normal) {
  const double clearance = rim_distance(quad, centre, normal, hoop_radius_) - contact_distance_;
  score_.min_clearance = std::min(score_.min_clearance, clearance);
  if (clearance < 0.0) score_.contact = true;

  const Eigen::Vector3d offset = quad - centre;
  const double side = offset.dot(normal);
  if (has_last_ && !score_.crossed && (side > 0.0) != (last_side_ > 0.0)) {
    // Linear interpolation of the offset between the two steps to where it is in the plane.
    const double f = last_side_ / (last_side_ - side);
    const Eigen::Vector3d at = last_offset_ + f * (offset - last_offset_);
    const Eigen::Vector3d n = (last_normal_ + f * (normal - last_normal_)).normalized();
    const Eigen::Vector3d in_plane = at - at.dot(n) * n;
    // Plane axes: "up" is world z projected into the plane; "across" completes them.
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ() - n[2] * n;
    up = up.norm() > 1e-9 ? up.normalized() : Eigen::Vector3d(n.unitOrthogonal());
    const Eigen::Vector3d across = n.cross(up);
    score_.crossed = true;
    score_.time = last_t_ + f * (t - last_t_);
    score_.point = {in_plane.dot(across), in_plane.dot(up)};
    score_.error = in_plane.norm();
  }
  has_last_ = true;
  last_t_ = t;
  last_side_ = side;
  last_offset_ = offset;
  last_normal_ = normal;
}

Score CrossingScorer::score() const {
  Score s = score_;
  const bool through = s.crossed && s.error < hoop_radius_;
  if (through) {
    s.outcome = s.contact ? Outcome::kClippedThrough : Outcome::kClean;
    s.reason = MissReason::kNone;
  } else {
    s.outcome = s.contact ? Outcome::kClippedMiss : Outcome::kMiss;
    s.reason = s.crossed ? MissReason::kOutsideTheRing : MissReason::kNeverReachedThePlane;
  }
  return s;
}

}  // namespace hoop::scoring
