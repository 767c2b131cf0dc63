#pragma once
// A Crazyflie at the packet level: what its firmware answers and does for each CRTP packet,
// for the tests of every carrier and for `hoopsim serve` (a simulated Crazyflie on a UDP port).
// Behaviour follows bitcraze/crazyflie-firmware (docs/protocols/crtp.md). What the packets
// do to the vehicle is the firmware model's (core/firmware/crazyflie_firmware.hpp): setpoints,
// stops, emergency stops and their watchdog, arming and crash recovery go to its commander
// (core/firmware/commander.hpp), external poses to its estimator. The emulator is that
// firmware's CRTP face: the ports and their replies,
//   - the supervisor port only when the protocol version is 12 or more; the localization
//     port's emergency stop (type 3) and its watchdog (type 4) on every version;
//   - arm/disarm and crash recovery (supervisor.c), parameters by name (param_logic.c), log
//     TOC, blocks and data (log.c), the protocol and firmware version (platformservice.c),
//     the link echo and source (crtpservice.c), external position and pose
//     (crtp_localization_service.c).
// Safelink is the radio's business (the Crazyflie's nRF51): handle() echoes the FF 05 01
// handshake so that a Crazyradio fake can run it; null packets get no reply.
// It drives the firmware of a simulated vehicle (`hoopsim serve`: the world's plant), or a
// firmware of its own that no vehicle steps (the carriers' tests).
// No allocation after construction; one thread.

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "core/firmware/crazyflie_firmware.hpp"
#include "core/firmware/legacy_setpoint.hpp"
#include "io/emulation/emulated_log.hpp"
#include "io/emulation/emulated_params.hpp"
#include "io/wire/crtp_codec.hpp"
#include "io/wire/crtp_localization.hpp"
#include "io/wire/crtp_packet.hpp"

namespace hoop::io {

// Reply packets, appended by handle() and poll(); fixed capacity: what does not fit is
// dropped and counted (as the firmware's full TX queue drops).
class EmulatorReplies {
 public:
  static constexpr std::size_t kCapacity = 16;
  bool push(const wire::CrtpPacket& packet) {
    if (size_ == kCapacity) {
      ++dropped_;
      return false;
    }
    packets_[size_++] = packet;
    return true;
  }
  std::span<const wire::CrtpPacket> packets() const { return {packets_.data(), size_}; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }
  std::size_t dropped() const { return dropped_; }

 private:
  std::array<wire::CrtpPacket, kCapacity> packets_{};
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

struct CrazyflieEmulatorOptions {
  // The CRTP protocol version it reports (12 has the supervisor port; e.g. 4 for older
  // firmware). Negative: firmware from before versioning, which does not answer the query.
  int protocol_version = 12;
  float battery_v = 4.0f;
  // Brushless platforms must be armed (supervisor 0x01) before the motors run; brushed ones
  // arm themselves.
  bool requires_arming = false;
  double boot_time = 0.0;  // daemon seconds at which it started: log timestamps count from it
  // The firmware version the platform service reports (at most 29 characters). Its release
  // (firmware::parse_release) decides the log start v2: refused with ENOEXEC before 2024.10,
  // as log.c of those releases does; a version that names no release (a development build)
  // behaves as the newest.
  std::string_view firmware_version = kDefaultFirmwareVersion;
  static constexpr std::string_view kDefaultFirmwareVersion = firmware::kModelledReleaseName;
};

using firmware::CommanderWatchdog;

class CrazyflieEmulator {
 public:
  using Replies = EmulatorReplies;
  // `vehicle`: the firmware of the simulated vehicle it speaks for, which must outlive the
  // emulator; none: a firmware of its own (the options' arming and battery).
  explicit CrazyflieEmulator(const CrazyflieEmulatorOptions& options = {},
                             firmware::CrazyflieFirmware* vehicle = nullptr);

  // One uplink packet at daemon time `t` (non-decreasing); replies are appended to `out`.
  void handle(const wire::CrtpPacket& in, double t, Replies& out);
  // Time passes: the watchdogs, and the data of started log blocks that are due.
  void poll(double t, Replies& out);

  // The battery voltage it reports: the vehicle's, or this value when it has none.
  void set_battery(float volts) { battery_v_ = volts; }
  float battery() const;
  EmulatedParams& params() { return params_; }
  const EmulatedParams& params() const { return params_; }
  std::optional<double> param(std::string_view group, std::string_view name) const {
    return params_.value(group, name);
  }

  // What the motors get at `t`: the last legacy setpoint after the thrust lock, the firmware's
  // cut and clamp and the watchdog; zero when stopped, disarmed, locked or emergency stopped.
  firmware::LegacySetpoint setpoint_in_effect(double t) const { return commander().in_effect(t); }
  // The last legacy setpoint as received (before the lock); nullopt before the first.
  std::optional<firmware::LegacySetpoint> last_legacy_setpoint() const {
    return commander().last_legacy();
  }
  double last_setpoint_time() const { return commander().last_setpoint_time(); }
  bool thrust_locked() const { return commander().thrust_locked(); }
  bool stopped() const { return commander().stopped(); }
  bool emergency_stopped() const { return commander().emergency_stopped(); }
  bool locked() const { return commander().locked(); }  // the watchdog cut the motors in flight
  bool armed() const { return commander().armed(); }
  CommanderWatchdog watchdog(double t) const { return commander().watchdog(t); }
  const firmware::Commander& commander() const { return vehicle_->commander(); }
  const firmware::CrazyflieFirmware& vehicle() const { return *vehicle_; }
  std::optional<wire::ExternalPose> last_pose() const { return last_pose_; }
  std::optional<wire::ExternalPosition> last_position() const { return last_position_; }
  std::uint16_t supervisor_bits(double t) const;
  int protocol_version() const { return options_.protocol_version; }
  std::string_view firmware_version() const { return firmware_version_.view(); }
  const EmulatedLog& log() const { return log_; }

  struct Counters {
    std::uint64_t packets = 0;  // handled
    std::uint64_t legacy_setpoints = 0;
    std::uint64_t stops = 0;            // generic stop setpoints
    std::uint64_t other_setpoints = 0;  // generic setpoints of other types (not emulated)
    std::uint64_t poses = 0;            // external poses and positions
    std::uint64_t ignored = 0;          // ports, channels or commands it does nothing with
    std::uint64_t malformed = 0;        // packets its decoders refused
    std::uint64_t log_data = 0;         // log data packets sent
  };
  const Counters& counters() const { return counters_; }

 private:
  void advance(double t) { vehicle_->commander().advance(t); }
  void handle_setpoint_port(const wire::CrtpPacket& in, double t);
  void handle_localization(const wire::CrtpPacket& in, double t);
  void handle_supervisor(const wire::CrtpPacket& in, double t, Replies& out);
  void handle_param(const wire::CrtpPacket& in, Replies& out);
  void handle_log(const wire::CrtpPacket& in, double t, Replies& out);
  void handle_platform(const wire::CrtpPacket& in, Replies& out);
  void handle_link(const wire::CrtpPacket& in, Replies& out);

  CrazyflieEmulatorOptions options_;
  wire::CrtpText firmware_version_;  // a copy: the options' view need not outlive us
  EmulatedParams params_;
  EmulatedLog log_;
  Counters counters_;
  float battery_v_;
  firmware::CrazyflieFirmware own_;  // used when no vehicle is given
  firmware::CrazyflieFirmware* vehicle_;
  std::optional<wire::ExternalPose> last_pose_;
  std::optional<wire::ExternalPosition> last_position_;
};

}  // namespace hoop::io
