# libFuzzer targets, one per decoder (the fuzz preset: clang, HOOP_FUZZ=ON). Each reads its
# committed seed corpus, tests/fuzz/corpus/NAME/; `tools/dev test` runs each for a bounded
# time (tools/dev fuzz SECONDS runs them longer). A crash, hang, leak or sanitizer report
# fails the run and leaves the input in build/fuzz/findings/.
add_custom_target(hoop_fuzzers)

function(hoop_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hoop_wire)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(hoop_fuzzers ${name})
endfunction()

# hoop_fuzzer(fuzz_NAME NAME_fuzz.cpp) for each decoder; its seeds in corpus/fuzz_NAME/.
