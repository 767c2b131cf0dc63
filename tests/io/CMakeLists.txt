# io/: the codecs (golden bytes, every malformed input refused) and the transports (over
# socketpairs, loopback and fakes of the hardware). Each area keeps its tests in its own list.
set(HOOP_IO_TESTS_WIRE json_test.cpp)
set(HOOP_IO_TESTS_CRTP)      # wire/crtp_*_test.cpp, link/crtp_link*_test.cpp, emulation/*_test.cpp
set(HOOP_IO_TESTS_CAN_UDP)   # wire/crtp_can*_test.cpp, link/udp*_test.cpp, link/can*_test.cpp
set(HOOP_IO_TESTS_RADIO)     # link/crazyradio*_test.cpp, link/usb*_test.cpp
set(HOOP_IO_TESTS_NATNET)    # wire/natnet*_test.cpp, mocap/natnet*_test.cpp

hoop_test(hoop_io_tests
  ${HOOP_IO_TESTS_WIRE} ${HOOP_IO_TESTS_CRTP} ${HOOP_IO_TESTS_CAN_UDP} ${HOOP_IO_TESTS_RADIO}
  ${HOOP_IO_TESTS_NATNET}
)
target_link_libraries(hoop_io_tests PRIVATE hoop_io)

# DDS tests: their own executable (they need CYCLONEDDS_URI, tests/io/dds/loopback.xml).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()
