#pragma once
// The CRTP protocol logic every carrier shares (Crazyradio, UDP, CAN: io/link/packet_pipe.hpp):
// the VehicleLink the daemon's radio thread drives. Facts: docs/protocols/crtp.md.
//
// SENDING. send() and send_stop() only queue; service() (about every 1 ms) sends at most one
// packet, except that a stop sends its two or three at once. In priority order:
//   1. a pending stop: the generic stop setpoint, then the emergency stop - the supervisor's
//      (port 9) when the protocol version is 12 or more, the localization port's (type 3)
//      when it is older, and both when it is unknown (no answer to the query: either form
//      stops whichever firmware it is). A stop drops the queued setpoint. On acknowledging
//      pipes an unacked stop is sent again on the next service(), up to 10 times; on the
//      others, whose losses go unseen, each stop goes out in 3 consecutive service() calls.
//   2. the newest setpoint given to send() (only the newest: a setpoint stream's old values
//      are worthless). The first setpoint after construction or after a stop is preceded by a
//      thrust-0 legacy setpoint, which releases the firmware's thrust lock. Each setpoint goes
//      out once; when the daemon stops sending, the link sends nothing in its place: it does
//      not invent or repeat setpoints (the firmware's watchdog - level at 500 ms, cut at 2 s -
//      is the safety net for a daemon that went quiet).
//   3. the newest external pose given to send_pose() (CRTP localization, external pose:
//      position and quaternion; a position-only one as the external position), once each.
//      Which poses and how often is the caller's rule (core/flight/pose_stream.hpp); the link
//      neither repeats nor invents poses, so a mocap loss stops the stream.
//   4. the trigger's parameter (notify_trigger), then the connect sequence's request
//      (io/link/crtp_connect.hpp: protocol version, firmware version, params, pm.vbat log
//      block).
//   5. acknowledging pipes: a null packet (0xFF) when nothing went out for the idle poll
//      interval, so that acks and the downlink they carry keep flowing; other pipes: a link
//      echo every keepalive interval (it measures the round trip and keeps packets coming).
//
// RECEIVING. Ack payloads (PipeSend::reply) and everything pipe.receive() holds (drained in
// every service()) go through wire::decode_downlink: connect replies drive the sequence, the
// pm.vbat block's data sets battery_v. Undecodable packets are counted, not fatal.
//
// SUPERVISION. alive: acknowledging pipes - an ack within link_loss_s; others - any packet
// received within it. quality: acknowledging - the acked share of the last N sends; others -
// the share of the last N link echoes answered (a round trip: see crtp_link_quality.hpp).
// sent: packets handed to the carrier; lost: sends not acked (acknowledging), echoes not
// answered (others), plus sends the carrier refused. When the link comes back after a silence
// of reconnect_after_s or more (the vehicle may have rebooted: params and log blocks gone),
// the connect sequence runs again.
//
// REAL TIME. No heap allocation after construction in send, send_stop, service, status or
// stats; no locks; nothing blocks but the pipe's own send.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "io/link/crtp_connect.hpp"
#include "io/link/crtp_link_options.hpp"
#include "io/link/crtp_link_quality.hpp"
#include "io/link/crtp_request.hpp"
#include "io/link/packet_pipe.hpp"
#include "io/vehicle_link.hpp"

namespace hoop::io {

struct CrtpLinkStats {
  std::uint64_t packets_up = 0;     // handed to the carrier
  std::uint64_t packets_down = 0;   // received (ack payloads and receive())
  std::uint64_t acks = 0;           // acknowledged sends (acknowledging pipes)
  std::uint64_t lost = 0;           // as LinkStatus::lost
  std::uint64_t retries = 0;        // radio retransmissions, summed
  std::uint64_t send_failures = 0;  // sends the carrier refused
  std::uint64_t decode_errors = 0;  // downlink packets wire::decode_downlink refused
  std::uint64_t setpoints = 0;      // legacy setpoints sent (the thrust-0 ones too)
  std::uint64_t poses = 0;          // external poses (or positions) sent
  std::uint64_t stops = 0;          // stop sequences sent
  std::uint64_t polls = 0;          // idle polls or keepalive echoes sent
  double up_per_s = 0;              // rates over the last rate window
  double down_per_s = 0;
  double acks_per_s = 0;
  int protocol_version = -1;  // -1: unknown
  CrtpConnectPhase phase = CrtpConnectPhase::kProtocolVersion;
  bool battery_logged = false;
  bool log_start_v1 = false;  // the battery block was started with the original command
  FirmwareInfo firmware;
  std::string_view diagnostic;     // the connect sequence's (static text)
  std::string_view carrier_error;  // the pipe's last error (static text), empty if none
};

class CrtpLink final : public VehicleLink {
 public:
  // `pipe` must outlive the link.
  CrtpLink(PacketPipe& pipe, const CrtpLinkOptions& options);

  void send(double t, const firmware::LegacySetpoint& setpoint) override;
  void send_stop(double t) override;
  void send_pose(double t, const firmware::ExternalPose& pose) override;
  void service(double t) override;
  LinkStatus status(double t) const override;
  void resume_airborne() override { thrust_zero_first_ = false; }
  void notify_trigger(double t) override;

  CrtpLinkStats stats() const;
  CrtpConnectPhase phase() const { return connect_.phase(); }
  int protocol_version() const { return connect_.protocol_version(); }
  const FirmwareInfo& firmware() const { return connect_.firmware(); }
  std::string_view diagnostic() const { return connect_.diagnostic(); }
  std::span<const CrtpParamResult> param_results() const { return connect_.param_results(); }
  // The trigger parameter's fate since the last notify_trigger() (kPending before any).
  CrtpParamResult trigger_result() const { return trigger_result_; }

 private:
  // One send through the pipe, with its accounting; the reply, if any, is handled.
  PipeSend transmit(const wire::CrtpPacket& packet, double t);
  // A request that waits for its reply: whether it reached the vehicle (worth waiting for) and
  // whether the attempt counts (see CrtpPendingRequest::sent).
  struct Awaited {
    PipeSend send;
    bool delivered;
    bool counted;
  };
  Awaited send_awaited(const wire::CrtpPacket& packet, double t);
  void send_stops(double t);
  void receive(const wire::CrtpPacket& packet, double t);
  void evidence(double t);  // the vehicle answered at t
  bool alive(double t) const;
  void update_rates(double t);

  PacketPipe& pipe_;
  const CrtpLinkOptions options_;
  const bool acknowledging_;
  CrtpConnectSequence connect_;
  CrtpPendingRequest trigger_;
  CrtpParamResult trigger_result_;
  AckWindow ack_window_;
  EchoWindow echo_window_;

  std::optional<firmware::LegacySetpoint> pending_setpoint_;
  std::optional<firmware::ExternalPose> pending_pose_;
  bool pending_stop_ = false;
  int stop_tries_left_ = 0;
  bool thrust_zero_first_ = true;

  double battery_v_ = NAN;
  double rssi_dbm_ = NAN;
  double last_send_t_ = -INFINITY;
  double last_poll_t_ = -INFINITY;
  double last_evidence_t_ = -INFINITY;
  bool reconnect_ = false;

  CrtpLinkStats counts_;  // the counters; rates and the rest filled in by stats()
  double rate_mark_t_ = NAN;
  CrtpLinkStats rate_mark_;
  double up_per_s_ = 0, down_per_s_ = 0, acks_per_s_ = 0;
};

}  // namespace hoop::io
