// The per-packet path of the Crazyradio carrier: send(), safelink, the downlink and the link
// statistics. Set-up and opening are in crazyradio_open.cpp.

#include "io/link/crazyradio_pipe.hpp"

#include <algorithm>

#include "core/util/check.hpp"

namespace hoop::io {

namespace {

constexpr std::uint8_t kLinkBits = 0x0C;  // header bits 3-2
constexpr std::uint8_t kUpBit = 0x08;
constexpr std::uint8_t kDownBit = 0x04;

}  // namespace

CrazyradioPipe::CrazyradioPipe(std::unique_ptr<UsbDevice> device,
                               const CrazyradioSettings& settings,
                               const crazyradio::Identity& identity)
    : device_(std::move(device)), settings_(settings), identity_(identity) {}

void CrazyradioPipe::fail(std::string_view why) {
  if (error_.empty()) error_ = why;
}

CrazyradioPipe::Transfer CrazyradioPipe::transfer(std::span<const std::uint8_t> bytes) {
  Transfer result;
  ++stats_.packets_up;
  const UsbResult out = device_->bulk_out(crazyradio::kEndpointOut, bytes, settings_.usb_timeout);
  if (!out.ok()) {
    fail(out.error().message);
    return result;
  }
  if (out.value() != bytes.size()) {
    fail("Crazyradio bulk OUT: the dongle took part of the packet only");
    return result;
  }
  // The dongle answers every OUT transfer with one IN reply while acks are on (set_up()), so
  // the two stay paired; a reply that does not come is an error, not something to skip.
  const UsbResult in = device_->bulk_in(crazyradio::kEndpointIn, in_buffer_, settings_.usb_timeout);
  if (!in.ok()) {
    fail(in.error().message);
    return result;
  }
  const std::size_t n = std::min(in.value(), in_buffer_.size());
  if (n == 0) {
    fail("Crazyradio bulk IN: an empty reply, without the status byte");
    return result;
  }
  result.ok = true;
  result.status = crazyradio::decode_status(in_buffer_[0], settings_.arc);
  stats_.retries += static_cast<std::uint64_t>(result.status.retries);
  if (result.status.acked) {
    ++stats_.acks;
    stats_.consecutive_failures = 0;
    stats_.lost = false;
    stats_.power_detector = result.status.power_detector;
    result.ack = std::span<const std::uint8_t>(in_buffer_.data() + 1, n - 1);
  } else {
    ++stats_.no_acks;
    ++stats_.consecutive_failures;
    stats_.lost = stats_.consecutive_failures >= settings_.lost_after;
  }
  return result;
}

std::optional<wire::CrtpPacket> CrazyradioPipe::take_downlink(std::span<const std::uint8_t> ack) {
  // An empty ack payload (a receiver that queues none) carries no toggle bit.
  if (ack.empty()) return std::nullopt;
  const std::uint8_t header = ack[0];
  if (safelink_) {
    // The Crazyflie resends its last downlink packet (same down bit) until our down bit says
    // it arrived; one with the other bit is one we already have (esb.c setupTx).
    if ((header & kDownBit) != (down_ != 0 ? kDownBit : 0)) {
      ++stats_.down_duplicates;
      return std::nullopt;
    }
    down_ ^= 1;
  }
  if (crazyradio::is_null_header(header)) {
    // The Crazyflie's empty ack; built with RSSI_ACK_PACKET (the nRF firmware's default
    // Makefile) it is F3|down, 0x01, RSSI as -dBm (esb.c, cflib radio_link_statistics.py).
    if (ack.size() >= 3 && ack[1] == 0x01) {
      stats_.has_rssi = true;
      stats_.rssi_dbm = -static_cast<int>(ack[2]);
    }
    return std::nullopt;
  }
  if (ack.size() - 1 > wire::kCrtpMaxPayload) {
    ++stats_.down_malformed;
    return std::nullopt;
  }
  wire::CrtpPacket packet;
  packet.header = static_cast<std::uint8_t>(header & ~kLinkBits);
  packet.size = static_cast<std::uint8_t>(ack.size() - 1);
  std::copy(ack.begin() + 1, ack.end(), packet.payload.begin());
  ++stats_.packets_down;
  return packet;
}

PipeSend CrazyradioPipe::send(const wire::CrtpPacket& packet) {
  PipeSend result;
  if (!error_.empty()) {
    result.error = error_;
    return result;
  }
  HOOP_CHECK(packet.size <= wire::kCrtpMaxPayload,
             "CRTP payload of " << static_cast<int>(packet.size) << " bytes");

  // The link bits are ours: the toggles with safelink, else 11 as cflib sends them. A resend
  // keeps the bits of the first try, so the Crazyflie can tell it from a new packet.
  std::array<std::uint8_t, 1 + wire::kCrtpMaxPayload> out{};
  std::uint8_t header = static_cast<std::uint8_t>(packet.header & ~kLinkBits);
  if (safelink_) {
    header |= static_cast<std::uint8_t>((up_ != 0 ? kUpBit : 0) | (down_ != 0 ? kDownBit : 0));
  } else {
    header |= kLinkBits;
  }
  out[0] = header;
  std::copy(packet.payload.begin(), packet.payload.begin() + packet.size, out.begin() + 1);
  const std::span<const std::uint8_t> bytes(out.data(), 1 + packet.size);

  for (int attempt = 0; attempt <= settings_.resends; ++attempt) {
    const Transfer t = transfer(bytes);
    if (!t.ok) {
      result.error = error_;
      return result;
    }
    result.sent = true;
    result.retries += t.status.retries;
    if (!t.status.acked) continue;
    result.acked = true;
    if (safelink_) up_ ^= 1;
    result.reply = take_downlink(t.ack);
    if (stats_.has_rssi) result.rssi_dbm = static_cast<float>(stats_.rssi_dbm);
    break;
  }

  // The Crazyflie did not answer when the pipe opened; now that it does, turn safelink on.
  if (result.acked && settings_.safelink && stats_.safelink == SafelinkState::kNotAnswered) {
    enable_safelink();
    result.error = error_;
  }
  return result;
}

SafelinkState CrazyradioPipe::enable_safelink() {
  // Plain packets while we ask: the request itself carries no toggle bits, and until the
  // echo comes the Crazyflie's state is unknown.
  safelink_ = false;
  bool answered = false;
  for (int i = 0; i < settings_.safelink_attempts && error_.empty(); ++i) {
    const Transfer t = transfer(crazyradio::kSafelinkRequest);
    if (!t.ok || !t.status.acked) continue;
    answered = true;
    if (std::equal(t.ack.begin(), t.ack.end(), crazyradio::kSafelinkRequest.begin(),
                   crazyradio::kSafelinkRequest.end())) {
      // Both ends start over: the Crazyflie at up = down = 1 (its "last seen" bits), we at
      // 0 and 0, so our next packet and its next downlink packet are new ones (cflib).
      safelink_ = true;
      up_ = 0;
      down_ = 0;
      stats_.safelink = SafelinkState::kOn;
      return stats_.safelink;
    }
    // Not the echo: an older Crazyflie, or the one ack in which the firmware sends its queue
    // instead (a second request right after an echo, esb.c). Keep what it sent.
    if (auto packet = take_downlink(t.ack)) stash(*packet);
  }
  stats_.safelink = answered ? SafelinkState::kNoEcho : SafelinkState::kNotAnswered;
  return stats_.safelink;
}

void CrazyradioPipe::stash(const wire::CrtpPacket& packet) {
  if (inbox_size_ == inbox_.size()) {
    inbox_head_ = (inbox_head_ + 1) % inbox_.size();
    --inbox_size_;
  }
  inbox_[(inbox_head_ + inbox_size_) % inbox_.size()] = packet;
  ++inbox_size_;
}

std::optional<wire::CrtpPacket> CrazyradioPipe::receive() {
  if (inbox_size_ == 0) return std::nullopt;
  const wire::CrtpPacket packet = inbox_[inbox_head_];
  inbox_head_ = (inbox_head_ + 1) % inbox_.size();
  --inbox_size_;
  return packet;
}

}  // namespace hoop::io
