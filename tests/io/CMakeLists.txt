# io/: the codecs (golden bytes, every malformed input refused) and the transports (over
# socketpairs, loopback and fakes of the hardware). One test executable per io area, each
# defined in its own tests/io/AREA.cmake (hoop_AREA_tests), so that the areas build alone.
hoop_test(hoop_io_tests json_test.cpp link/link_options_test.cpp)
target_link_libraries(hoop_io_tests PRIVATE hoop_io)

foreach(area crtp can_udp radio natnet)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()
