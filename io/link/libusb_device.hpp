#pragma once
// The real Crazyradio on USB, through libusb-1.0: opening it (with errors that say what to do
// about a missing dongle, a udev rule, a busy device or a container without USB) and its bulk
// transfers for the radio thread.
//
// Real time: libusb_bulk_transfer() allocates a libusb_transfer (and frees it) on every call,
// so the radio thread does not use it. open_crazyradio() allocates one OUT and one IN transfer
// once, and each bulk_out()/bulk_in() fills one in, submits it with libusb_submit_transfer()
// and runs libusb_handle_events_timeout_completed() on the calling thread until its callback
// has fired. That removes our allocations, not all of libusb's: its Linux backend still
// callocs the usbfs URB (one small block) in each submit and frees it on completion
// (linux_usbfs.c submit_bulk_transfer), takes its internal (uncontended) locks, and the thread
// sleeps in poll() while the dongle works (a few ms at most, bounded by the transfer timeout).
// Going below that means talking to usbfs (USBDEVFS_SUBMITURB) without libusb. Vendor
// (control) requests go through libusb_control_transfer(), which allocates: set-up only.

#include <cstddef>
#include <memory>
#include <string>

#include "core/util/result.hpp"
#include "io/link/usb_device.hpp"

namespace hoop::io {

// The index-th Crazyradio (USB 1915:7777, PA or 2.0) in libusb's enumeration order, opened,
// with interface 0 claimed. The order is the bus order, stable while nothing is replugged
// (cflib numbers dongles the same way).
Result<std::unique_ptr<UsbDevice>> open_crazyradio(int index);

// Why radio://INDEX cannot be had when `plugged` Crazyradios are plugged in, or "" if it can:
// "no Crazyradio (USB 1915:7777) is plugged in", "radio://2 asks for dongle 2, but 1
// Crazyradio is plugged in (dongles count from 0)".
std::string dongle_choice_error(int index, std::size_t plugged);

}  // namespace hoop::io
