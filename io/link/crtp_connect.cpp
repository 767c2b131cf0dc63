// The CRTP link's connect sequence (io/link/crtp_connect.hpp).

#include "io/link/crtp_connect.hpp"

#include "io/wire/crtp_platform.hpp"

namespace hoop::io {

namespace crtp_errno = wire::crtp_errno;

std::string_view phase_name(CrtpConnectPhase phase) {
  switch (phase) {
    case CrtpConnectPhase::kProtocolVersion:
      return "protocol version";
    case CrtpConnectPhase::kFirmwareVersion:
      return "firmware version";
    case CrtpConnectPhase::kParams:
      return "params";
    case CrtpConnectPhase::kLogReset:
      return "log reset";
    case CrtpConnectPhase::kLogTocInfo:
      return "log TOC info";
    case CrtpConnectPhase::kLogTocItem:
      return "log TOC walk";
    case CrtpConnectPhase::kLogCreateBlock:
      return "log block create";
    case CrtpConnectPhase::kLogStartBlock:
      return "log block start";
    case CrtpConnectPhase::kReady:
      return "ready";
  }
  return "?";
}

CrtpConnectSequence::CrtpConnectSequence(const CrtpLinkOptions& options)
    : options_(options), request_(options.reply_timeout_s, options.attempts) {
  restart();
}

void CrtpConnectSequence::restart() {
  param_index_ = 0;
  param_results_.fill(CrtpParamResult{});
  toc_count_ = 0;
  toc_id_ = 0;
  reset_again_ = false;
  battery_logged_ = false;
  degraded_ = false;
  firmware_ = FirmwareInfo{};
  firmware_.query = FirmwareQuery::kPending;
  log_start_v1_ = false;
  enter(CrtpConnectPhase::kProtocolVersion);
}

void CrtpConnectSequence::enter(CrtpConnectPhase phase) {
  phase_ = phase;
  if (!degraded_) {
    // Static text per phase: what the link is waiting for.
    switch (phase) {
      case CrtpConnectPhase::kProtocolVersion:
        diagnostic_ = "connecting: protocol version";
        break;
      case CrtpConnectPhase::kFirmwareVersion:
        diagnostic_ = "connecting: firmware version";
        break;
      case CrtpConnectPhase::kParams:
        diagnostic_ = "connecting: setting params";
        break;
      case CrtpConnectPhase::kLogReset:
      case CrtpConnectPhase::kLogTocInfo:
      case CrtpConnectPhase::kLogTocItem:
        diagnostic_ = "connecting: looking up pm.vbat";
        break;
      case CrtpConnectPhase::kLogCreateBlock:
      case CrtpConnectPhase::kLogStartBlock:
        diagnostic_ = "connecting: battery log block";
        break;
      case CrtpConnectPhase::kReady:
        diagnostic_ = "connected: battery logged";
        break;
    }
  }
  switch (phase) {
    case CrtpConnectPhase::kProtocolVersion:
      request_.start(wire::encode_protocol_version_request());
      break;
    case CrtpConnectPhase::kFirmwareVersion:
      request_.start(wire::encode_firmware_version_request());
      break;
    case CrtpConnectPhase::kParams:
      if (param_index_ >= options_.param_count) {
        enter(CrtpConnectPhase::kLogReset);
        return;
      }
      request_.start(options_.params[param_index_].request());
      break;
    case CrtpConnectPhase::kLogReset:
      request_.start(wire::encode_log_reset());
      break;
    case CrtpConnectPhase::kLogTocInfo:
      request_.start(wire::encode_log_toc_info_request());
      break;
    case CrtpConnectPhase::kLogTocItem:
      request_.start(wire::encode_log_toc_item_request(toc_id_));
      break;
    case CrtpConnectPhase::kLogCreateBlock: {
      auto p = wire::encode_log_create_block(options_.battery_log_block, std::span(&vbat_, 1));
      if (p) request_.start(*p);  // one variable always fits
      break;
    }
    case CrtpConnectPhase::kLogStartBlock: {
      // Known to be older than the v2 start: the original at once (no refusal to wait for).
      const auto release = firmware_.known_release();
      log_start_v1_ = release && !firmware::has_log_start_v2(*release);
      start_battery_block();
      break;
    }
    case CrtpConnectPhase::kReady:
      request_.finish();
      break;
  }
}

void CrtpConnectSequence::start_battery_block() {
  const std::uint8_t block = options_.battery_log_block;
  const std::uint16_t period = options_.battery_log_period_ms;
  request_.start(log_start_v1_ ? wire::encode_log_start_block_v1(block, period)
                               : wire::encode_log_start_block(block, period));
}

const wire::CrtpPacket* CrtpConnectSequence::due(double t) {
  // Each give-up moves to a later step (or the next parameter): bounded.
  for (std::size_t guard = 0; guard < 4 * CrtpLinkOptions::kMaxParams && request_.given_up(t);
       ++guard) {
    give_up();
  }
  return request_.due(t) ? &request_.packet() : nullptr;
}

void CrtpConnectSequence::give_up() {
  switch (phase_) {
    case CrtpConnectPhase::kProtocolVersion:
      protocol_version_ = -1;
      degraded_ = true;
      diagnostic_ =
          "no answer to the protocol version query: version unknown, both emergency stop "
          "forms in use";
      enter(CrtpConnectPhase::kFirmwareVersion);
      break;
    case CrtpConnectPhase::kFirmwareVersion:
      firmware_.query = FirmwareQuery::kNoAnswer;
      degraded_ = true;
      diagnostic_ = "no answer to the firmware version query: release unknown";
      enter(CrtpConnectPhase::kParams);
      break;
    case CrtpConnectPhase::kParams:
      param_results_[param_index_] = {ParamOutcome::kNoAnswer, 0};
      degraded_ = true;
      diagnostic_ = "a parameter setting got no answer (see param_results)";
      next_param();
      break;
    case CrtpConnectPhase::kLogReset:
      degraded_ = true;
      diagnostic_ = "no answer to the log reset";
      enter(reset_again_ ? CrtpConnectPhase::kLogCreateBlock : CrtpConnectPhase::kLogTocInfo);
      break;
    case CrtpConnectPhase::kLogTocInfo:
      battery_unknown("battery unknown: no answer to the log TOC info");
      break;
    case CrtpConnectPhase::kLogTocItem:
      battery_unknown("battery unknown: the log TOC walk got no answer");
      break;
    case CrtpConnectPhase::kLogCreateBlock:
      battery_unknown("battery unknown: no answer to the log block create");
      break;
    case CrtpConnectPhase::kLogStartBlock:
      battery_unknown("battery unknown: no answer to the log block start");
      break;
    case CrtpConnectPhase::kReady:
      request_.finish();
      break;
  }
}

void CrtpConnectSequence::next_param() {
  ++param_index_;
  enter(CrtpConnectPhase::kParams);
}

void CrtpConnectSequence::battery_unknown(std::string_view why) {
  degraded_ = true;
  diagnostic_ = why;
  enter(CrtpConnectPhase::kReady);
}

std::optional<double> CrtpConnectSequence::on_downlink(const wire::Downlink& packet) {
  if (const auto* v = std::get_if<wire::PlatformProtocolVersion>(&packet)) {
    protocol_version_ = v->version;  // a late answer still tells
    if (phase_ == CrtpConnectPhase::kProtocolVersion) enter(CrtpConnectPhase::kFirmwareVersion);
  } else if (const auto* f = std::get_if<wire::PlatformFirmwareVersion>(&packet)) {
    firmware_ = firmware_answered(f->tag.view());  // a late answer still tells
    if (phase_ == CrtpConnectPhase::kFirmwareVersion) enter(CrtpConnectPhase::kParams);
  } else if (const auto* r = std::get_if<wire::ParamSetReply>(&packet)) {
    if (phase_ == CrtpConnectPhase::kParams && options_.params[param_index_].answers(*r)) {
      if (r->error == crtp_errno::kOk) {
        param_results_[param_index_] = {ParamOutcome::kApplied, 0};
      } else {
        param_results_[param_index_] = {ParamOutcome::kRefused, r->error};
        degraded_ = true;
        diagnostic_ = "the firmware refused a parameter setting (see param_results)";
      }
      next_param();
    }
  } else if (const auto* c = std::get_if<wire::LogControlReply>(&packet)) {
    on_log_control(*c);
  } else if (const auto* info = std::get_if<wire::LogTocInfo>(&packet)) {
    if (phase_ == CrtpConnectPhase::kLogTocInfo) {
      toc_count_ = info->count;
      toc_id_ = 0;
      if (toc_count_ == 0) {
        battery_unknown("battery unknown: the log TOC is empty");
      } else {
        enter(CrtpConnectPhase::kLogTocItem);
      }
    }
  } else if (const auto* item = std::get_if<wire::LogTocItem>(&packet)) {
    on_toc_item(*item);
  } else if (const auto* data = std::get_if<wire::LogData>(&packet)) {
    const bool ours_running = phase_ == CrtpConnectPhase::kLogStartBlock || battery_logged_;
    if (data->block == options_.battery_log_block && ours_running) {
      if (!battery_logged_) {  // the start's reply was lost, but the block runs
        battery_logged_ = true;
        enter(CrtpConnectPhase::kReady);
      }
      return wire::log_value(*data, 0, vbat_.type);
    }
  }
  return std::nullopt;
}

void CrtpConnectSequence::on_log_control(const wire::LogControlReply& reply) {
  if (phase_ == CrtpConnectPhase::kLogReset && reply.command == wire::kLogControlReset) {
    enter(reset_again_ ? CrtpConnectPhase::kLogCreateBlock : CrtpConnectPhase::kLogTocInfo);
    return;
  }
  if (reply.block != options_.battery_log_block) return;
  if (phase_ == CrtpConnectPhase::kLogCreateBlock &&
      reply.command == wire::kLogControlCreateBlockV2) {
    if (reply.error == crtp_errno::kOk) {
      enter(CrtpConnectPhase::kLogStartBlock);
    } else if (reply.error == crtp_errno::kExists && request_.attempts() > 1) {
      enter(CrtpConnectPhase::kLogStartBlock);  // our earlier attempt made it; its reply did not
    } else if (reply.error == crtp_errno::kExists && !reset_again_) {
      reset_again_ = true;  // a block of someone else's, made after our reset
      enter(CrtpConnectPhase::kLogReset);
    } else {
      battery_unknown("battery unknown: the firmware refused the log block");
    }
    return;
  }
  const auto expected = log_start_v1_ ? wire::kLogControlStartBlock : wire::kLogControlStartBlockV2;
  if (phase_ == CrtpConnectPhase::kLogStartBlock && reply.command == expected) {
    if (!log_start_v1_ && reply.error == crtp_errno::kNoExec) {
      log_start_v1_ = true;  // firmware before 2024.10: it knows only the original start
      start_battery_block();
    } else if (reply.error == crtp_errno::kOk) {
      battery_logged_ = true;
      enter(CrtpConnectPhase::kReady);
    } else {
      battery_unknown("battery unknown: the firmware refused to start the log block");
    }
  }
}

void CrtpConnectSequence::on_toc_item(const wire::LogTocItem& item) {
  if (phase_ != CrtpConnectPhase::kLogTocItem) return;
  if (!item.found) {
    battery_unknown("battery unknown: pm.vbat is not in the log TOC");
    return;
  }
  if (item.id != toc_id_) return;  // a late answer to an earlier attempt
  if (item.group.view() == "pm" && item.name.view() == "vbat") {
    const auto type = wire::log_type_from_byte(item.type);
    vbat_ = wire::LogVariable{type.value_or(wire::LogType::kFloat), item.id};
    enter(CrtpConnectPhase::kLogCreateBlock);
    return;
  }
  if (++toc_id_ >= toc_count_) {
    battery_unknown("battery unknown: pm.vbat is not in the log TOC");
    return;
  }
  enter(CrtpConnectPhase::kLogTocItem);
}

}  // namespace hoop::io
