# hoop_io: the wire codecs, pure functions over bytes.
hoop_test(hoop_io_tests
  json_test.cpp
)
target_link_libraries(hoop_io_tests PRIVATE hoop_io)
