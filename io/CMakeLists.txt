# hoop_io: bytes in and out. Today the wire codecs: the JSON of the control socket (io/wire/).
# The transports (MocapSource, RadioLink) and DDS telemetry arrive with their issues.
add_library(hoop_io STATIC
  wire/json.cpp
  wire/json_parser.cpp
  wire/utf8.cpp
)
target_link_libraries(hoop_io PUBLIC hoop_core)
