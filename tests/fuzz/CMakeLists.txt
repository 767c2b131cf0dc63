# libFuzzer targets, one per reader of outside input (the fuzz preset: clang, HOOP_FUZZ=ON). Each reads its
# committed seed corpus, tests/fuzz/corpus/NAME/; `tools/dev test` runs each for a bounded
# time (tools/dev fuzz SECONDS runs them longer). A crash, hang, leak or sanitizer report
# fails the run and leaves the input in build/fuzz/findings/.
add_custom_target(hoop_fuzzers)

function(hoop_fuzzer name source lib)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${lib})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(hoop_fuzzers ${name})
endfunction()

# Each io area lists its fuzzers in tests/fuzz/AREA.cmake: hoop_fuzzer(fuzz_NAME NAME_fuzz.cpp
# hoop_AREA), its seeds in corpus/fuzz_NAME/.
foreach(area crtp can_udp natnet control)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()
