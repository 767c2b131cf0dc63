# hoop_service: the daemon's process shell under systemd: sd_notify and the watchdog, signals.
# Its own library so that only hoopd and its tests link libsystemd.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_library(hoop_service STATIC
  notify.cpp
  signals.cpp
  watchdog_gate.cpp
)
# hoop_core for HOOP_CHECK only; it also brings hoop_options (warnings, include root).
target_link_libraries(hoop_service PUBLIC hoop_core PRIVATE PkgConfig::SYSTEMD)
