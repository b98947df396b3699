find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE VFO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The vision tests are their own program: only it links OpenCV and libapriltag.
list(FILTER VFO_TEST_SOURCES EXCLUDE REGEX "/vision/")
add_executable(vfo_tests ${VFO_TEST_SOURCES})
target_link_libraries(vfo_tests PRIVATE vfo::core GTest::gtest GTest::gtest_main)
if(TARGET vfo::lcm_driver)
  target_link_libraries(vfo_tests PRIVATE vfo::lcm_driver)
endif()
target_link_libraries(vfo_tests PRIVATE vfo::warnings)
gtest_discover_tests(vfo_tests DISCOVERY_TIMEOUT 60)

if(TARGET vfo::vision)
  file(GLOB VFO_VISION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vision/*.cpp)
  add_executable(vfo_vision_tests ${VFO_VISION_TEST_SOURCES})
  target_link_libraries(vfo_vision_tests PRIVATE vfo::vision GTest::gtest GTest::gtest_main vfo::warnings)
  pkg_check_modules(VFO_TEST_APRILTAG REQUIRED IMPORTED_TARGET apriltag)
  # image_u8_destroy (of apriltag_to_image's result) lives in libapriltag-utils.
  find_library(VFO_APRILTAG_UTILS apriltag-utils HINTS ${VFO_TEST_APRILTAG_LIBRARY_DIRS} REQUIRED)
  target_link_libraries(vfo_vision_tests PRIVATE PkgConfig::VFO_TEST_APRILTAG ${VFO_APRILTAG_UTILS})
  gtest_discover_tests(vfo_vision_tests DISCOVERY_TIMEOUT 60)
endif()
