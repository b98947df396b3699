cmake_minimum_required(VERSION 3.18)
project(vfo VERSION 0.1.0 LANGUAGES CXX)

option(VFO_BUILD_TESTS "Build the GoogleTest suite" OFF)
option(VFO_BUILD_APPS "Build the LCM programs" ON)
option(VFO_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(VFO_BUILD_PYTHON "Build the pybind11 extension vfo_py._core" OFF)
option(VFO_SANITIZE "Build every vfo target with AddressSanitizer and UBSan (make sanitize)" OFF)
option(VFO_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang; make fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# The warning flags of every vfo target, linked PRIVATE so that they never reach a consumer.
add_library(vfo_warnings INTERFACE)
add_library(vfo::warnings ALIAS vfo_warnings)
target_compile_options(vfo_warnings INTERFACE -Wall -Wextra -Wpedantic)

# vfo::sanitize: ASan + UBSan on every vfo target that links vfo::warnings (compile and link), so a
# sanitized build is one CMake option in its own build directory, never a global flag. Any finding
# aborts (-fno-sanitize-recover=all) so that ctest fails on it. The fuzzers add -fsanitize=fuzzer.
add_library(vfo_sanitize INTERFACE)
add_library(vfo::sanitize ALIAS vfo_sanitize)
if(VFO_SANITIZE OR VFO_BUILD_FUZZERS)
  set(_vfo_sanitize_flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_compile_options(vfo_sanitize INTERFACE ${_vfo_sanitize_flags})
  target_link_options(vfo_sanitize INTERFACE ${_vfo_sanitize_flags})
  target_link_libraries(vfo_warnings INTERFACE vfo_sanitize)
endif()
if(VFO_BUILD_FUZZERS)
  # Coverage feedback for libFuzzer from every vfo target, not only the fuzz entry points.
  target_compile_options(vfo_sanitize INTERFACE -fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus 3 REQUIRED)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter)
include(cmake/find_lcm_wheel.cmake)

add_subdirectory(lcm_types)
add_subdirectory(cpp)

if(VFO_BUILD_FUZZERS OR VFO_BUILD_TESTS)
  add_subdirectory(tests/cpp/support)
endif()
if(VFO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
if(VFO_BUILD_FUZZERS OR VFO_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
if(VFO_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
