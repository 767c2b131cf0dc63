# io/: bytes in and out. One static library per area, each defined in its own io/AREA.cmake:
#   hoop_wire    the strict JSON reading over nlohmann-json (io/wire/json*)
#   hoop_crtp    CRTP codecs (io/wire/crtp_*), the CRTP link logic over a PacketPipe
#                (io/link/crtp_link*) and the packet-level Crazyflie emulator (io/emulation/)
#   hoop_can_udp CRTP over CAN framing (io/wire/crtp_can*) and the UDP and SocketCAN pipes
#   hoop_radio   the Crazyradio pipe over libusb (io/link/crazyradio*, io/link/usb*)
#   hoop_natnet  NatNet codecs (io/wire/natnet_*) and the NatNet mocap source (io/mocap/)
#   hoop_dds     Cyclone DDS: mocap in from ROS 2 pose topics, telemetry out (io/dds/)
#   hoop_status  the status description and the DDS State IDL written from it (io/status/)
#   hoop_io      all of them, and the factories that open a transport from its URI
# Codecs are pure functions over byte spans (no I/O): what tests/fuzz fuzzes.

find_package(nlohmann_json 3.11 REQUIRED)
add_library(hoop_wire STATIC wire/json.cpp)
target_link_libraries(hoop_wire PUBLIC hoop_core nlohmann_json::nlohmann_json)

# hoop_status: the status description (io/status/status_keys.hpp) and the DDS State IDL the
# build writes from it; hoop_state_idl is that build step (io/dds/CMakeLists.txt runs it).
add_library(hoop_status STATIC status/state_idl.cpp)
target_link_libraries(hoop_status PUBLIC hoop_options)
if(NOT HOOP_FUZZ)
  add_executable(hoop_state_idl status/generate_state_idl.cpp)
  target_link_libraries(hoop_state_idl PRIVATE hoop_status)
endif()

find_package(Threads REQUIRED)
foreach(area crtp can_udp radio natnet)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()
if(NOT HOOP_FUZZ)
  add_subdirectory(dds)
endif()

add_library(hoop_io STATIC link/link_factory.cpp mocap/mocap_factory.cpp)
target_link_libraries(hoop_io PUBLIC hoop_wire Threads::Threads)
foreach(lib hoop_crtp hoop_can_udp hoop_radio hoop_natnet hoop_dds)
  if(TARGET ${lib})
    target_link_libraries(hoop_io PUBLIC ${lib})
  endif()
endforeach()
