#pragma once
// How much more (or less) thrust the vehicle needs than its nominal map says: learned while it
// holds a hover, as the vertical thrust the loop sends to hold height (its integrator and
// everything) over the nominal m g, through a first-order filter, and bounded. The pipeline
// multiplies every thrust it sends by the scale and feeds the scaled thrust back in, so the
// scale converges to the true ratio while the loop's own correction unwinds to nothing; frozen
// (no update) during a trial, so the planner's nominal thrust maps to the true vehicle
// throughout the dash. A vehicle 10 % heavier or 15 % weaker than the config is such a ratio.

namespace hoop::estimation {

class ThrustScale {
 public:
  // Throws std::invalid_argument for a time constant that is not positive, or bounds that do
  // not contain 1.
  ThrustScale(double time_constant, double lowest, double highest);

  // dt (s) of holding height with `sent_vertical` N of vertical thrust sent (after the scale)
  // against a nominal hover of `hover` N. Ignored when not finite or not positive.
  void update(double dt, double sent_vertical, double hover);
  void reset() { scale_ = 1.0; }

  double scale() const { return scale_; }

 private:
  double tau_;
  double lowest_, highest_;
  double scale_ = 1.0;
};

}  // namespace hoop::estimation
