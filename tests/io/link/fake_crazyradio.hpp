#pragma once
// A Crazyradio on USB with a Crazyflie in front of it, as the firmwares behave, for testing
// the Crazyradio carrier (io/link/crazyradio_pipe) against behaviour rather than against
// itself:
//   - the dongle (bitcraze/crazyradio-firmware firmware/src/main.c; crazyradio2-firmware
//     src/legacy_usb.c for a bcdDevice with a non-zero major byte): takes the vendor requests
//     and records them, answers each OUT transfer with one IN reply (status byte: ack bit,
//     power detector, retransmissions in bits 7-4; then the ack payload; a lone 0x00 when
//     nothing acked), retransmits up to ARC times, stalls requests it does not know;
//   - the radio between them: a loss plan per transfer (attempts lost before the Crazyflie,
//     then attempts whose ack is lost), and no link at all unless channel, rate and address
//     match the Crazyflie's;
//   - the Crazyflie's nRF51 (crazyflie2-nrf-firmware src/esb.c): safelink (echo of FF 05 01,
//     toggle bits, dropping duplicate uplink packets, resending its downlink packet until the
//     host's down bit moves on), its downlink queue and its empty acks with RSSI;
//   - its STM32 (crazyflie-firmware src/hal/src/radiolink.c): a responder answers each
//     delivered packet, and the STM32 hands the nRF51 one waiting packet per packet it
//     receives, so an answer rides the ack of the second packet after the one it answers.
// Test code: it allocates freely.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <ostream>
#include <vector>

#include "io/link/usb_device.hpp"
#include "io/wire/crtp_packet.hpp"

namespace hoop::io::testing {

using Bytes = std::vector<std::uint8_t>;

struct VendorRequest {
  std::uint8_t request = 0;
  std::uint16_t value = 0;
  std::uint16_t index = 0;
  Bytes data;
  bool operator==(const VendorRequest&) const = default;
};
std::ostream& operator<<(std::ostream& out, const VendorRequest& r);

// What happens on air to the attempts of one OUT transfer (the first try and the dongle's
// retransmissions), in order: the first `packet_lost` never reach the Crazyflie, the next
// `ack_lost` reach it but their ack is lost, the rest get through.
struct Loss {
  int packet_lost = 0;
  int ack_lost = 0;
};
inline constexpr int kEveryAttempt = 1000;

// The Crazyflie's STM32: given each packet its radio delivers (header as on air, link bits
// included; null polls too), what it sends back, if anything.
using Responder = std::function<std::optional<wire::CrtpPacket>(const wire::CrtpPacket&)>;

struct FakeCrazyflie {
  int channel = 80;
  int rate = 2;  // the dongle's SET_DATA_RATE values: 0 = 250K, 1 = 1M, 2 = 2M
  std::uint64_t address = 0xE7E7E7E7E7;
  bool knows_safelink = true;  // false: nRF firmware from before safelink
  bool rssi_in_ack = true;     // RSSI_ACK_PACKET, the nRF firmware Makefile's default
  std::uint8_t rssi = 45;      // -dBm
  bool stm32_paced = true;     // false: answers ride the very next ack
};

class FakeCrazyradio final : public UsbDevice {
 public:
  // bcd 0x0053: a Crazyradio PA with firmware 0.53; 0x0307: a Crazyradio 2.0.
  explicit FakeCrazyradio(std::uint16_t bcd = 0x0053, FakeCrazyflie crazyflie = {});

  UsbResult control_out(std::uint8_t request, std::uint16_t value, std::uint16_t index,
                        std::span<const std::uint8_t> data) override;
  UsbResult bulk_out(std::uint8_t endpoint, std::span<const std::uint8_t> bytes,
                     std::chrono::milliseconds timeout) override;
  UsbResult bulk_in(std::uint8_t endpoint, std::span<std::uint8_t> buffer,
                    std::chrono::milliseconds timeout) override;
  std::uint16_t bcd_device() const override { return bcd_; }

  void set_responder(Responder responder) { responder_ = std::move(responder); }
  void set_loss(Loss every_transfer) { loss_ = every_transfer; }
  void push_loss(Loss next_transfer) { next_losses_.push_back(next_transfer); }
  // The Crazyflie sends this of its own accord (console text, log data).
  void queue_downlink(const wire::CrtpPacket& packet);
  // The next OUT transfer does not go on air; its IN reply is exactly `reply`.
  void inject_reply(Bytes reply) { injected_ = std::move(reply); }
  // Every later USB call fails, as with a pulled dongle.
  void unplug() { unplugged_ = true; }
  // The Crazyflie restarts: safelink off, queues empty.
  void reboot_crazyflie();

  const std::vector<VendorRequest>& vendor_requests() const { return requests_; }
  const std::vector<Bytes>& out_transfers() const { return outs_; }
  // What the Crazyflie's radio handed its STM32, duplicates and null polls included.
  const std::vector<wire::CrtpPacket>& delivered() const { return delivered_; }
  bool crazyflie_safelink() const { return has_safelink_; }
  int arc() const { return arc_; }

 private:
  enum class LastSent { kNone, kEmptyAck, kQueued, kService };

  Bytes on_air(std::span<const std::uint8_t> bytes);
  bool link_up() const;
  Bytes crazyflie_receive(std::span<const std::uint8_t> bytes);
  Bytes crazyflie_ack(bool retry);
  void to_stm32(std::span<const std::uint8_t> bytes);
  void to_nrf(const wire::CrtpPacket& packet);

  std::uint16_t bcd_;
  FakeCrazyflie cf_;
  Responder responder_;
  Loss loss_;
  std::deque<Loss> next_losses_;
  std::optional<Bytes> injected_;
  bool unplugged_ = false;
  std::vector<VendorRequest> requests_;
  std::vector<Bytes> outs_;
  std::vector<wire::CrtpPacket> delivered_;
  std::optional<Bytes> pending_reply_;

  // The dongle's settings (its power-up values, main.c / radio.c).
  int channel_ = 2;
  int rate_ = 2;
  std::uint64_t address_ = 0xE7E7E7E7E7;
  int arc_ = 3;
  bool ack_enable_ = true;
  bool carrier_ = false;

  // The Crazyflie's nRF51 (esb.c) and STM32 (radiolink.c).
  bool has_safelink_ = false;
  int up_ = 1;    // the up bit of the last packet it accepted
  int down_ = 1;  // the down bit of the last packet it sent
  std::deque<Bytes> nrf_queue_;
  Bytes empty_ack_;
  Bytes service_;
  LastSent last_ = LastSent::kNone;
  std::deque<wire::CrtpPacket> stm32_queue_;
};

wire::CrtpPacket make_packet(std::uint8_t header, std::initializer_list<std::uint8_t> payload);

}  // namespace hoop::io::testing
