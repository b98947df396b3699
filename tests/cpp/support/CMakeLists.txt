# vfo::test_support: the fixtures shared by the C++ tests and fuzz/write_seeds (frames, encoding).
add_library(vfo_test_support STATIC lcm_fixtures.cpp)
add_library(vfo::test_support ALIAS vfo_test_support)
target_include_directories(vfo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vfo_test_support PUBLIC vfo::lcm_driver PRIVATE vfo::warnings)
