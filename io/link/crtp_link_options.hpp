#pragma once
// How a CRTP link (io/link/crtp_link.hpp) behaves: supervision times, the battery log block,
// the parameters it sets at connect and on a trigger. Plain values of fixed size, so that the
// link copies them at construction and never allocates afterwards.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/util/result.hpp"
#include "io/wire/crtp_codec.hpp"
#include "io/wire/crtp_param.hpp"

namespace hoop::io {

// One parameter to set by name, its request packet built (and checked) once, when made.
class CrtpParamSetting {
 public:
  CrtpParamSetting() = default;
  // Errors as wire::encode_param_set_by_name (an empty or too long name, a value that does
  // not fit the type).
  static Result<CrtpParamSetting> make(std::string_view group, std::string_view name,
                                       wire::ParamType type, double value);
  // "group.name" (exactly one dot).
  static Result<CrtpParamSetting> make(std::string_view dotted_name, wire::ParamType type,
                                       double value);

  const wire::CrtpPacket& request() const { return request_; }
  std::string_view group() const { return group_.view(); }
  std::string_view name() const { return name_.view(); }
  wire::ParamType type() const { return type_; }
  double value() const { return value_; }
  // Whether a set-by-name reply is this setting's.
  bool answers(const wire::ParamSetReply& reply) const {
    return reply.group.view() == group() && reply.name.view() == name();
  }

 private:
  wire::CrtpPacket request_;
  wire::CrtpText group_;
  wire::CrtpText name_;
  wire::ParamType type_ = wire::ParamType::kUint8;
  double value_ = 0;
};

struct CrtpLinkOptions {
  static constexpr std::size_t kMaxParams = 8;
  static constexpr std::size_t kMaxQualityWindow = 256;

  // Alive while the vehicle answered within this time (an ack on acknowledging pipes, any
  // packet on the others): failsafes.link_loss, through crtp_link_options (link_factory.hpp).
  // NaN until then, and the link refuses it so. The knobs below have no config key: they are
  // the protocol's own.
  double link_loss_s = NAN;
  // The pm.vbat log block's period.
  std::uint16_t battery_log_period_ms = 100;
  std::uint8_t battery_log_block = 1;
  // Set at connect, in this order, each confirmed by the firmware's reply.
  std::array<CrtpParamSetting, kMaxParams> params{};
  std::size_t param_count = 0;
  // Set when the operator's trigger is accepted (VehicleLink::notify_trigger).
  std::optional<CrtpParamSetting> trigger_param;
  // Acknowledging pipes: a null packet (0xFF) when nothing else went out for this long, so
  // that acks and the downlink they carry keep flowing.
  double idle_poll_interval_s = 0.002;
  // Other pipes: a link echo this often, which measures the round trip (quality) and keeps
  // packets coming back when the vehicle has nothing to say.
  double keepalive_interval_s = 0.01;
  // Quality is taken over the last N sends (acknowledging) or echoes (others); at most
  // kMaxQualityWindow.
  std::size_t quality_window = 100;
  // Each connect request (and the trigger's) waits this long for its reply, and is tried
  // this many times; attempts count only while the link is up.
  double reply_timeout_s = 0.1;
  int attempts = 4;
  // A silence at least this long may have been a reboot: when the link comes back, the
  // connect sequence runs again (params, log block).
  double reconnect_after_s = 1.0;
  // Packet rates in stats() are averaged over this window.
  double rate_window_s = 1.0;

  // False when the list is full.
  bool add_param(const CrtpParamSetting& setting) {
    if (param_count == kMaxParams) return false;
    params[param_count++] = setting;
    return true;
  }
};

}  // namespace hoop::io
