# Every benchmark builds into one executable, hoop_bench; `tools/dev bench` runs it.
find_package(benchmark REQUIRED)
add_executable(hoop_bench
  core/dead_reckoning_bench.cpp
  core/model_bench.cpp
  core/slq_bench.cpp
  daemon/control_tick_bench.cpp
  io/crtp_encode_bench.cpp
  io/natnet_decode_bench.cpp
  io/natnet_latency_bench.cpp
)
target_link_libraries(hoop_bench PRIVATE hoop_core hoop_daemon hoop_io benchmark::benchmark_main)

# A soak beside cyclictest rather than a benchmark: `tools/dev latency` runs the two together.
find_package(CLI11 REQUIRED)
add_executable(wakeup_latency wakeup_latency.cpp)
target_link_libraries(wakeup_latency PRIVATE hoop_rt CLI11::CLI11)
