# vfo_core: everything but the programs and the bindings. Sources are globbed per topic folder
# so that a new component is one new .hpp/.cpp pair; CONFIGURE_DEPENDS re-globs on build.
file(GLOB_RECURSE VFO_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/math/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/util/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/trajectory/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/control/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/estimation/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plant/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/loop/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/config/*.cpp)
# The vision system's parameter struct belongs to the configuration (no OpenCV); the rest of
# src/vision is vfo::vision.
list(APPEND VFO_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/vision/vision_params.cpp)

add_library(vfo_core STATIC ${VFO_CORE_SOURCES})
add_library(vfo::core ALIAS vfo_core)
target_compile_features(vfo_core PUBLIC cxx_std_17)
target_include_directories(vfo_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(vfo_core PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus)
target_link_libraries(vfo_core PRIVATE vfo::warnings)

# The LCM driver (vfo::lcm_driver) links the generated message types and liblcm.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/lcm/CMakeLists.txt)
  add_subdirectory(src/lcm)
endif()
# The overhead vision system (vfo::vision: camera model, marker detectors, synthetic camera,
# calibration) links OpenCV and libapriltag; nothing else does.
if(NOT DEFINED VFO_BUILD_VISION OR VFO_BUILD_VISION)
  add_subdirectory(src/vision)
endif()
if(VFO_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()
if(VFO_BUILD_APPS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt)
  add_subdirectory(apps)
endif()
