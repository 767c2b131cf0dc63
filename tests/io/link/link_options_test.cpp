// The daemon's CRTP link options (io/link/link_factory.hpp crtp_link_options) against the
// packet-level Crazyflie: the Kalman estimator is selected at connect, before the trigger's
// parameter could matter.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/link/crtp_link.hpp"
#include "io/link/link_factory.hpp"
#include "tests/io/link/emulated_pipe.hpp"

namespace hoop::io {
namespace {

TEST(LinkOptions, TheKalmanEstimatorIsSelectedAtConnect) {
  auto options = crtp_link_options(
      {.link_loss = 0.25, .trigger_param = "hoopsim.throw", .select_kalman = true});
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
  without.link_loss = 0.25;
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
  const auto options = crtp_link_options({.link_loss = 0.25, .trigger_param = "nodot"});
  ASSERT_FALSE(options);
  EXPECT_NE(options.error().message.find("trigger_param"), std::string::npos)
      << options.error().message;
}

// The options have no default of their own (core/uri/transport_options.hpp): a link loss the
// config did not fill is refused, naming it, rather than flown on.
TEST(LinkOptions, ALinkLossLeftUnsetIsAnError) {
  for (const double loss : {std::nan(""), 0.0, -1.0}) {
    const auto options = crtp_link_options({.link_loss = loss, .trigger_param = ""});
    ASSERT_FALSE(options) << loss;
    EXPECT_NE(options.error().message.find("found " + std::to_string(loss)), std::string::npos)
        << options.error().message;
  }
}

}  // namespace
}  // namespace hoop::io
