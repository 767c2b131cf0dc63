#include "tests/io/link/fake_crazyradio.hpp"

#include <algorithm>
#include <iomanip>

namespace hoop::io::testing {

namespace {

// The nRF51's transmit queue (esb.c TXQ_LEN 16, a ring that keeps one slot free).
constexpr std::size_t kNrfQueue = 15;

Bytes bytes_of(const wire::CrtpPacket& p) {
  Bytes b{p.header};
  b.insert(b.end(), p.payload.begin(), p.payload.begin() + p.size);
  return b;
}

}  // namespace

std::ostream& operator<<(std::ostream& out, const VendorRequest& r) {
  out << "{request 0x" << std::hex << static_cast<int>(r.request) << ", value 0x" << r.value
      << ", index 0x" << r.index << ", data [";
  for (std::size_t i = 0; i < r.data.size(); ++i) {
    out << (i ? " " : "") << std::setw(2) << std::setfill('0') << static_cast<int>(r.data[i]);
  }
  return out << "]}" << std::dec;
}

wire::CrtpPacket make_packet(std::uint8_t header, std::initializer_list<std::uint8_t> payload) {
  wire::CrtpPacket p;
  p.header = header;
  p.size = static_cast<std::uint8_t>(payload.size());
  std::copy(payload.begin(), payload.end(), p.payload.begin());
  return p;
}

FakeCrazyradio::FakeCrazyradio(std::uint16_t bcd, FakeCrazyflie crazyflie)
    : bcd_(bcd), cf_(crazyflie) {}

UsbResult FakeCrazyradio::control_out(std::uint8_t request, std::uint16_t value,
                                      std::uint16_t index, std::span<const std::uint8_t> data) {
  if (unplugged_) return UsbError{"fake Crazyradio: unplugged"};
  requests_.push_back({request, value, index, Bytes(data.begin(), data.end())});
  const bool radio2 = (bcd_ >> 8) != 0;
  switch (request) {
    case 0x01:  // SET_RADIO_CHANNEL; the PA ignores channels above 125
      if (value <= 125) channel_ = value;
      return std::size_t{0};
    case 0x02:  // SET_RADIO_ADDRESS: exactly 5 bytes, else the firmware stalls (main.c)
      if (data.size() != 5) return UsbError{"fake Crazyradio: address request stalled"};
      address_ = 0;
      for (std::uint8_t b : data) address_ = address_ << 8 | b;
      return data.size();
    case 0x03:  // SET_DATA_RATE
      if (value < 3) rate_ = value;
      return std::size_t{0};
    case 0x04:  // SET_RADIO_POWER
    case 0x05:  // SET_RADIO_ARD
      return std::size_t{0};
    case 0x06:  // SET_RADIO_ARC: the nRF24's 4-bit field
      arc_ = value & 0x0F;
      return std::size_t{0};
    case 0x10:  // ACK_ENABLE
      ack_enable_ = value != 0;
      return std::size_t{0};
    case 0x20:  // SET_CONT_CARRIER
      carrier_ = value != 0;
      return std::size_t{0};
    case 0x30:  // SET_PACKET_LOSS_SIMULATION: the 2.0 only
      if (radio2 && data.size() == 2) return data.size();
      break;
    default:
      break;
  }
  return UsbError{"fake Crazyradio: request stalled (unknown to the firmware)"};
}

UsbResult FakeCrazyradio::bulk_out(std::uint8_t endpoint, std::span<const std::uint8_t> bytes,
                                   std::chrono::milliseconds) {
  if (unplugged_) return UsbError{"fake Crazyradio: unplugged"};
  if (endpoint != 0x01) return UsbError{"fake Crazyradio: no such OUT endpoint"};
  if (bytes.empty()) return UsbError{"fake Crazyradio: empty OUT transfer"};
  outs_.emplace_back(bytes.begin(), bytes.end());
  const auto packet = bytes.first(std::min<std::size_t>(bytes.size(), 32));  // tlen capped at 32
  if (injected_) {
    pending_reply_ = std::move(*injected_);
    injected_.reset();
  } else if (ack_enable_) {
    pending_reply_ = on_air(packet);
  } else {
    // No ack wanted: sent once, no IN reply (main.c radioSendPacketNoAck).
    if (link_up()) crazyflie_receive(packet);
  }
  return bytes.size();
}

UsbResult FakeCrazyradio::bulk_in(std::uint8_t endpoint, std::span<std::uint8_t> buffer,
                                  std::chrono::milliseconds) {
  if (unplugged_) return UsbError{"fake Crazyradio: unplugged"};
  if (endpoint != 0x81) return UsbError{"fake Crazyradio: no such IN endpoint"};
  if (!pending_reply_) return UsbError{"fake Crazyradio: bulk IN timed out (nothing to answer)"};
  const std::size_t n = std::min(buffer.size(), pending_reply_->size());
  std::copy_n(pending_reply_->begin(), n, buffer.begin());
  pending_reply_.reset();
  return n;
}

bool FakeCrazyradio::link_up() const {
  const bool radio2 = (bcd_ >> 8) != 0;
  // The 2.0 "virtually does not ack" what its nRF52840 cannot do (legacy_usb.c).
  if (radio2 && (channel_ > 100 || rate_ == 0)) return false;
  return !carrier_ && channel_ == cf_.channel && rate_ == cf_.rate && address_ == cf_.address;
}

Bytes FakeCrazyradio::on_air(std::span<const std::uint8_t> bytes) {
  Loss loss = loss_;
  if (!next_losses_.empty()) {
    loss = next_losses_.front();
    next_losses_.pop_front();
  }
  if (link_up()) {
    for (int attempt = 0; attempt <= arc_; ++attempt) {
      if (attempt < loss.packet_lost) continue;
      Bytes ack = crazyflie_receive(bytes);
      if (attempt < loss.packet_lost + loss.ack_lost) continue;
      // Status: ack, power detector (a strong signal), retransmissions in bits 7-4.
      const std::uint8_t power = cf_.rssi < 64 ? 0x02 : 0x00;
      Bytes reply{static_cast<std::uint8_t>(attempt << 4 | power | 0x01)};
      reply.insert(reply.end(), ack.begin(), ack.end());
      return reply;
    }
  }
  return Bytes{0x00};
}

Bytes FakeCrazyradio::crazyflie_receive(std::span<const std::uint8_t> bytes) {
  const std::uint8_t h = bytes[0];
  if (cf_.knows_safelink && bytes.size() == 3 && (h & 0xF3) == 0xF3 && bytes[1] == 0x05) {
    // The safelink request: echoed in this very ack, counters restarted (esb.c).
    has_safelink_ = bytes[2] != 0;
    service_.assign(bytes.begin(), bytes.end());
    Bytes ack = crazyflie_ack(false);
    up_ = 1;
    down_ = 1;
    return ack;
  }
  // A packet whose up bit is the one last accepted is a resend of it: acked, not delivered.
  const bool deliver = !has_safelink_ || (h & 0x08) != (up_ << 3);
  if (deliver) up_ ^= 1;
  // The host's down bit still at our last packet's: it did not get it, send it again.
  Bytes ack;
  if (!has_safelink_ || (h & 0x04) != (down_ << 2)) {
    down_ ^= 1;
    ack = crazyflie_ack(false);
  } else {
    ack = crazyflie_ack(true);
  }
  if (deliver) to_stm32(bytes);
  return ack;
}

Bytes FakeCrazyradio::crazyflie_ack(bool retry) {
  if (retry) {
    switch (last_) {
      case LastSent::kService:
        return service_;
      case LastSent::kQueued:
        return nrf_queue_.front();
      case LastSent::kNone:
      case LastSent::kEmptyAck:
        return empty_ack_;
    }
  }
  // The previous packet arrived (or the firmware believes so: after a service packet it
  // drops the queue's head though it never sent it; esb.c setupTx does the same).
  if (last_ != LastSent::kEmptyAck && !nrf_queue_.empty()) nrf_queue_.pop_front();
  if (last_ == LastSent::kService) service_.clear();
  if (!service_.empty()) {
    last_ = LastSent::kService;
    return service_;
  }
  if (!nrf_queue_.empty()) {
    Bytes& head = nrf_queue_.front();
    if (has_safelink_) head[0] = static_cast<std::uint8_t>((head[0] & 0xF3) | down_ << 2);
    last_ = LastSent::kQueued;
    return head;
  }
  const auto null = static_cast<std::uint8_t>(0xF3 | down_ << 2);
  empty_ack_ = cf_.rssi_in_ack ? Bytes{null, 0x01, cf_.rssi} : Bytes{null};
  last_ = LastSent::kEmptyAck;
  return empty_ack_;
}

void FakeCrazyradio::to_stm32(std::span<const std::uint8_t> bytes) {
  wire::CrtpPacket packet;
  packet.header = bytes[0];
  packet.size = static_cast<std::uint8_t>(std::min<std::size_t>(bytes.size() - 1, 30));
  std::copy_n(bytes.begin() + 1, packet.size, packet.payload.begin());
  delivered_.push_back(packet);
  // radiolink.c: each radio packet received lets one waiting packet go down to the nRF51.
  if (cf_.stm32_paced && !stm32_queue_.empty()) {
    to_nrf(stm32_queue_.front());
    stm32_queue_.pop_front();
  }
  if (!responder_) return;
  if (auto answer = responder_(packet)) {
    if (cf_.stm32_paced) {
      stm32_queue_.push_back(*answer);
    } else {
      to_nrf(*answer);
    }
  }
}

void FakeCrazyradio::to_nrf(const wire::CrtpPacket& packet) {
  if (nrf_queue_.size() < kNrfQueue) nrf_queue_.push_back(bytes_of(packet));
}

void FakeCrazyradio::queue_downlink(const wire::CrtpPacket& packet) {
  if (cf_.stm32_paced) {
    stm32_queue_.push_back(packet);
  } else {
    to_nrf(packet);
  }
}

void FakeCrazyradio::reboot_crazyflie() {
  has_safelink_ = false;
  up_ = 1;
  down_ = 1;
  nrf_queue_.clear();
  stm32_queue_.clear();
  service_.clear();
  empty_ack_.clear();
  last_ = LastSent::kNone;
}

}  // namespace hoop::io::testing
