# io/: bytes in and out.
#   hoop_wire  the codecs: pure functions over byte spans, no I/O (JSON of the control socket,
#              CRTP, CRTP over CAN, NatNet); what tests/fuzz fuzzes
#   hoop_io    the transports behind MocapSource and RadioLink (NatNet, Crazyradio, UDP, CAN)
#              and the packet-level Crazyflie emulator that hoopsim serve and the tests use
#   hoop_dds   Cyclone DDS: mocap in from ROS 2 pose topics, telemetry out (io/dds/)
# Each area keeps its sources in its own list below.

set(HOOP_WIRE_JSON wire/json.cpp wire/json_parser.cpp wire/utf8.cpp)
set(HOOP_WIRE_CRTP)      # io/wire/crtp_*.cpp
set(HOOP_WIRE_CRTP_CAN)  # io/wire/crtp_can*.cpp
set(HOOP_WIRE_NATNET)    # io/wire/natnet_*.cpp

add_library(hoop_wire STATIC
  ${HOOP_WIRE_JSON} ${HOOP_WIRE_CRTP} ${HOOP_WIRE_CRTP_CAN} ${HOOP_WIRE_NATNET}
)
target_link_libraries(hoop_wire PUBLIC hoop_core)

if(NOT HOOP_FUZZ)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
  find_package(Threads REQUIRED)

  set(HOOP_IO_LINK)       # io/link/crtp_link*.cpp (the protocol logic over a PacketPipe)
  set(HOOP_IO_EMULATION)  # io/emulation/*.cpp
  set(HOOP_IO_RADIO)      # io/link/crazyradio*.cpp, io/link/usb*.cpp
  set(HOOP_IO_UDP_CAN)    # io/link/udp*.cpp, io/link/can*.cpp
  set(HOOP_IO_NATNET)     # io/mocap/natnet*.cpp

  add_library(hoop_io STATIC
    link/link_factory.cpp
    ${HOOP_IO_LINK} ${HOOP_IO_EMULATION} ${HOOP_IO_RADIO} ${HOOP_IO_UDP_CAN} ${HOOP_IO_NATNET}
  )
  target_link_libraries(hoop_io PUBLIC hoop_wire PkgConfig::LIBUSB Threads::Threads)

  add_subdirectory(dds)
endif()
