cmake_minimum_required(VERSION 3.25)
project(hoopd VERSION 0.1.0 LANGUAGES CXX)

option(HOOP_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(HOOP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(HOOP_SANITIZE_THREAD "Build with -fsanitize=thread (the concurrency tests)" OFF)
option(HOOP_BUILD_TESTS "Build the unit tests" ON)
option(HOOP_NATIVE "Tune for this machine's CPU (-march=native); the release preset turns it on" OFF)
option(HOOP_BUILD_BENCH "Build the Google Benchmark suite (tests/bench)" ON)
option(HOOP_FUZZ "Build only the input readers and their libFuzzer targets (tests/fuzz; clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Install destinations (CMAKE_INSTALL_BINDIR, _DATADIR, _FULL_SYSCONFDIR, ...): the default
# prefix /usr/local for `cmake --install`, /usr for the Debian package (cmake/packaging.cmake).
include(GNUInstallDirs)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Every target of ours links hoop_options: warnings, sanitizers and the include root, so that
# includes read as the tree does ("core/model/quad_model.hpp").
add_library(hoop_options INTERFACE)
target_include_directories(hoop_options INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_options(hoop_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                              -Wno-sign-conversion -Wnon-virtual-dtor
                                              -Wold-style-cast -Woverloaded-virtual)
if(HOOP_NATIVE)
  # The planner's fixed-size products run about 2x faster with AVX2/AVX-512 than with the
  # x86-64 baseline (SSE2). A ground station builds hoopd on itself, so this is safe there.
  target_compile_options(hoop_options INTERFACE -march=native)
endif()
if(HOOP_WERROR)
  target_compile_options(hoop_options INTERFACE -Werror)
endif()
if(HOOP_SANITIZE)
  target_compile_options(hoop_options INTERFACE -fsanitize=address,undefined
                                                -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(hoop_options INTERFACE -fsanitize=address,undefined)
endif()
if(HOOP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HOOP_FUZZ needs clang (libFuzzer); CMAKE_CXX_COMPILER is "
                        "${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage for libFuzzer in every object; only the fuzz targets link its main.
  target_compile_options(hoop_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(hoop_options INTERFACE -fsanitize=address,undefined)
endif()
if(HOOP_SANITIZE_THREAD)
  if(HOOP_SANITIZE)
    message(FATAL_ERROR "HOOP_SANITIZE and HOOP_SANITIZE_THREAD cannot be combined: "
                        "ThreadSanitizer and AddressSanitizer each need the address space")
  endif()
  # GCC warns that TSan does not model std::atomic_thread_fence. Our fences only order relaxed
  # atomics (daemon/rt/latest_value.hpp), which TSan never reports as races, so the warning
  # says nothing about them and would only break -Werror.
  target_compile_options(hoop_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer
                                                $<$<CXX_COMPILER_ID:GNU>:-Wno-tsan>)
  target_link_options(hoop_options INTERFACE -fsanitize=thread)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(core)
add_subdirectory(io)
if(HOOP_FUZZ)
  # The fuzz tree is what reads outside input (the codecs, the YAML loaders, the control
  # protocol) and its fuzzers, nothing else.
  add_subdirectory(config)
  add_subdirectory(daemon/control)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(config)
add_subdirectory(daemon)
add_subdirectory(tools)
add_subdirectory(systemd)
add_subdirectory(scenarios)

if(HOOP_BUILD_TESTS OR HOOP_BUILD_BENCH)
  enable_testing()
  add_subdirectory(tests)
endif()

# `tools/dev package`: the Debian package of everything installed above (CPack, DEB).
include(cmake/packaging.cmake)
