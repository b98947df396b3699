# Fuzz targets. Each target is one LLVMFuzzerTestOneInput source:
#   VFO_BUILD_FUZZERS=ON (clang): libFuzzer programs fuzz_<name> (-fsanitize=fuzzer plus vfo::sanitize's
#     ASan + UBSan), run by `make fuzz` and the short smoke in `make test`;
#   VFO_BUILD_TESTS=ON (any compiler): fuzz_<name>_replay runs the target on the regression inputs
#     (fuzz/regressions/<name>) and the seed corpus (fuzz/corpus/<name>) as a ctest entry.
set(VFO_FUZZ_TARGETS station config)
set(VFO_FUZZ_station_LIBS vfo::lcm_driver)
set(VFO_FUZZ_config_LIBS vfo::core)

foreach(name IN LISTS VFO_FUZZ_TARGETS)
  if(VFO_BUILD_FUZZERS)
    add_executable(fuzz_${name} ${name}_fuzzer.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${VFO_FUZZ_${name}_LIBS} vfo::warnings)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
  if(VFO_BUILD_TESTS)
    add_executable(fuzz_${name}_replay ${name}_fuzzer.cpp replay_main.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${VFO_FUZZ_${name}_LIBS} vfo::warnings)
    add_test(NAME FuzzRegressions.${name}
             COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endforeach()

add_executable(fuzz_write_seeds write_seeds.cpp)
target_link_libraries(fuzz_write_seeds PRIVATE vfo::test_support vfo::warnings)
