// The CRTP link logic (io/link/crtp_link.hpp).

#include "io/link/crtp_link.hpp"

#include "core/util/check.hpp"
#include "io/wire/crtp_commander.hpp"
#include "io/wire/crtp_link_bits.hpp"
#include "io/wire/crtp_localization.hpp"
#include "io/wire/crtp_supervisor.hpp"

namespace hoop::io {

namespace {
constexpr int kStopTries = 10;  // acknowledging pipes: unacked stops resent up to this often
constexpr int kStopRepeatsWithoutAcks = 3;  // other pipes: each stop sent this often
constexpr int kMaxDrain = 64;               // receive() packets taken per service()
constexpr int kSupervisorProtocol = 12;
}  // namespace

CrtpLink::CrtpLink(PacketPipe& pipe, const CrtpLinkOptions& options)
    : pipe_(pipe),
      options_(options),
      acknowledging_(pipe.acknowledges()),
      connect_(options_),
      trigger_(options.reply_timeout_s, options.attempts),
      ack_window_(options.quality_window),
      echo_window_(options.quality_window, options.reply_timeout_s) {
  HOOP_CHECK(options.link_loss_s > 0, "link_loss_s = " << options.link_loss_s);
  HOOP_CHECK(options.idle_poll_interval_s > 0,
             "idle_poll_interval_s = " << options.idle_poll_interval_s);
  HOOP_CHECK(options.keepalive_interval_s > 0,
             "keepalive_interval_s = " << options.keepalive_interval_s);
  HOOP_CHECK(options.reply_timeout_s > 0, "reply_timeout_s = " << options.reply_timeout_s);
  HOOP_CHECK(options.attempts >= 1, "attempts = " << options.attempts);
  HOOP_CHECK(options.quality_window >= 1 && options.quality_window <= kQualityWindowMax,
             "quality_window = " << options.quality_window);
  HOOP_CHECK(options.param_count <= CrtpLinkOptions::kMaxParams,
             "param_count = " << options.param_count);
  HOOP_CHECK(options.battery_log_period_ms > 0,
             "battery_log_period_ms = " << options.battery_log_period_ms);
  HOOP_CHECK(options.rate_window_s > 0, "rate_window_s = " << options.rate_window_s);
}

void CrtpLink::send(double /*t*/, const firmware::LegacySetpoint& setpoint) {
  pending_setpoint_ = setpoint;  // replaces an older one not yet sent
}

void CrtpLink::send_pose(double /*t*/, const firmware::ExternalPose& pose) {
  pending_pose_ = pose;  // replaces an older one not yet sent
}

void CrtpLink::send_stop(double /*t*/) {
  pending_stop_ = true;
  stop_tries_left_ = kStopTries;
  pending_setpoint_.reset();
  thrust_zero_first_ = true;  // whatever follows a stop starts with the thrust lock released
}

void CrtpLink::notify_trigger(double /*t*/) {
  if (!options_.trigger_param) return;
  trigger_.start(options_.trigger_param->request());
  trigger_result_ = CrtpParamResult{};
}

PipeSend CrtpLink::transmit(const wire::CrtpPacket& packet, double t) {
  PipeSend r = pipe_.send(packet);
  last_send_t_ = t;
  if (!r.sent) {
    ++counts_.send_failures;
    ++counts_.lost;
    counts_.carrier_error = r.error;
    if (acknowledging_) ack_window_.record(false);
    return r;
  }
  counts_.carrier_error = {};
  ++counts_.packets_up;
  counts_.retries += static_cast<std::uint64_t>(r.retries > 0 ? r.retries : 0);
  if (!std::isnan(r.rssi_dbm)) rssi_dbm_ = r.rssi_dbm;
  if (acknowledging_) {
    ack_window_.record(r.acked);
    if (r.acked) {
      ++counts_.acks;
      evidence(t);
    } else {
      ++counts_.lost;
    }
  }
  return r;
}

void CrtpLink::evidence(double t) {
  // The vehicle answered after a silence long enough for a reboot: run the sequence again.
  if (std::isfinite(last_evidence_t_) && t - last_evidence_t_ >= options_.reconnect_after_s) {
    reconnect_ = true;
  }
  last_evidence_t_ = t;
}

bool CrtpLink::alive(double t) const {
  return t - last_evidence_t_ <= options_.link_loss_s;
}

void CrtpLink::receive(const wire::CrtpPacket& packet, double t) {
  ++counts_.packets_down;
  if (!acknowledging_) evidence(t);
  auto decoded = wire::decode_downlink(packet);
  if (!decoded) {
    ++counts_.decode_errors;
    return;
  }
  const wire::Downlink& d = *decoded;
  if (const auto* echo = std::get_if<wire::LinkEcho>(&d)) {
    if (echo->payload.size >= 2) {
      const auto seq =
          static_cast<std::uint16_t>(echo->payload.bytes[0] | echo->payload.bytes[1] << 8);
      echo_window_.answered(seq, t);
    }
    return;
  }
  if (const auto* r = std::get_if<wire::ParamSetReply>(&d)) {
    if (trigger_.active() && options_.trigger_param && options_.trigger_param->answers(*r)) {
      trigger_result_ = r->error == wire::crtp_errno::kOk
                            ? CrtpParamResult{ParamOutcome::kApplied, 0}
                            : CrtpParamResult{ParamOutcome::kRefused, r->error};
      trigger_.finish();
    }
  }
  if (const auto volts = connect_.on_downlink(d)) battery_v_ = *volts;
}

CrtpLink::Awaited CrtpLink::send_awaited(const wire::CrtpPacket& packet, double t) {
  const bool was_alive = alive(t);
  Awaited a{transmit(packet, t), false, false};
  a.delivered = a.send.sent && (!acknowledging_ || a.send.acked);
  a.counted = acknowledging_ ? a.send.acked : (a.send.sent && was_alive);
  return a;
}

void CrtpLink::send_stops(double t) {
  const int version = connect_.protocol_version();
  bool all_acked = true;
  const auto one = [&](const wire::CrtpPacket& p) {
    PipeSend r = transmit(p, t);
    all_acked = all_acked && r.acked;
    if (r.reply) receive(*r.reply, t);
  };
  one(wire::encode_stop_setpoint());
  if (version < 0 || version >= kSupervisorProtocol) one(wire::encode_supervisor_emergency_stop());
  if (version < kSupervisorProtocol) one(wire::encode_localization_emergency_stop());
  ++counts_.stops;
  --stop_tries_left_;
  const int sent_times = kStopTries - stop_tries_left_;
  if (acknowledging_ ? (all_acked || stop_tries_left_ <= 0)
                     : sent_times >= kStopRepeatsWithoutAcks) {
    pending_stop_ = false;
  }
}

void CrtpLink::update_rates(double t) {
  if (std::isnan(rate_mark_t_)) {
    rate_mark_t_ = t;
    rate_mark_ = counts_;
    return;
  }
  const double dt = t - rate_mark_t_;
  if (dt < options_.rate_window_s) return;
  const auto rate = [dt](std::uint64_t now, std::uint64_t then) {
    return static_cast<double>(now - then) / dt;
  };
  up_per_s_ = rate(counts_.packets_up, rate_mark_.packets_up);
  down_per_s_ = rate(counts_.packets_down, rate_mark_.packets_down);
  acks_per_s_ = rate(counts_.acks, rate_mark_.acks);
  rate_mark_t_ = t;
  rate_mark_ = counts_;
}

void CrtpLink::service(double t) {
  update_rates(t);
  for (int i = 0; i < kMaxDrain; ++i) {
    auto p = pipe_.receive();
    if (!p) break;
    receive(*p, t);
  }
  if (!acknowledging_) counts_.lost += echo_window_.expire(t);
  if (reconnect_) {
    reconnect_ = false;
    connect_.restart();
  }

  // At most one send from here on (a stop's two or three excepted), most urgent first.
  if (pending_stop_) {
    send_stops(t);
    return;
  }
  if (pending_setpoint_) {
    firmware::LegacySetpoint s{};  // thrust 0 first: releases the firmware's thrust lock
    if (thrust_zero_first_) {
      thrust_zero_first_ = false;
    } else {
      s = *pending_setpoint_;
      pending_setpoint_.reset();
    }
    PipeSend r = transmit(wire::encode_legacy_setpoint(s), t);
    ++counts_.setpoints;
    if (r.reply) receive(*r.reply, t);
    return;
  }
  if (pending_pose_) {
    const firmware::ExternalPose& e = *pending_pose_;
    const auto f = [](double v) { return static_cast<float>(v); };
    const wire::CrtpPacket packet =
        e.has_attitude
            ? wire::encode_external_pose({f(e.position.x()), f(e.position.y()), f(e.position.z()),
                                          f(e.attitude.x()), f(e.attitude.y()), f(e.attitude.z()),
                                          f(e.attitude.w())})
            : wire::encode_external_position(
                  {f(e.position.x()), f(e.position.y()), f(e.position.z())});
    pending_pose_.reset();
    PipeSend r = transmit(packet, t);
    ++counts_.poses;
    if (r.reply) receive(*r.reply, t);
    return;
  }
  if (trigger_.given_up(t)) {
    trigger_.finish();
    trigger_result_ = CrtpParamResult{ParamOutcome::kNoAnswer, 0};
  }
  // A request is booked as sent before its ack's payload is handled: that payload may be the
  // answer, which moves the sequence on to its next request.
  if (trigger_.due(t)) {
    const Awaited a = send_awaited(trigger_.packet(), t);
    trigger_.sent(t, a.delivered, a.counted);
    if (a.send.reply) receive(*a.send.reply, t);
    return;
  }
  if (const wire::CrtpPacket* request = connect_.due(t)) {
    const Awaited a = send_awaited(*request, t);
    connect_.sent(t, a.delivered, a.counted);
    if (a.send.reply) receive(*a.send.reply, t);
    return;
  }
  if (acknowledging_) {
    if (t - last_send_t_ >= options_.idle_poll_interval_s) {
      PipeSend r = transmit(wire::idle_poll_packet(), t);
      ++counts_.polls;
      if (r.reply) receive(*r.reply, t);
    }
  } else if (t - last_poll_t_ >= options_.keepalive_interval_s) {
    last_poll_t_ = t;
    const std::uint16_t seq = echo_window_.send(t, counts_.lost);
    PipeSend r = transmit(wire::encode_link_echo(seq), t);
    ++counts_.polls;
    if (r.reply) receive(*r.reply, t);
  }
}

LinkStatus CrtpLink::status(double t) const {
  LinkStatus s;
  s.alive = alive(t);
  s.quality = acknowledging_ ? ack_window_.share() : echo_window_.share();
  s.sent = counts_.packets_up;
  s.lost = counts_.lost;
  s.battery_v = battery_v_;
  s.received = counts_.packets_down;
  s.retries = counts_.retries;
  s.up_per_s = up_per_s_;
  s.down_per_s = down_per_s_;
  s.rssi_dbm = rssi_dbm_;
  s.firmware = connect_.firmware();
  s.poses = counts_.poses;
  return s;
}

CrtpLinkStats CrtpLink::stats() const {
  CrtpLinkStats s = counts_;
  s.up_per_s = up_per_s_;
  s.down_per_s = down_per_s_;
  s.acks_per_s = acks_per_s_;
  s.protocol_version = connect_.protocol_version();
  s.phase = connect_.phase();
  s.battery_logged = connect_.battery_logged();
  s.log_start_v1 = connect_.log_start_v1();
  s.firmware = connect_.firmware();
  s.diagnostic = connect_.diagnostic();
  return s;
}

}  // namespace hoop::io
