# hoop_radio: the Crazyradio carrier of CRTP packets (link/crazyradio_*: protocol, pipe with
# safelink, opening) over the small USB seam (link/usb_device.hpp) and its libusb-1.0
# implementation (link/libusb_device).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
add_library(hoop_radio STATIC
  link/crazyradio_protocol.cpp
  link/crazyradio_pipe.cpp
  link/crazyradio_open.cpp
  link/libusb_device.cpp
)
target_link_libraries(hoop_radio PUBLIC hoop_core PRIVATE PkgConfig::LIBUSB)
