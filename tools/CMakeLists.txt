# Executables other than the daemon. `tools/dev` is the developers' set-up script and needs no
# build.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

add_library(hoop_tools_report STATIC hoopsim/trial_report.cpp)
target_link_libraries(hoop_tools_report PUBLIC hoop_core PRIVATE fmt::fmt)

add_executable(hoopsim hoopsim/main.cpp)
target_link_libraries(hoopsim PRIVATE hoop_tools_report hoop_daemon CLI11::CLI11 Threads::Threads)

# The paper's figures as PNG files: a raster canvas with a built-in font and a store-only PNG
# encoder, so that plotting needs no library beyond what hoopsim already links.
add_library(hoop_tools_plot STATIC
  hoopsim/plot/axes.cpp
  hoopsim/plot/canvas.cpp
  hoopsim/plot/checksums.cpp
  hoopsim/plot/crossings_figure.cpp
  hoopsim/plot/font.cpp
  hoopsim/plot/legend.cpp
  hoopsim/plot/png.cpp
  hoopsim/plot/png_files.cpp
  hoopsim/plot/replans_figure.cpp
  hoopsim/plot/side_view.cpp
  hoopsim/plot/titles.cpp
)
target_link_libraries(hoop_tools_plot PUBLIC hoop_core hoop_tools_report PRIVATE fmt::fmt)
target_link_libraries(hoopsim PRIVATE hoop_tools_plot)

# The operator CLI for a running hoopd (the control socket).
add_subdirectory(hoopctl)
