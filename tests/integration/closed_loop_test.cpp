// The tracking loop flying the simulated Crazyflie through the legacy setpoint: the signs of
// the controller, the setpoint mapping and the firmware model must agree end to end.

#include <gtest/gtest.h>

#include "core/control/position_controller.hpp"
#include "core/firmware/thrust_map.hpp"
#include "core/sim/crazyflie_plant.hpp"
#include "io/wire/crtp_commander.hpp"
#include "tests/shipped_settings.hpp"

namespace hoop::sim {
namespace {

using Eigen::Vector3d;

struct Loop {
  model::QuadParams body = hoop::testing::shipped_vehicle();
  RotorParams rotors = hoop::testing::shipped_rotors();
  CrazyfliePlant plant{body, rotors};
  // The current firmware's linear power path (0.120 N per motor at full scale).
  firmware::ThrustMap map{firmware::PowerPath::kLinear120, {}};
  control::PositionController controller{hoop::testing::shipped_gains(), map.collective_max()};

  void hold(const Vector3d& target, double yaw, double seconds) {
    const control::Reference r = control::hover_reference(target, yaw, body.hover_thrust());
    const double end = plant.time() + seconds;
    while (plant.time() < end - 1e-9) {
      control::Measurement m;
      m.position = plant.position();
      m.velocity = plant.velocity();
      m.euler = plant.euler();
      const control::AttitudeCommand c = controller.update(m, r, 0.01);
      plant.receive(io::wire::to_legacy(c, map));
      plant.advance_to(plant.time() + 0.01);
    }
  }
};

TEST(ClosedLoop, HoldsAPointAndMovesToAnother) {
  Loop loop;
  loop.plant.reset({0, 0, 2});
  loop.plant.receive(firmware::LegacySetpoint{});  // unlock the thrust
  loop.hold({0, 0, 2}, 0.0, 3.0);
  EXPECT_LT((loop.plant.position() - Vector3d(0, 0, 2)).norm(), 0.05);

  loop.hold({1.0, 0.5, 2.3}, 0.0, 5.0);
  EXPECT_LT((loop.plant.position() - Vector3d(1.0, 0.5, 2.3)).norm(), 0.05)
      << loop.plant.position().transpose();
  EXPECT_LT(loop.plant.velocity().norm(), 0.05);
}

TEST(ClosedLoop, HoldsAPointFacingAnotherYaw) {
  Loop loop;
  loop.plant.reset({0, 0, 2});
  loop.plant.receive(firmware::LegacySetpoint{});
  loop.hold({-0.5, 0.5, 1.8}, 1.2, 6.0);
  EXPECT_LT((loop.plant.position() - Vector3d(-0.5, 0.5, 1.8)).norm(), 0.05);
  EXPECT_NEAR(loop.plant.euler()[2], 1.2, 0.05);
}

}  // namespace
}  // namespace hoop::sim
