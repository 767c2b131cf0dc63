#include "core/flight/mocap_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/math/euler_zyx.hpp"
#include "core/util/check.hpp"

namespace hoop::flight {

namespace {

// The quad's fit spans 0.25 s (30 frames at 120 Hz, at least 8); the hoop's 0.1 s with gravity
// taken out (12 frames, at least 5: 0.03 m/s of speed noise at 3 mm, and the rising throw is
// seen within 40 ms).
constexpr double kQuadWindow = 0.25;  // s
constexpr int kQuadWindowMin = 8;
constexpr double kHoopWindow = 0.1;  // s
constexpr int kHoopWindowMin = 5;
// The hoop's fit starts again when it leaves the hand: a ballistic line through the still
// samples before the release and the flying ones after it reads the throw late and slow (the
// rising hoop seen above the threshold about 80 ms after it passed, its apex low). Three
// samples in a row 3 cm off the fit: a hoop released at 4 m/s is 3.3 cm off one 120 Hz frame
// later. A still hoop under 3 mm of noise per axis stays inside 3 cm by about five standard
// deviations (with gravity taken out the fit expects it about 1 cm low). A run of one or two
// that comes back to the line is a glitch the outlier gate let through (under 12 cm) and
// leaves the fit (MotionWindow). The fit is valid again on the fifth frame after the release
// (three kept, two more). docs/design.md "Seeing the throw" has what it changed.
constexpr double kHoopDeparture = 0.03;  // m
constexpr int kHoopDepartures = 3;
// The outlier gate (core/estimation/outlier_gate.hpp): a sample more than 10 cm plus 2 m/s
// times its age from where the body's velocity said it would be is not believed; three in a
// row and it is. 2 m/s per second of age covers 20 m/s² of manoeuvre over a 0.2 s gap; mocap
// noise (0.2-3 mm) is far inside the 10 cm.
constexpr double kGateBase = 0.10;   // m
constexpr double kGateGrowth = 2.0;  // m/s
constexpr int kGateGiveUpAfter = 3;

}  // namespace

namespace {

const MocapEstimatorSettings& checked(const MocapEstimatorSettings& s) {
  HOOP_CHECK(std::isfinite(s.cutoff_hz) && s.cutoff_hz > 0.0, "cutoff_hz = " << s.cutoff_hz);
  HOOP_CHECK(std::isfinite(s.max_gap) && s.max_gap > 0.0, "max_gap = " << s.max_gap << " s");
  HOOP_CHECK(std::isfinite(s.mocap_stale) && s.mocap_stale > 0.0,
             "mocap_stale = " << s.mocap_stale << " s");
  HOOP_CHECK(std::isfinite(s.gravity) && s.gravity > 0.0, "gravity = " << s.gravity);
  return s;
}

}  // namespace

MocapEstimator::MocapEstimator(const MocapEstimatorSettings& s)
    : settings_(checked(s)),
      quad_position_(s.cutoff_hz, s.max_gap),
      quad_angles_(s.cutoff_hz, s.max_gap, estimation::VelocityObserver::Kind::kAngles),
      hoop_position_(s.cutoff_hz, s.max_gap),
      quad_gate_(kGateBase, kGateGrowth, kGateGiveUpAfter),
      hoop_gate_(kGateBase, kGateGrowth, kGateGiveUpAfter),
      quad_motion_(kQuadWindow, s.max_gap, kQuadWindowMin),
      hoop_motion_(kHoopWindow, s.max_gap, kHoopWindowMin, {0, 0, -s.gravity}) {
  hoop_motion_.restart_on_departure(kHoopDeparture, kHoopDepartures);
}

// Whether a body's sample is believed: `predicted` is where its observer says it is at t.
bool MocapEstimator::believe(estimation::OutlierGate& gate, estimation::VelocityObserver& observer,
                             double t, const Eigen::Vector3d& p, const Eigen::Vector3d& predicted) {
  if (!observer.valid() || t <= observer.last_time()) return true;  // nothing to doubt it by
  switch (gate.check(t - observer.last_time(), (p - predicted).norm())) {
    case estimation::OutlierGate::Verdict::kAccept:
      return true;
    case estimation::OutlierGate::Verdict::kReject:
      ++outliers_;
      return false;
    case estimation::OutlierGate::Verdict::kReanchor:
      observer.reset();  // it did move: start again from here
      return true;
  }
  return true;
}

namespace {

// The observer's newest sample time, or before any time when it has none: a sample it takes
// is newer than this.
double newest(const estimation::VelocityObserver& o) {
  return o.has_sample() ? o.last_time() : -std::numeric_limits<double>::infinity();
}

}  // namespace

MocapEstimator::Taken MocapEstimator::on_mocap(const MocapFrame& f) {
  Taken taken;
  const double t = f.capture_time;
  if (f.quad.valid) {
    const double dt = t - quad_position_.last_time();
    const Eigen::Vector3d predicted = quad_position_.value() + quad_position_.velocity() * dt;
    const bool was_valid = quad_position_.valid();
    if (believe(quad_gate_, quad_position_, t, f.quad.position, predicted)) {
      if (was_valid && !quad_position_.valid()) {  // re-anchored
        quad_angles_.reset();
        quad_motion_.reset();
      }
      const double before = newest(quad_position_);
      quad_position_.update(t, f.quad.position);
      taken.quad = newest(quad_position_) > before;
      quad_motion_.update(t, f.quad.position);
      quad_angles_.update(t, math::euler_zyx(f.quad.attitude.toRotationMatrix()));
    }
  }
  if (f.hoop.valid) {
    const double dt = t - hoop_position_.last_time();
    Eigen::Vector3d predicted = hoop_position_.value() + hoop_position_.velocity() * dt;
    predicted.z() -= 0.5 * settings_.gravity * dt * dt;  // a thrown hoop falls
    const bool was_valid = hoop_position_.valid();
    if (believe(hoop_gate_, hoop_position_, t, f.hoop.position, predicted)) {
      if (was_valid && !hoop_position_.valid()) hoop_motion_.reset();  // re-anchored
      const double before = newest(hoop_position_);
      hoop_position_.update(t, f.hoop.position);
      taken.hoop = newest(hoop_position_) > before;
      hoop_motion_.update(t, f.hoop.position);
      hoop_normal_ = f.hoop.attitude * Eigen::Vector3d::UnitX();
    }
  }
  return taken;
}

bool MocapEstimator::quad_fresh(double t) const {
  return quad_position_.has_sample() && quad_angles_.has_sample() &&
         t - quad_position_.last_time() <= settings_.mocap_stale;
}

model::State MocapEstimator::quad_state(double t) const {
  const double ahead = std::clamp(t - quad_position_.last_time(), 0.0, settings_.mocap_stale);
  model::State x;
  x.segment<3>(model::kPos) = quad_position_.value() + ahead * quad_position_.velocity();
  x.segment<3>(model::kEuler) = quad_angles_.value() + ahead * quad_angles_.velocity();
  x.segment<3>(model::kVel) = quad_position_.velocity();
  x.segment<3>(model::kEulerRate) = quad_angles_.velocity();
  return x;
}

bool MocapEstimator::hoop_seen(double t) const {
  return hoop_position_.has_sample() && t - hoop_position_.last_time() <= settings_.mocap_stale;
}

bool MocapEstimator::hoop_fresh(double t) const {
  return hoop_position_.valid() && hoop_motion_.valid() &&
         t - hoop_position_.last_time() <= settings_.max_gap;
}

}  // namespace hoop::flight
