#pragma once
// A Crazyflie at the packet level: what its firmware answers and does for each CRTP packet,
// for the tests of every carrier and for `hoopsim serve` (a simulated Crazyflie on a UDP port).
// Behaviour follows bitcraze/crazyflie-firmware (docs/protocols/crtp.md):
//   - legacy setpoints (crtp_commander_rpyt.c): thrust stays locked (0) until one setpoint
//     with thrust 0 arrives; thrust below 1000 is 0, above 60000 clamped;
//   - the commander watchdog (commander.c): 500 ms without a setpoint levels the attitude out
//     (roll, pitch, yaw rate 0; thrust kept), 2 s cuts the motors; a cut while the motors ran
//     locks the vehicle until reboot (the supervisor's "locked"); while idle it only cuts;
//   - the generic stop setpoint (crtp_commander_generic.c) stops the motors until the next
//     setpoint; notify-setpoint-stop hands priority back (to a high-level commander, which
//     this emulator does not have: motors off once remain_valid_ms has passed);
//   - the emergency stop latches until reboot: the supervisor's (port 9, only when the
//     protocol version is 12 or more) or the localization port's (type 3, every version);
//     its watchdog (supervisor 0x04 or localization type 4) stops the motors when not repeated
//     within 1 s once started;
//   - arm/disarm and crash recovery (supervisor.c), parameters by name (param_logic.c), log
//     TOC, blocks and data (log.c), the protocol and firmware version (platformservice.c),
//     the link echo and source (crtpservice.c), external position and pose
//     (crtp_localization_service.c).
// Safelink is the radio's business (the Crazyflie's nRF51): handle() echoes the FF 05 01
// handshake so that a Crazyradio fake can run it; null packets get no reply.
// No allocation after construction; one thread.

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "core/control/legacy_setpoint.hpp"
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
  static constexpr std::string_view kDefaultFirmwareVersion = "2026.08";
};

enum class CommanderWatchdog : std::uint8_t {
  kIdle,      // no setpoint in effect (none yet, stopped, or priority handed back)
  kActive,    // the last setpoint is under 500 ms old
  kLevelled,  // 500 ms to 2 s: attitude levelled out, thrust kept
  kShutdown,  // over 2 s: motors cut (and locked, if they were running)
};

class CrazyflieEmulator {
 public:
  using Replies = EmulatorReplies;
  static constexpr double kWatchdogLevelS = 0.5;
  static constexpr double kWatchdogShutdownS = 2.0;
  static constexpr double kEmergencyStopWatchdogS = 1.0;

  explicit CrazyflieEmulator(const CrazyflieEmulatorOptions& options = {});

  // One uplink packet at daemon time `t` (non-decreasing); replies are appended to `out`.
  void handle(const wire::CrtpPacket& in, double t, Replies& out);
  // Time passes: the watchdogs, and the data of started log blocks that are due.
  void poll(double t, Replies& out);

  void set_battery(float volts) { battery_v_ = volts; }
  EmulatedParams& params() { return params_; }
  const EmulatedParams& params() const { return params_; }
  std::optional<double> param(std::string_view group, std::string_view name) const {
    return params_.value(group, name);
  }

  // What the motors get at `t`: the last legacy setpoint after the thrust lock, the firmware's
  // cut and clamp and the watchdog; zero when stopped, disarmed, locked or emergency stopped.
  control::LegacySetpoint setpoint_in_effect(double t) const;
  // The last legacy setpoint as received (before the lock); nullopt before the first.
  std::optional<control::LegacySetpoint> last_legacy_setpoint() const { return last_legacy_; }
  double last_setpoint_time() const { return last_setpoint_t_; }  // any setpoint; NaN: none
  bool thrust_locked() const { return thrust_locked_; }
  bool stopped() const { return stopped_; }
  bool emergency_stopped() const { return emergency_stopped_; }
  bool locked() const { return locked_; }  // the watchdog cut the motors in flight
  bool armed() const { return armed_; }
  CommanderWatchdog watchdog(double t) const;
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
  void advance(double t);
  bool motors_running() const;
  void handle_setpoint_port(const wire::CrtpPacket& in, double t);
  void handle_localization(const wire::CrtpPacket& in, double t);
  void handle_supervisor(const wire::CrtpPacket& in, double t, Replies& out);
  void handle_param(const wire::CrtpPacket& in, Replies& out);
  void handle_log(const wire::CrtpPacket& in, double t, Replies& out);
  void handle_platform(const wire::CrtpPacket& in, Replies& out);
  void handle_link(const wire::CrtpPacket& in, Replies& out);
  void emergency_stop() { emergency_stopped_ = true; }

  CrazyflieEmulatorOptions options_;
  wire::CrtpText firmware_version_;  // a copy: the options' view need not outlive us
  EmulatedParams params_;
  EmulatedLog log_;
  Counters counters_;
  double now_ = -INFINITY;
  float battery_v_;

  std::optional<control::LegacySetpoint> last_legacy_;
  control::LegacySetpoint effective_{};  // last legacy setpoint after lock, cut and clamp
  double last_setpoint_t_ = NAN;
  bool thrust_locked_ = true;
  bool stopped_ = false;
  double released_at_ = INFINITY;  // notify-setpoint-stop: the setpoint is void from then on
  bool locked_ = false;
  bool emergency_stopped_ = false;
  bool estop_watchdog_started_ = false;
  double estop_watchdog_t_ = 0;
  bool armed_;
  std::optional<wire::ExternalPose> last_pose_;
  std::optional<wire::ExternalPosition> last_position_;
};

}  // namespace hoop::io
