#include "io/link/link_factory.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <variant>

#include "io/link/can_pipe.hpp"
#include "io/link/crazyradio_pipe.hpp"
#include "io/link/crtp_link.hpp"
#include "io/link/udp_pipe.hpp"

namespace hoop::io {

namespace {

constexpr double kKalmanEstimator = 2;  // stabilizer.estimator: 1 complementary, 2 Kalman

// The CRTP link over the pipe it owns (CrtpLink only borrows one).
class OwningCrtpLink final : public VehicleLink {
 public:
  OwningCrtpLink(std::unique_ptr<PacketPipe> pipe, const CrtpLinkOptions& options)
      : pipe_(std::move(pipe)), link_(*pipe_, options) {}
  void send(double t, const firmware::LegacySetpoint& setpoint) override {
    link_.send(t, setpoint);
  }
  void send_stop(double t) override { link_.send_stop(t); }
  void send_pose(double t, const firmware::ExternalPose& pose) override {
    link_.send_pose(t, pose);
  }
  void service(double t) override { link_.service(t); }
  LinkStatus status(double t) const override { return link_.status(t); }
  void notify_trigger(double t) override { link_.notify_trigger(t); }
  void resume_airborne() override { link_.resume_airborne(); }

 private:
  std::unique_ptr<PacketPipe> pipe_;  // declared first: the link's reference stays valid
  CrtpLink link_;
};

Result<std::unique_ptr<PacketPipe>> open_pipe(const uri::LinkEndpoint& endpoint) {
  if (const auto* radio = std::get_if<uri::RadioEndpoint>(&endpoint))
    return open_radio_pipe(*radio);
  if (const auto* udp = std::get_if<uri::UdpEndpoint>(&endpoint)) return open_udp_pipe(*udp);
  if (const auto* can = std::get_if<uri::CanEndpoint>(&endpoint)) return open_can_pipe(*can);
  return Error{"sim:// is the daemon's in-process world, not a link io opens"};
}

}  // namespace

Result<CrtpLinkOptions> crtp_link_options(const LinkOptions& options) {
  if (!(std::isfinite(options.link_loss) && options.link_loss > 0.0)) {
    return Error{"link_loss: expected a positive number of seconds, found " +
                 std::to_string(options.link_loss) + " (config::link_options fills it)"};
  }
  CrtpLinkOptions o;
  o.link_loss_s = options.link_loss;
  // The onboard Kalman filter (2) fuses the streamed external pose; the default complementary
  // filter (1) would ignore it (docs/protocols/crtp.md "External pose").
  if (options.select_kalman) {
    auto kalman =
        CrtpParamSetting::make("stabilizer.estimator", wire::ParamType::kUint8, kKalmanEstimator);
    if (!kalman) return Error{"stabilizer.estimator: " + kalman.error().message};
    o.add_param(*kalman);
  }
  if (!options.trigger_param.empty()) {
    auto trigger = CrtpParamSetting::make(options.trigger_param, wire::ParamType::kUint8, 1.0);
    if (!trigger) return Error{"trigger_param: " + trigger.error().message};
    o.trigger_param = *trigger;
  }
  return o;
}

Result<std::unique_ptr<VehicleLink>> open_link(const uri::LinkEndpoint& endpoint,
                                               const LinkOptions& options) {
  auto o = crtp_link_options(options);
  if (!o) return o.error();
  auto pipe = open_pipe(endpoint);
  if (!pipe) return pipe.error();
  return std::unique_ptr<VehicleLink>(
      std::make_unique<OwningCrtpLink>(std::move(pipe).value(), *o));
}

}  // namespace hoop::io
