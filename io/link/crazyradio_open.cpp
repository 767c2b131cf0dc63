// Opening the Crazyradio carrier: the checks of the dongle against the endpoint, the set-up
// requests, and the radio:// factory over libusb. Runs once, before the radio thread's loop,
// so it may allocate (its error messages do).

#include <cstdio>
#include <optional>
#include <string>

#include "io/link/crazyradio_pipe.hpp"
#include "io/link/libusb_device.hpp"

namespace hoop::io {

namespace {

std::string uri_text(const uri::RadioEndpoint& e) {
  static constexpr const char* kRates[] = {"250K", "1M", "2M"};
  char address[16];
  std::snprintf(address, sizeof address, "%010llX", static_cast<unsigned long long>(e.address));
  return "radio://" + std::to_string(e.dongle) + "/" + std::to_string(e.channel) + "/" +
         kRates[crazyradio::rate_value(e.rate)] + "/" + address;
}

std::string hex_byte(std::uint8_t byte) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", static_cast<unsigned>(byte));
  return text;
}

std::optional<std::string> check_settings(const CrazyradioSettings& s) {
  auto bad = [](const char* what, int value, const char* range) {
    return std::string("Crazyradio settings: ") + what + " must be " + range + ", found " +
           std::to_string(value);
  };
  if (s.endpoint.channel < 0 || s.endpoint.channel > 125) {
    return bad("channel", s.endpoint.channel, "0..125");
  }
  if ((s.endpoint.address >> 40) != 0) {
    return "Crazyradio settings: the address must fit 40 bits, found " + uri_text(s.endpoint);
  }
  if (s.arc < 0 || s.arc > 15) return bad("arc", s.arc, "0..15");
  if (s.ard_ack_bytes < 0 || s.ard_ack_bytes > 32) {
    return bad("ard_ack_bytes", s.ard_ack_bytes, "0..32");
  }
  if (s.resends < 0) return bad("resends", s.resends, ">= 0");
  if (s.safelink_attempts < 1) return bad("safelink_attempts", s.safelink_attempts, ">= 1");
  if (s.lost_after < 1) return bad("lost_after", s.lost_after, ">= 1");
  if (s.usb_timeout.count() < 1) {
    return bad("usb_timeout (ms)", static_cast<int>(s.usb_timeout.count()), ">= 1");
  }
  return std::nullopt;
}

}  // namespace

Result<bool> CrazyradioPipe::set_up() {
  // The order and values of cflib's Crazyradio() followed by its connect() (cflib
  // drivers/crazyradio.py), with the endpoint's rate, channel and address straight away.
  // Continuous carrier off because a dongle left in carrier mode by another program sends no
  // packets at all; ack on because each OUT transfer must be answered by one IN reply.
  const auto address = crazyradio::address_bytes(settings_.endpoint.address);
  struct Step {
    const char* name;
    std::uint8_t request;
    std::uint16_t value;
    std::span<const std::uint8_t> data;
  };
  const Step steps[] = {
      {"SET_DATA_RATE",
       crazyradio::kSetDataRate,
       crazyradio::rate_value(settings_.endpoint.rate),
       {}},
      {"SET_RADIO_CHANNEL",
       crazyradio::kSetRadioChannel,
       static_cast<std::uint16_t>(settings_.endpoint.channel),
       {}},
      {"SET_CONT_CARRIER", crazyradio::kSetContCarrier, 0, {}},
      {"SET_RADIO_ADDRESS", crazyradio::kSetRadioAddress, 0, address},
      {"SET_RADIO_POWER", crazyradio::kSetRadioPower, crazyradio::kPower0dBm, {}},
      {"SET_RADIO_ARC", crazyradio::kSetRadioArc, static_cast<std::uint16_t>(settings_.arc), {}},
      {"SET_RADIO_ARD",
       crazyradio::kSetRadioArd,
       static_cast<std::uint16_t>(crazyradio::kArdAckBytes | settings_.ard_ack_bytes),
       {}},
      {"ACK_ENABLE", crazyradio::kAckEnable, 1, {}},
  };
  for (const Step& step : steps) {
    const UsbResult r = device_->control_out(step.request, step.value, 0, step.data);
    if (!r.ok()) {
      return Error{"Crazyradio set-up of " + uri_text(settings_.endpoint) + ": " + step.name +
                   " (request " + hex_byte(step.request) + ", value " + std::to_string(step.value) +
                   ") failed on the " + crazyradio::describe(identity_) + ": " +
                   std::string(r.error().message)};
    }
  }
  return true;
}

Result<std::unique_ptr<CrazyradioPipe>> CrazyradioPipe::open(std::unique_ptr<UsbDevice> device,
                                                             const CrazyradioSettings& settings) {
  if (device == nullptr) return Error{"Crazyradio: no USB device given"};
  if (auto why = check_settings(settings)) return Error{*why};
  const crazyradio::Identity identity = crazyradio::identify(device->bcd_device());
  if (const std::string why = crazyradio::check_supported(identity, settings.endpoint);
      !why.empty()) {
    return Error{uri_text(settings.endpoint) + ": " + why};
  }
  std::unique_ptr<CrazyradioPipe> pipe(new CrazyradioPipe(std::move(device), settings, identity));
  if (auto r = pipe->set_up(); !r.ok()) return r.error();
  if (settings.safelink) {
    pipe->enable_safelink();
    if (!pipe->error().empty()) {
      return Error{"Crazyradio " + uri_text(settings.endpoint) +
                   ": enabling safelink failed: " + std::string(pipe->error())};
    }
  }
  return pipe;
}

Result<std::unique_ptr<PacketPipe>> open_radio_pipe(const uri::RadioEndpoint& endpoint) {
  auto device = open_crazyradio(endpoint.dongle);
  if (!device.ok()) return device.error();
  CrazyradioSettings settings;
  settings.endpoint = endpoint;
  auto pipe = CrazyradioPipe::open(std::move(device).value(), settings);
  if (!pipe.ok()) return pipe.error();
  return std::unique_ptr<PacketPipe>(std::move(pipe).value());
}

}  // namespace hoop::io
