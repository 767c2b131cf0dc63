# hoopctl: the operator CLI for a running hoopd. Its logic is a library so that the tests link
# the rendering and the exit-status mapping without the executable.
add_library(hoop_tools_hoopctl STATIC
  connection.cpp
  exit_status.cpp
  render.cpp
)
target_link_libraries(hoop_tools_hoopctl PUBLIC hoop_control PRIVATE fmt::fmt)

add_executable(hoopctl main.cpp)
target_link_libraries(hoopctl PRIVATE hoop_tools_hoopctl CLI11::CLI11 fmt::fmt)
install(TARGETS hoopctl DESTINATION ${CMAKE_INSTALL_BINDIR})
