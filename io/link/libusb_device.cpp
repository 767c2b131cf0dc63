#include "io/link/libusb_device.hpp"

#include <libusb.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "io/link/crazyradio_protocol.hpp"

namespace hoop::io {

namespace {

// bmRequestType of the Crazyradio's vendor requests: vendor, recipient device, host to device.
constexpr std::uint8_t kVendorOut = 0x40;
static_assert(kVendorOut ==
              (static_cast<int>(LIBUSB_REQUEST_TYPE_VENDOR) |
               static_cast<int>(LIBUSB_RECIPIENT_DEVICE) | static_cast<int>(LIBUSB_ENDPOINT_OUT)));

// Static messages for the radio thread: what went wrong, in the operator's words.
std::string_view transfer_error(libusb_transfer_status status, bool out) {
  switch (status) {
    case LIBUSB_TRANSFER_TIMED_OUT:
      return out ? "Crazyradio bulk OUT timed out (the dongle stopped taking packets)"
                 : "Crazyradio bulk IN timed out (the dongle did not answer a packet)";
    case LIBUSB_TRANSFER_NO_DEVICE:
      return "Crazyradio unplugged (USB: no device)";
    case LIBUSB_TRANSFER_STALL:
      return out ? "Crazyradio bulk OUT endpoint stalled" : "Crazyradio bulk IN endpoint stalled";
    case LIBUSB_TRANSFER_OVERFLOW:
      return "Crazyradio bulk IN: more bytes than a reply holds";
    case LIBUSB_TRANSFER_CANCELLED:
    case LIBUSB_TRANSFER_ERROR:
    case LIBUSB_TRANSFER_COMPLETED:
      break;
  }
  return out ? "Crazyradio bulk OUT failed (USB error)" : "Crazyradio bulk IN failed (USB error)";
}

std::string_view call_error(int code) {
  switch (code) {
    case LIBUSB_ERROR_NO_DEVICE:
      return "Crazyradio unplugged (USB: no device)";
    case LIBUSB_ERROR_TIMEOUT:
      return "Crazyradio USB request timed out";
    case LIBUSB_ERROR_PIPE:
      return "Crazyradio refused the request (USB stall: its firmware does not know it)";
    case LIBUSB_ERROR_BUSY:
      return "Crazyradio USB transfer already in flight";
    case LIBUSB_ERROR_INVALID_PARAM:
      return "Crazyradio USB request with invalid parameters";
    default:
      return "Crazyradio USB request failed";
  }
}

bool usb_bus_visible() {
  struct stat st {};
  return ::stat("/dev/bus/usb", &st) == 0;
}

std::string no_bus_hint() {
  return usb_bus_visible() ? ""
                           : "; /dev/bus/usb does not exist, so this system sees no USB devices "
                             "at all (in a container, pass the bus in: --device /dev/bus/usb)";
}

void LIBUSB_CALL on_transfer_done(libusb_transfer* transfer) {
  *static_cast<int*>(transfer->user_data) = 1;
}

class LibusbDevice final : public UsbDevice {
 public:
  LibusbDevice(libusb_context* context, libusb_device_handle* handle, std::uint16_t bcd)
      : context_(context), handle_(handle), bcd_(bcd) {}

  ~LibusbDevice() override {
    // A transfer libusb never completed may still be referenced by it: leak it rather than
    // free memory libusb could write to.
    if (!wedged_) {
      libusb_free_transfer(out_);
      libusb_free_transfer(in_);
    }
    libusb_release_interface(handle_, 0);
    libusb_close(handle_);
    libusb_exit(context_);
  }

  bool allocate_transfers() {
    out_ = libusb_alloc_transfer(0);
    in_ = libusb_alloc_transfer(0);
    if (out_ == nullptr || in_ == nullptr) return false;
    for (auto [transfer, done] : {std::pair{out_, &out_done_}, std::pair{in_, &in_done_}}) {
      transfer->dev_handle = handle_;
      transfer->type = LIBUSB_TRANSFER_TYPE_BULK;
      transfer->callback = &on_transfer_done;
      transfer->user_data = done;
      transfer->num_iso_packets = 0;
    }
    return true;
  }

  UsbResult control_out(std::uint8_t request, std::uint16_t value, std::uint16_t index,
                        std::span<const std::uint8_t> data) override {
    std::array<unsigned char, 64> buffer{};
    if (data.size() > buffer.size()) return UsbError{"Crazyradio vendor request data too long"};
    std::copy(data.begin(), data.end(), buffer.begin());
    const int r = libusb_control_transfer(handle_, kVendorOut, request, value, index, buffer.data(),
                                          static_cast<std::uint16_t>(data.size()), 1000);
    if (r < 0) return UsbError{call_error(r)};
    return static_cast<std::size_t>(r);
  }

  UsbResult bulk_out(std::uint8_t endpoint, std::span<const std::uint8_t> bytes,
                     std::chrono::milliseconds timeout) override {
    if (bytes.size() > out_buffer_.size()) return UsbError{"Crazyradio bulk OUT: packet too long"};
    std::copy(bytes.begin(), bytes.end(), out_buffer_.begin());
    return run(out_, out_done_, endpoint, out_buffer_.data(), bytes.size(), timeout, true);
  }

  UsbResult bulk_in(std::uint8_t endpoint, std::span<std::uint8_t> buffer,
                    std::chrono::milliseconds timeout) override {
    return run(in_, in_done_, endpoint, buffer.data(), buffer.size(), timeout, false);
  }

  std::uint16_t bcd_device() const override { return bcd_; }

 private:
  UsbResult run(libusb_transfer* transfer, int& done, std::uint8_t endpoint, unsigned char* data,
                std::size_t length, std::chrono::milliseconds timeout, bool out) {
    if (wedged_) return UsbError{"Crazyradio USB: an earlier transfer never completed"};
    transfer->endpoint = endpoint;
    transfer->buffer = data;
    transfer->length = static_cast<int>(length);
    transfer->timeout = static_cast<unsigned>(timeout.count());
    transfer->actual_length = 0;
    done = 0;
    if (const int r = libusb_submit_transfer(transfer); r != 0) return UsbError{call_error(r)};
    // libusb enforces the transfer's timeout itself; the poll interval only bounds each wait.
    int failures = 0;
    bool cancelled = false;
    while (done == 0) {
      timeval interval{0, 100'000};
      const int r = libusb_handle_events_timeout_completed(context_, &interval, &done);
      if (r == 0 || r == LIBUSB_ERROR_INTERRUPTED) continue;
      if (!cancelled) {
        libusb_cancel_transfer(transfer);
        cancelled = true;
      }
      if (++failures > 20) {
        wedged_ = true;
        return UsbError{"Crazyradio USB: event handling failed, transfer abandoned"};
      }
    }
    if (transfer->status != LIBUSB_TRANSFER_COMPLETED) {
      return UsbError{transfer_error(transfer->status, out)};
    }
    return static_cast<std::size_t>(transfer->actual_length);
  }

  libusb_context* context_;
  libusb_device_handle* handle_;
  std::uint16_t bcd_;
  libusb_transfer* out_ = nullptr;
  libusb_transfer* in_ = nullptr;
  int out_done_ = 0;
  int in_done_ = 0;
  bool wedged_ = false;
  std::array<unsigned char, 64> out_buffer_{};
};

std::string plural(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " Crazyradio is" : " Crazyradios are");
}

std::string node_path(libusb_device* device) {
  char path[32];
  std::snprintf(path, sizeof path, "/dev/bus/usb/%03u/%03u",
                static_cast<unsigned>(libusb_get_bus_number(device)),
                static_cast<unsigned>(libusb_get_device_address(device)));
  return path;
}

}  // namespace

std::string dongle_choice_error(int index, std::size_t plugged) {
  if (plugged == 0) return "no Crazyradio (USB 1915:7777) is plugged in";
  if (index >= 0 && static_cast<std::size_t>(index) < plugged) return "";
  return "radio://" + std::to_string(index) + " asks for dongle " + std::to_string(index) +
         ", but " + plural(plugged) + " plugged in (dongles count from 0)";
}

Result<std::unique_ptr<UsbDevice>> open_crazyradio(int index) {
  libusb_context* context = nullptr;
  if (const int r = libusb_init(&context); r != 0) {
    return Error{std::string("libusb could not start (") + libusb_error_name(r) + ")" +
                 no_bus_hint()};
  }
  auto give_up = [&](std::string message) {
    libusb_exit(context);
    return Error{std::move(message)};
  };

  libusb_device** list = nullptr;
  const ssize_t count = libusb_get_device_list(context, &list);
  if (count < 0) {
    return give_up(std::string("libusb could not list the USB devices (") +
                   libusb_error_name(static_cast<int>(count)) + ")" + no_bus_hint());
  }
  std::vector<libusb_device*> radios;
  std::vector<std::uint16_t> bcds;
  for (ssize_t i = 0; i < count; ++i) {
    libusb_device_descriptor descriptor{};
    if (libusb_get_device_descriptor(list[i], &descriptor) != 0) continue;
    if (descriptor.idVendor == crazyradio::kVendorId &&
        descriptor.idProduct == crazyradio::kProductId) {
      radios.push_back(list[i]);
      bcds.push_back(descriptor.bcdDevice);
    }
  }
  auto fail = [&](std::string message) {
    libusb_free_device_list(list, 1);
    return give_up(std::move(message));
  };
  if (std::string why = dongle_choice_error(index, radios.size()); !why.empty()) {
    return fail(radios.empty() ? why + no_bus_hint() : why);
  }

  libusb_device* device = radios[static_cast<std::size_t>(index)];
  const std::string node = node_path(device);
  libusb_device_handle* handle = nullptr;
  if (const int r = libusb_open(device, &handle); r != 0) {
    if (r == LIBUSB_ERROR_ACCESS) {
      return fail("permission denied opening the Crazyradio at " + node +
                  ": install the project's udev rule, systemd/99-crazyradio.rules, as "
                  "/usr/local/lib/udev/rules.d/99-crazyradio.rules (systemd/README.md; "
                  "/etc/udev/rules.d/99-crazyradio.rules works too), run `sudo udevadm "
                  "control --reload`, replug the dongle, and run as a member of group plugdev");
    }
    return fail("could not open the Crazyradio at " + node + " (" + libusb_error_name(r) + ")");
  }
  libusb_free_device_list(list, 1);
  auto close_and_fail = [&](std::string message) {
    libusb_close(handle);
    return give_up(std::move(message));
  };
  if (const int r = libusb_claim_interface(handle, 0); r != 0) {
    if (r == LIBUSB_ERROR_BUSY) {
      return close_and_fail("the Crazyradio at " + node +
                            " is in use by another program (cfclient, another hoopd?): "
                            "claiming its interface 0 failed (LIBUSB_ERROR_BUSY)");
    }
    return close_and_fail("could not claim interface 0 of the Crazyradio at " + node + " (" +
                          libusb_error_name(r) + ")");
  }
  auto radio =
      std::make_unique<LibusbDevice>(context, handle, bcds[static_cast<std::size_t>(index)]);
  if (!radio->allocate_transfers()) {
    return Error{"could not allocate the Crazyradio's USB transfers"};  // ~LibusbDevice cleans up
  }
  return std::unique_ptr<UsbDevice>(std::move(radio));
}

}  // namespace hoop::io
