// The daemon's CRTP link options (io/link/link_factory.hpp crtp_link_options) against the
// packet-level Crazyflie: the Kalman estimator is selected at connect, before the trigger's
// parameter could matter.

#include <gtest/gtest.h>

#include "io/link/crtp_link.hpp"
#include "io/link/link_factory.hpp"
#include "tests/io/link/emulated_pipe.hpp"

namespace hoop::io {
namespace {

TEST(LinkOptions, TheKalmanEstimatorIsSelectedAtConnect) {
  auto options = crtp_link_options({.link_loss = 0.25, .trigger_param = "hoopsim.throw"});
  ASSERT_TRUE(options) << options.error().message;
  CrazyflieEmulator cf;
  ASSERT_EQ(cf.params().estimator(), 0);  // the firmware's default choice
  testing::EmulatedPipe pipe(cf, {});
  CrtpLink link(pipe, *options);
  for (int ms = 1; ms <= 1000; ++ms) {
    pipe.now = ms * 1e-3;
    link.service(pipe.now);
  }
  EXPECT_EQ(cf.params().estimator(), 2);
  EXPECT_EQ(cf.params().set_count("stabilizer", "estimator"), 1u);
  EXPECT_EQ(cf.vehicle().estimator(), firmware::Estimator::kKalman) << "the firmware switched";
  ASSERT_EQ(link.param_results().size(), 1u);
  EXPECT_EQ(link.param_results()[0].outcome, ParamOutcome::kApplied);
  EXPECT_EQ(link.phase(), CrtpConnectPhase::kReady) << link.diagnostic();
}

// transports.stream_pose false: no pose goes out, so the estimator is left as the vehicle has it.
TEST(LinkOptions, WithoutAPoseStreamTheEstimatorIsLeftAlone) {
  LinkOptions without;
  without.select_kalman = false;
  auto options = crtp_link_options(without);
  ASSERT_TRUE(options) << options.error().message;
  CrazyflieEmulator cf;
  testing::EmulatedPipe pipe(cf, {});
  CrtpLink link(pipe, *options);
  for (int ms = 1; ms <= 1000; ++ms) {
    pipe.now = ms * 1e-3;
    link.service(pipe.now);
  }
  EXPECT_EQ(link.phase(), CrtpConnectPhase::kReady) << link.diagnostic();
  EXPECT_EQ(cf.params().set_count("stabilizer", "estimator"), 0u);
  EXPECT_EQ(cf.vehicle().estimator(), firmware::Estimator::kComplementary);
}

TEST(LinkOptions, ABadTriggerParamIsAnError) {
  EXPECT_FALSE(crtp_link_options({.trigger_param = "nodot"}));
}

}  // namespace
}  // namespace hoop::io
