#pragma once
// What the flight software believes of the quad and the hoop from mocap: per body a velocity
// observer (the quad's attitude too), an outlier gate in front of it (a marker swap is a jump
// of tens of centimetres for one frame), and a window fit for the state changes to ask (still,
// rising, settled) rather than the observers' noisy finite differences; the hoop's fit, with
// gravity taken out, also feeds the predictor. One unit, so that the pipeline's state logic
// reads estimates and never the frames. Sized at construction; nothing here allocates.

#include <Eigen/Core>
#include <cmath>

#include "core/estimation/motion_window.hpp"
#include "core/estimation/outlier_gate.hpp"
#include "core/estimation/velocity_observer.hpp"
#include "core/flight/mocap_frame.hpp"
#include "core/model/quad_model.hpp"

namespace hoop::flight {

// The config's values (PipelineSettings); none of their own, so that no second default exists
// beside the schema's. The estimator refuses one left unset (NaN), naming it.
struct MocapEstimatorSettings {
  double cutoff_hz = NAN;    // Hz: the observers' low-pass (estimation.cutoff_hz)
  double max_gap = NAN;      // s: a gap longer than this resets an observer (estimation.max_gap)
  double mocap_stale = NAN;  // s: an older position is not flown on (failsafes.mocap_stale)
  double gravity = NAN;      // m/s², taken out of the hoop's fit (vehicle.gravity)
};

class MocapEstimator {
 public:
  explicit MocapEstimator(const MocapEstimatorSettings& settings);

  // Which of the frame's poses the observers took: believed by the outlier gate and newer
  // than their last (what the status and the flight log report of each body).
  struct Taken {
    bool quad = false, hoop = false;
  };
  Taken on_mocap(const MocapFrame& frame);
  long outliers() const { return outliers_; }  // samples of either body not believed

  const estimation::VelocityObserver& quad_position() const { return quad_position_; }
  const estimation::VelocityObserver& quad_angles() const { return quad_angles_; }
  const estimation::MotionWindow& quad_motion() const { return quad_motion_; }
  // Both quad observers valid: what arming needs.
  bool quad_tracked() const { return quad_position_.valid() && quad_angles_.valid(); }
  // A position to fly on at t: not older than mocap_stale. The velocity may be unknown for a
  // frame after a gap resets the observer; the position is what must be fresh.
  bool quad_fresh(double t) const;
  // The observers' state carried forward from the last capture to t (mocap arrives late, and a
  // plan must start from where the quad is now), never further than mocap_stale.
  model::State quad_state(double t) const;

  const estimation::VelocityObserver& hoop_position() const { return hoop_position_; }
  const estimation::MotionWindow& hoop_motion() const { return hoop_motion_; }
  const Eigen::Vector3d& hoop_normal() const { return hoop_normal_; }  // world frame
  // A hoop sample within mocap_stale of t: the hoop is seen (arming).
  bool hoop_seen(double t) const;
  // The hoop's observer and fit valid and its last sample within max_gap of t: enough to plan
  // on (a reset or stale observer knows no velocity).
  bool hoop_fresh(double t) const;

 private:
  bool believe(estimation::OutlierGate& gate, estimation::VelocityObserver& observer, double t,
               const Eigen::Vector3d& p, const Eigen::Vector3d& predicted);

  MocapEstimatorSettings settings_;
  estimation::VelocityObserver quad_position_, quad_angles_, hoop_position_;
  estimation::OutlierGate quad_gate_, hoop_gate_;
  estimation::MotionWindow quad_motion_, hoop_motion_;
  Eigen::Vector3d hoop_normal_ = Eigen::Vector3d::UnitX();
  long outliers_ = 0;
};

}  // namespace hoop::flight
