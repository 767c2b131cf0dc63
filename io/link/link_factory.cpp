#include "io/link/link_factory.hpp"

#include <string>
#include <utility>
#include <variant>

#include "io/link/can_pipe.hpp"
#include "io/link/crazyradio_pipe.hpp"
#include "io/link/crtp_link.hpp"
#include "io/link/udp_pipe.hpp"

namespace hoop::io {

namespace {

// The CRTP link over the pipe it owns (CrtpLink only borrows one).
class OwningCrtpLink final : public RadioLink {
 public:
  OwningCrtpLink(std::unique_ptr<PacketPipe> pipe, const CrtpLinkOptions& options)
      : pipe_(std::move(pipe)), link_(*pipe_, options) {}
  void send(double t, const control::LegacySetpoint& setpoint) override { link_.send(t, setpoint); }
  void send_stop(double t) override { link_.send_stop(t); }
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

Result<std::unique_ptr<RadioLink>> open_link(const uri::LinkEndpoint& endpoint,
                                             const LinkOptions& options) {
  CrtpLinkOptions o;
  o.link_loss_s = options.link_loss;
  if (!options.trigger_param.empty()) {
    auto trigger = CrtpParamSetting::make(options.trigger_param, wire::ParamType::kUint8, 1.0);
    if (!trigger) return Error{"trigger_param: " + trigger.error().message};
    o.trigger_param = *trigger;
  }
  auto pipe = open_pipe(endpoint);
  if (!pipe) return pipe.error();
  return std::unique_ptr<RadioLink>(std::make_unique<OwningCrtpLink>(std::move(pipe).value(), o));
}

}  // namespace hoop::io
