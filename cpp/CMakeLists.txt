# The core in three libraries, each a floor on the one before, so that a program links only what
# it runs: vfo::tracking (math, trajectories, control laws, estimators, the tracking loop),
# vfo::config (the TOML format and the parameter structs it fills, with their checks; no
# simulation) and vfo::sim (the MTv3 plant, the friction field, the camera model, experiments).
# vfo::core is all three. Sources are globbed per topic folder (CONFIGURE_DEPENDS re-globs on build).
file(GLOB VFO_TRACKING_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/math/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/util/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/trajectory/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/control/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/estimation/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/loop/*.cpp)
# The parameter files of the simulation's structs (their checks) belong to the configuration.
set(VFO_PARAMS_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plant/ground.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plant/mtv3_params.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plant/vision_sensor_params.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/experiment_params.cpp)
file(GLOB VFO_CONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/config/*.cpp)
file(GLOB VFO_SIM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plant/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/*.cpp)
list(REMOVE_ITEM VFO_SIM_SOURCES ${VFO_PARAMS_SOURCES})
# The vision system's parameter struct belongs to the configuration (no OpenCV); the rest of
# src/vision is vfo::vision.
list(APPEND VFO_PARAMS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/vision/vision_params.cpp)

add_library(vfo_tracking STATIC ${VFO_TRACKING_SOURCES})
add_library(vfo::tracking ALIAS vfo_tracking)
target_compile_features(vfo_tracking PUBLIC cxx_std_17)
target_include_directories(vfo_tracking PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(vfo_tracking PUBLIC Eigen3::Eigen PRIVATE vfo::warnings)

add_library(vfo_config STATIC ${VFO_CONFIG_SOURCES} ${VFO_PARAMS_SOURCES})
add_library(vfo::config ALIAS vfo_config)
target_link_libraries(vfo_config PUBLIC vfo::tracking PRIVATE tomlplusplus::tomlplusplus vfo::warnings)

add_library(vfo_sim STATIC ${VFO_SIM_SOURCES})
add_library(vfo::sim ALIAS vfo_sim)
target_link_libraries(vfo_sim PUBLIC vfo::config PRIVATE vfo::warnings)

add_library(vfo_core INTERFACE)
add_library(vfo::core ALIAS vfo_core)
target_link_libraries(vfo_core INTERFACE vfo::tracking vfo::config vfo::sim)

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
