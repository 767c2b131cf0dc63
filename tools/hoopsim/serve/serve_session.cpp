// One hoopsim serve run's world and vehicle, a tick at a time (serve_session.hpp).

#include "tools/hoopsim/serve/serve_session.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "io/dds/ros_conversions.hpp"
#include "io/monotonic_clock.hpp"
#include "io/wire/crtp_link_bits.hpp"
#include "io/wire/crtp_param.hpp"

namespace hoop::tools {

namespace {

constexpr int kMaxPacketsPerTick = 64;  // a flood must not hold the world

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", t);
  return text;
}

// The emulator reports the release the world's vehicle runs (the scenario's vehicle section);
// `version` need only outlive the emulator's construction, which copies it.
io::CrazyflieEmulatorOptions emulator_options(std::string_view version) {
  io::CrazyflieEmulatorOptions o;
  o.firmware_version = version;
  o.boot_time = 0.0;  // the vehicle boots with the world
  return o;
}

// The streams the world's radio model describes (SimWorld::send, send_pose): sent without
// retry, so a lost one is gone. Everything else a host retries until it is acked.
bool may_be_lost(const io::wire::CrtpPacket& p) {
  using io::wire::CrtpPort;
  const auto port = static_cast<CrtpPort>(p.port());
  return !io::wire::is_null_header(p.header) &&
         (port == CrtpPort::kCommander || port == CrtpPort::kGenericSetpoint ||
          port == CrtpPort::kLocalization);
}

}  // namespace

ServeSession::ServeSession(const sim::Scenario& scenario, const ServeWorldSettings& settings,
                           NatnetServer& natnet, io::UdpCrtpServer& crtp, Log log,
                           DdsPosePublisher* dds_poses, TruthLog* truth)
    : settings_(settings),
      natnet_(natnet),
      crtp_(crtp),
      log_(std::move(log)),
      dds_poses_(dds_poses),
      truth_(truth),
      world_(scenario, settings.vehicle, settings.rotors, sim::trial_rng(settings.seed, 0)),
      emulator_(emulator_options(firmware::to_string(world_.draw().vehicle.release)),
                &world_.vehicle_firmware()),
      throws_(scenario.quad.start, settings.throw_delay_s, settings.throw_after_s),
      datagram_(io::wire::kNatnetMaxDatagram) {
  // Not among the emulator's defaults: only this simulated Crazyflie throws hoops.
  emulator_.params().add(kThrowParamGroup, kThrowParamName, io::wire::ParamType::kUint8, 0);
}

void ServeSession::tick(double t) {
  drain_crtp(t);
  deliver_crtp(t);
  replies_.clear();
  emulator_.poll(t, replies_);
  for (const auto& p : replies_.packets()) crtp_.send_to_peer(p);

  natnet_.service(t);
  world_.advance(
      t, [&](const flight::MocapFrame& frame) { send_frame(frame); },
      [&] {
        if (const auto timer = throws_.observe(t, world_.plant().position())) {
          log_("throw at t=" + seconds(timer->release_time) + " s trigger=timer");
          world_.throw_hoop_at(timer->release_time);
        }
        if (!announced_hover_ && throws_.hovering_since()) {
          announced_hover_ = true;
          log_("hovering at start t=" + seconds(*throws_.hovering_since()) + " s");
        }
      });
  report_result(t);
  if (truth_) {
    truth_->record(
        {t, &world_.plant(), emulator_.setpoint_in_effect(t).thrust, emulator_.locked()});
  }
}

void ServeSession::signal_throw(double t) {
  trigger(ThrowTrigger::kSignal, t);
}

void ServeSession::drain_crtp(double t) {
  for (int i = 0; i < kMaxPacketsPerTick; ++i) {
    const auto packet = crtp_.receive(std::chrono::milliseconds(0));
    if (!packet) break;
    if (!had_peer_) {
      had_peer_ = true;
      log_("crtp peer connected");
    }
    if (may_be_lost(*packet) && world_.radio_loses()) continue;
    uplink_.push_back({t + world_.radio_latency(), *packet});
  }
}

void ServeSession::deliver_crtp(double t) {
  while (!uplink_.empty() && uplink_.front().at <= t + 1e-12) {
    const io::wire::CrtpPacket packet = uplink_.front().packet;
    uplink_.pop_front();
    replies_.clear();
    emulator_.handle(packet, t, replies_);
    for (const auto& p : replies_.packets()) crtp_.send_to_peer(p);
    const std::uint32_t sets = emulator_.params().set_count(kThrowParamGroup, kThrowParamName);
    if (sets != throw_sets_) {
      throw_sets_ = sets;
      if (emulator_.param(kThrowParamGroup, kThrowParamName).value_or(0) == 1) {
        trigger(ThrowTrigger::kParam, t);
      }
    }
  }
}

void ServeSession::trigger(ThrowTrigger trigger, double t) {
  const ThrowDecision d = throws_.request(trigger, t);
  if (!d.accepted) {
    log_(std::string("throw ignored trigger=") + to_string(trigger) +
         ": the hoop is thrown once per run (at t=" + seconds(d.release_time) + " s)");
    return;
  }
  log_("throw at t=" + seconds(d.release_time) + " s trigger=" + to_string(trigger));
  world_.throw_hoop_at(d.release_time);
}

void ServeSession::send_frame(const flight::MocapFrame& frame) {
  FrameStamps stamps;
  stamps.frame_number = ++frame_number_;
  stamps.capture_ns =
      settings_.epoch_ns + static_cast<std::int64_t>(std::llround(frame.capture_time * 1e9));
  stamps.transmit_ns = io::monotonic_ns();
  stamps.timestamp_s = frame.capture_time;
  const auto content = frame_content(frame, settings_.bodies, stamps, frame_bodies_);
  const auto n = io::wire::encode_frame(content, kServeNatnetVersion, datagram_);
  if (n) natnet_.send_frame({datagram_.data(), *n});
  if (dds_poses_) {
    dds_poses_->publish(frame,
                        io::wall_ns_of(io::TimeBase{settings_.epoch_ns}, frame.capture_time));
  }
}

void ServeSession::report_result(double t) {
  if (result_t_ || !world_.hoop() || t <= world_.hoop_down()) return;
  result_t_ = t;
  const sim::Score s = world_.scorer().score();
  char text[160];
  std::snprintf(text, sizeof text, "result outcome=%s error=%.4f crossed=%d contact=%d",
                sim::to_string(s.outcome), s.error, s.crossed ? 1 : 0, s.contact ? 1 : 0);
  log_(text);
}

}  // namespace hoop::tools
