#pragma once
// The link to the vehicle (docs/design.md "The loop"): the simulated world's radio in-process
// (sim://), or CRTP over a Crazyradio, UDP or SocketCAN (io/link/crtp_link.hpp). A link is
// used by one thread, the daemon's radio thread.

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/firmware/external_pose.hpp"
#include "core/firmware/legacy_setpoint.hpp"
#include "core/firmware/release.hpp"
#include "core/flight/vehicle_health.hpp"

namespace hoop::io {

// What the link learnt of the vehicle's firmware release at connect (the platform service's
// firmware version; docs/protocols/crtp.md "Firmware version").
enum class FirmwareQuery : std::uint8_t {
  kNotAsked,  // this link has no firmware to ask (sim://, test fakes): nothing to check
  kPending,   // asked (or about to be), no answer yet
  kNoAnswer,  // no answer after every attempt
  kAnswered,  // `version` holds the answer; `release` is set when it names one
};
std::string_view firmware_query_name(FirmwareQuery query);

struct FirmwareInfo {
  static constexpr std::size_t kMaxText = 30;
  FirmwareQuery query = FirmwareQuery::kNotAsked;
  std::array<char, kMaxText> text{};  // the version as answered ("2025.02", "dirty", ...)
  std::uint8_t size = 0;
  bool has_release = false;  // the text starts with a release (firmware::parse_release)
  firmware::Release release;
  std::string_view version() const { return {text.data(), size}; }
  std::optional<firmware::Release> known_release() const {
    return has_release ? std::optional(release) : std::nullopt;
  }
  bool operator==(const FirmwareInfo&) const = default;
};
// The answer as the link keeps it: truncated to kMaxText, parsed once.
FirmwareInfo firmware_answered(std::string_view version);

struct LinkStatus {
  bool alive = false;          // the vehicle answered within the link-loss time
  double quality = 0.0;        // share of packets acknowledged, 0..1
  std::uint64_t sent = 0;      // packets sent
  std::uint64_t lost = 0;      // packets known lost (no ack after retries)
  double battery_v = NAN;      // last reported battery voltage; NaN when not known
  std::uint64_t received = 0;  // packets from the vehicle
  std::uint64_t retries = 0;   // radio retransmissions, summed
  double up_per_s = 0.0;       // packets sent per second, lately
  double down_per_s = 0.0;     // packets received per second, lately
  double rssi_dbm = NAN;       // signal strength, when the carrier reports it
  FirmwareInfo firmware;
  std::uint64_t poses = 0;  // external poses sent
  bool operator==(const LinkStatus&) const = default;
};

// What the flight software's arming checks and failsafes know of the vehicle from its link's
// status (core/flight/vehicle_health.hpp): the link, the battery and the release found.
flight::VehicleHealth vehicle_health(const LinkStatus& link);

class VehicleLink {
 public:
  virtual ~VehicleLink() = default;
  // One attitude setpoint at time `t` (daemon seconds).
  virtual void send(double t, const firmware::LegacySetpoint& setpoint) = 0;
  // One external pose (the quad as mocap measured it) for the vehicle's onboard estimator;
  // only the newest not yet sent is kept. Which poses and how often: core/flight/pose_stream.hpp.
  // Pure, like resume_airborne(): a wrapper that forgot to pass it on would starve the
  // estimator silently.
  virtual void send_pose(double t, const firmware::ExternalPose& pose) = 0;
  // Motors off at once: the stop setpoint (and, on hardware, the supervisor's emergency stop).
  virtual void send_stop(double t) = 0;
  // Called by the radio thread about every millisecond: acks, polling, link supervision.
  virtual void service(double t) = 0;
  virtual LinkStatus status(double t) const = 0;
  // The operator's trigger was accepted: a link configured with a trigger parameter sets it on
  // the vehicle (transports.trigger_param; hoopsim serve throws its hoop). Others do nothing.
  virtual void notify_trigger(double /*t*/) {}
  // The vehicle is already flying (a restarted daemon took it over): the next setpoint goes
  // out as it is, without the thrust-0 setpoint that releases the thrust lock after connect,
  // which in the air would drop the vehicle. The firmware's lock is still released from the
  // flight it is in (crtp_commander_rpyt.c re-locks only once no setpoint source is active).
  // Pure: a wrapper that forgot to pass it on (the factory's owning link did, and a restarted
  // daemon led its take-over with that zero in mid-air) does not compile.
  virtual void resume_airborne() = 0;
};

}  // namespace hoop::io
