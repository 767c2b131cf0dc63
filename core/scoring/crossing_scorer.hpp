#pragma once
// Scores a pass like the paper's Fig. 9: the quad (a sphere of the scenario's radius, as a
// first version of its body) against the ring (the circle of the hoop's radius, thickened by
// the tube radius). Contact is checked at every physics step (1 kHz: under 3 mm of travel at
// these speeds, against a contact distance of several centimetres), not at one sample; the
// crossing is the first change of side of the hoop's plane, interpolated between steps.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hoop::scoring {

enum class Outcome { kClean, kClippedThrough, kClippedMiss, kMiss };
const char* to_string(Outcome outcome);

enum class MissReason { kNone, kOutsideTheRing, kNeverReachedThePlane };
const char* to_string(MissReason reason);

struct Score {
  Outcome outcome = Outcome::kMiss;
  MissReason reason = MissReason::kNeverReachedThePlane;
  bool crossed = false;
  double time = 0.0;                                // of the crossing (s)
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // in the hoop's plane: (across, up), m
  double error = 0.0;                               // distance from the centre in the plane (m)
  bool contact = false;
  double min_clearance = 1e9;  // smallest rim distance minus contact distance
};

class CrossingScorer {
 public:
  CrossingScorer(double hoop_radius, double tube_radius, double quad_radius);

  // One physics step: the quad's centre, the hoop's centre and unit normal at time t.
  void update(double t, const Eigen::Vector3d& quad, const Eigen::Vector3d& hoop_centre,
              const Eigen::Vector3d& hoop_normal);
  // The score so far; final once the trial is over.
  Score score() const;
  bool crossed() const { return score_.crossed; }

  // Distance from p to the ring's centre line.
  static double rim_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre,
                             const Eigen::Vector3d& normal, double radius);

 private:
  double hoop_radius_, contact_distance_;
  bool has_last_ = false;
  double last_t_ = 0.0, last_side_ = 0.0;
  Eigen::Vector3d last_offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_normal_ = Eigen::Vector3d::UnitX();
  Score score_;
};

}  // namespace hoop::scoring
