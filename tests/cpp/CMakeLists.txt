find_package(GTest REQUIRED)
include(GoogleTest)

# Every test file; support/ is the fixture library vfo::test_support (its own CMakeLists.txt).
file(GLOB_RECURSE VFO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER VFO_TEST_SOURCES EXCLUDE REGEX "/support/")
add_executable(vfo_tests ${VFO_TEST_SOURCES})
target_link_libraries(vfo_tests PRIVATE vfo::core GTest::gtest GTest::gtest_main)
if(TARGET vfo::lcm_driver)
  target_link_libraries(vfo_tests PRIVATE vfo::lcm_driver vfo::test_support)
endif()
target_link_libraries(vfo_tests PRIVATE vfo::warnings)
gtest_discover_tests(vfo_tests DISCOVERY_TIMEOUT 60)
