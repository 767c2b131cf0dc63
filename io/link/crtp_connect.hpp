#pragma once
// The CRTP link's connect sequence, a small state machine that io/link/crtp_link drives from
// service(): one request at a time, each waiting for its reply (CrtpPendingRequest), never
// blocking.
//   1. protocol version (platform port): decides the emergency stop's form; no answer =
//      unknown (firmware from before versioning);
//   2. firmware version (platform port): the release, for the arming check of the power path
//      (daemon/flight_runtime.cpp) and the log start's form; no answer = unknown;
//   3. each configured parameter by name, confirmed by its errno reply;
//   4. log reset (blocks survive a ground station's reconnect; cflib resets too);
//   5. log TOC info, then items 0, 1, ... until pm.vbat;
//   6. create a block with pm.vbat, start it at the configured period: with the v2 start
//      (period in ms) when the release is 2024.10 or later or not known, with the original
//      start (10 ms units) when it is older; a v2 start refused with ENOEXEC (firmware that
//      does not know it) is retried once with the original;
//   7. ready.
// A step without an answer after its attempts goes on without it: the version is unknown, a
// parameter is marked unanswered, a log step leaves the battery unknown (NaN). diagnostic()
// says what happened, in static text. restart() runs it again (a reconnect after a reboot).

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "io/link/crtp_link_options.hpp"
#include "io/link/crtp_request.hpp"
#include "io/vehicle_link.hpp"
#include "io/wire/crtp_downlink.hpp"
#include "io/wire/crtp_log.hpp"

namespace hoop::io {

enum class CrtpConnectPhase : std::uint8_t {
  kProtocolVersion,
  kFirmwareVersion,
  kParams,
  kLogReset,
  kLogTocInfo,
  kLogTocItem,
  kLogCreateBlock,
  kLogStartBlock,
  kReady,
};
std::string_view phase_name(CrtpConnectPhase phase);

enum class ParamOutcome : std::uint8_t { kPending, kApplied, kRefused, kNoAnswer };
struct CrtpParamResult {
  ParamOutcome outcome = ParamOutcome::kPending;
  std::uint8_t error = 0;  // the firmware's errno when refused
  bool operator==(const CrtpParamResult&) const = default;
};

class CrtpConnectSequence {
 public:
  explicit CrtpConnectSequence(const CrtpLinkOptions& options);

  void restart();
  CrtpConnectPhase phase() const { return phase_; }
  // The request to send now, or nullptr; steps that gave up are passed first.
  const wire::CrtpPacket* due(double t);
  // What became of the packet due() returned (see CrtpPendingRequest::sent).
  void sent(double t, bool delivered, bool counted) { request_.sent(t, delivered, counted); }
  // Every decoded downlink packet; returns the battery voltage when it was the battery
  // block's data.
  std::optional<double> on_downlink(const wire::Downlink& packet);

  int protocol_version() const { return protocol_version_; }  // -1: unknown
  bool battery_logged() const { return battery_logged_; }
  const FirmwareInfo& firmware() const { return firmware_; }
  // The battery block was started with the original command (10 ms units), not v2.
  bool log_start_v1() const { return log_start_v1_; }
  std::string_view diagnostic() const { return diagnostic_; }
  std::span<const CrtpParamResult> param_results() const {
    return {param_results_.data(), options_.param_count};
  }

 private:
  void enter(CrtpConnectPhase phase);
  void give_up();
  void next_param();
  void battery_unknown(std::string_view why);
  void on_log_control(const wire::LogControlReply& reply);
  void on_toc_item(const wire::LogTocItem& item);
  void start_battery_block();

  const CrtpLinkOptions& options_;
  CrtpPendingRequest request_;
  CrtpConnectPhase phase_ = CrtpConnectPhase::kProtocolVersion;
  int protocol_version_ = -1;
  FirmwareInfo firmware_;
  bool log_start_v1_ = false;
  std::size_t param_index_ = 0;
  std::array<CrtpParamResult, CrtpLinkOptions::kMaxParams> param_results_{};
  std::uint16_t toc_count_ = 0;
  std::uint16_t toc_id_ = 0;
  wire::LogVariable vbat_{};
  bool reset_again_ = false;  // create found the block id taken: one more reset first
  bool battery_logged_ = false;
  bool degraded_ = false;  // a step went without its answer (the diagnostic says which)
  std::string_view diagnostic_ = "connecting: protocol version";
};

}  // namespace hoop::io
