find_package(GTest REQUIRED)
include(GoogleTest)

# Every test file; support/ is the fixture library vfo::test_support (its own CMakeLists.txt).
file(GLOB_RECURSE VFO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER VFO_TEST_SOURCES EXCLUDE REGEX "/support/")
# The vision tests are their own program: only it links OpenCV and libapriltag.
list(FILTER VFO_TEST_SOURCES EXCLUDE REGEX "/vision/")
add_executable(vfo_tests ${VFO_TEST_SOURCES})
target_link_libraries(vfo_tests PRIVATE vfo::core GTest::gtest GTest::gtest_main)
if(TARGET vfo::lcm_driver)
  target_link_libraries(vfo_tests PRIVATE vfo::lcm_driver vfo::test_support)
endif()
target_link_libraries(vfo_tests PRIVATE vfo::warnings)
gtest_discover_tests(vfo_tests DISCOVERY_TIMEOUT 60)

# The station links no simulation: vfo-station's symbols name no plant, friction field, camera
# model or experiment (its target links vfo::station, which does not link vfo::sim; this test
# fails if a later change links it some other way).
if(TARGET vfo-station)
  add_test(NAME StationLink.StationBinaryHoldsNoSimulationCode
           COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:vfo-station>
                   -DFORBIDDEN=Mtv3Plant|FrictionField|VisionSensor::|run_experiment|ClosedLoopSim
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
  add_test(NAME StationLink.RobotSimBinaryHoldsThePlant
           COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:vfo-robot-sim> -DREQUIRED=Mtv3Plant
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
endif()

if(TARGET vfo::vision)
  file(GLOB VFO_VISION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vision/*.cpp)
  if(NOT TARGET vfo::vision_lcm)
    list(FILTER VFO_VISION_TEST_SOURCES EXCLUDE REGEX "test_vision_core")
  endif()
  add_executable(vfo_vision_tests ${VFO_VISION_TEST_SOURCES})
  target_link_libraries(vfo_vision_tests PRIVATE vfo::vision GTest::gtest GTest::gtest_main vfo::warnings)
  if(TARGET vfo::vision_lcm)
    target_link_libraries(vfo_vision_tests PRIVATE vfo::vision_lcm)
  endif()
  pkg_check_modules(VFO_TEST_APRILTAG REQUIRED IMPORTED_TARGET apriltag)
  # image_u8_destroy (of apriltag_to_image's result) lives in libapriltag-utils.
  find_library(VFO_APRILTAG_UTILS apriltag-utils HINTS ${VFO_TEST_APRILTAG_LIBRARY_DIRS} REQUIRED)
  target_link_libraries(vfo_vision_tests PRIVATE PkgConfig::VFO_TEST_APRILTAG ${VFO_APRILTAG_UTILS})
  gtest_discover_tests(vfo_vision_tests TEST_PREFIX "Vision." DISCOVERY_TIMEOUT 60)
endif()
