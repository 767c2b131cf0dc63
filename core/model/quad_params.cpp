#include "core/model/quad_params.hpp"

#include <cmath>
#include <sstream>

namespace hoop::model {

namespace {

// Each 3-vector's components, as messages name them.
constexpr const char* kAxes[] = {"x", "y", "z"};

template <class Ok>
void require(std::vector<ParamProblem>& problems, const char* field, const Eigen::Vector3d& v,
             const char* what, Ok ok) {
  for (int i = 0; i < 3; ++i) {
    if (!ok(v[i])) {
      std::ostringstream out;
      out << field << "." << kAxes[i] << " must be " << what << ", is " << v[i];
      problems.push_back({field, out.str()});
    }
  }
}

template <class Ok>
void require(std::vector<ParamProblem>& problems, const char* field, double value, const char* what,
             Ok ok) {
  if (!ok(value)) {
    std::ostringstream out;
    out << field << " must be " << what << ", is " << value;
    problems.push_back({field, out.str()});
  }
}

bool positive(double x) {
  return std::isfinite(x) && x > 0.0;
}
bool non_negative(double x) {
  return std::isfinite(x) && x >= 0.0;
}

}  // namespace

std::vector<ParamProblem> validate(const QuadParams& p) {
  std::vector<ParamProblem> problems;
  const char* kPositive = "a positive finite number";
  require(problems, "mass", p.mass, kPositive, positive);
  require(problems, "gravity", p.gravity, kPositive, positive);
  require(problems, "thrust_max", p.thrust_max, kPositive, positive);
  require(problems, "inertia", p.inertia, kPositive, positive);
  require(problems, "torque_max", p.torque_max, kPositive, positive);
  require(problems, "drag", p.drag, "a non-negative finite number", non_negative);
  if (!problems.empty()) return problems;  // the checks below assume sane values

  require(problems, "thrust_min", p.thrust_min, "a non-negative finite number", non_negative);
  if (!problems.empty()) return problems;
  if (p.thrust_min >= p.hover_thrust()) {
    std::ostringstream out;
    out << "thrust_min " << p.thrust_min
        << " N must be below the hover thrust m g = " << p.hover_thrust() << " N";
    problems.push_back({"thrust_min", out.str()});
  }
  if (p.thrust_max <= p.hover_thrust()) {
    std::ostringstream out;
    out << "thrust_max " << p.thrust_max
        << " N cannot hold the hover thrust m g = " << p.hover_thrust() << " N";
    problems.push_back({"thrust_max", out.str()});
  }
  // The triangle inequality of a rigid body's principal moments.
  const Eigen::Vector3d& j = p.inertia;
  if (j[0] + j[1] < j[2] || j[1] + j[2] < j[0] || j[0] + j[2] < j[1]) {
    std::ostringstream out;
    out << "inertia [" << j[0] << ", " << j[1] << ", " << j[2]
        << "] violates the triangle inequality of principal moments";
    problems.push_back({"inertia", out.str()});
  }
  return problems;
}

}  // namespace hoop::model
