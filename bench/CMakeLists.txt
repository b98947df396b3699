# vfo_bench: Google Benchmark programs of the per-step components, the plant and the whole paper
# experiment. Benchmarks, not tests: nothing here fails on speed. `python bench/run_all.py` runs
# this binary with --benchmark_format=json next to the Python benchmarks.
find_package(benchmark REQUIRED)

file(GLOB VFO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/*.cpp)
add_executable(vfo_bench ${VFO_BENCH_SOURCES})
target_link_libraries(vfo_bench PRIVATE vfo::core benchmark::benchmark benchmark::benchmark_main)
target_link_libraries(vfo_bench PRIVATE vfo::warnings)

# vfo_lcm_peer: fixed-rate vision-frame publisher and round-trip meter for vfo-station
# (bench/lcm/run_lcm.py; run inside a private network namespace, never on a real network).
add_executable(vfo_lcm_peer ${CMAKE_CURRENT_SOURCE_DIR}/lcm/vfo_lcm_peer.cpp)
target_link_libraries(vfo_lcm_peer PRIVATE vfo::core vfo::lcm_types)
target_link_libraries(vfo_lcm_peer PRIVATE vfo::warnings)

# vfo_lcm_echo: the bare LCM echo (receive a frame, publish the station's reply size back) whose
# round trip is the floor of the station's (bench/lcm/run_lcm.py --rtt-only).
add_executable(vfo_lcm_echo ${CMAKE_CURRENT_SOURCE_DIR}/lcm/vfo_lcm_echo.cpp)
target_link_libraries(vfo_lcm_echo PRIVATE vfo::lcm_types)
target_link_libraries(vfo_lcm_echo PRIVATE vfo::warnings)

# The vision system: detector speed (Google Benchmark, with libapriltag's own detect beside it)
# and the many-frame accuracy run (vfo_vision_accuracy [frames] [marker] [seed]).
if(TARGET vfo::vision)
  pkg_check_modules(VFO_BENCH_APRILTAG REQUIRED IMPORTED_TARGET apriltag)
  add_executable(vfo_vision_bench ${CMAKE_CURRENT_SOURCE_DIR}/vision/bench_vision.cpp)
  target_link_libraries(vfo_vision_bench PRIVATE vfo::vision PkgConfig::VFO_BENCH_APRILTAG benchmark::benchmark
                                                 benchmark::benchmark_main vfo::warnings)
  add_executable(vfo_vision_accuracy ${CMAKE_CURRENT_SOURCE_DIR}/vision/vision_accuracy.cpp)
  target_link_libraries(vfo_vision_accuracy PRIVATE vfo::vision vfo::warnings)
endif()
if(TARGET vfo::vision)
  add_executable(vfo_vision_table1 ${CMAKE_CURRENT_SOURCE_DIR}/vision/vision_table1.cpp)
  target_link_libraries(vfo_vision_table1 PRIVATE vfo::vision vfo::core vfo::warnings)
endif()

# vfo_skid_oracle_study: what the best skid feed-forward could do on ground C (the plant's true
# skid, ideal time-indexed learning), printed; its loop is tests/cpp/sim/skid_oracle.hpp, whose
# bit-identity with the product's loop vfo_tests asserts (SkidOracle.*). A study, not in ctest.
find_package(GTest)
if(GTest_FOUND)
  add_executable(vfo_skid_oracle_study ${CMAKE_CURRENT_SOURCE_DIR}/oracle/skid_oracle_study.cpp)
  target_include_directories(vfo_skid_oracle_study PRIVATE ${PROJECT_SOURCE_DIR}/tests/cpp/sim)
  target_link_libraries(vfo_skid_oracle_study PRIVATE vfo::core GTest::gtest GTest::gtest_main vfo::warnings)
endif()
