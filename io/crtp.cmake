# hoop_crtp: the CRTP codecs (wire/crtp_*), the CRTP link logic every carrier shares
# (link/crtp_link) and the packet-level Crazyflie emulator (emulation/). Included from
# io/CMakeLists.txt: paths are relative to io/.
add_library(hoop_crtp STATIC
  wire/crtp_codec.cpp
  wire/crtp_commander.cpp
  wire/crtp_downlink.cpp
  wire/crtp_localization.cpp
  wire/crtp_log.cpp
  wire/crtp_param.cpp
  wire/crtp_platform.cpp
  wire/crtp_supervisor.cpp
)
target_link_libraries(hoop_crtp PUBLIC hoop_core)
target_sources(hoop_crtp PRIVATE
  emulation/crazyflie_emulator.cpp
  emulation/emulated_log.cpp
  emulation/emulated_params.cpp
)
target_sources(hoop_crtp PRIVATE
  link/crtp_connect.cpp
  link/crtp_link.cpp
  link/crtp_link_options.cpp
  vehicle_link.cpp
)
