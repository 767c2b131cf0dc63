#pragma once
// The few USB operations the Crazyradio logic needs (io/link/crazyradio_pipe), as an interface,
// so that the radio protocol is tested against a fake dongle (tests/io/link/fake_crazyradio)
// and runs on the real one through libusb (io/link/libusb_device).
//
// Transfers report errors as static strings: the radio thread calls bulk_out() and bulk_in()
// once each per packet and must not allocate (packet_pipe.hpp).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "core/util/result.hpp"

namespace hoop::io {

// Why a USB operation failed; `message` points at a string literal.
struct UsbError {
  std::string_view message;
};

// Bytes moved, or why not.
using UsbResult = Result<std::size_t, UsbError>;

class UsbDevice {
 public:
  virtual ~UsbDevice() = default;

  // A vendor request to the device (bmRequestType 0x40: vendor, host to device, recipient
  // device) with `data` as its OUT data stage (may be empty). Used at set-up, not per packet.
  virtual UsbResult control_out(std::uint8_t request, std::uint16_t value, std::uint16_t index,
                                std::span<const std::uint8_t> data) = 0;
  // One bulk OUT transfer of `bytes` to `endpoint` (e.g. 0x01).
  virtual UsbResult bulk_out(std::uint8_t endpoint, std::span<const std::uint8_t> bytes,
                             std::chrono::milliseconds timeout) = 0;
  // One bulk IN transfer from `endpoint` (e.g. 0x81) into `buffer`: the bytes received.
  virtual UsbResult bulk_in(std::uint8_t endpoint, std::span<std::uint8_t> buffer,
                            std::chrono::milliseconds timeout) = 0;
  // The device descriptor's bcdDevice (release number, BCD): tells a Crazyradio PA from a
  // Crazyradio 2.0 (io/link/crazyradio_protocol.hpp).
  virtual std::uint16_t bcd_device() const = 0;
};

}  // namespace hoop::io
