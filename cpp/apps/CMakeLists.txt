# The LCM programs of the paper's Fig. 3: vfo-station (PC station) and vfo-robot-sim (simulated
# MTv3 and camera). `pip install .` puts them on PATH (scikit-build-core's scripts directory).
find_package(CLI11 CONFIG REQUIRED)

add_executable(vfo-station station_main.cpp realtime.cpp)
# vfo::station only: the station links no plant, camera model or experiment (a reference to one
# fails the link; tests/cpp/CMakeLists.txt also checks the binary's symbols).
target_link_libraries(vfo-station PRIVATE vfo::station CLI11::CLI11)
target_link_libraries(vfo-station PRIVATE vfo::warnings)
target_compile_definitions(vfo-station PRIVATE VFO_VERSION="${PROJECT_VERSION}")

add_executable(vfo-robot-sim robot_sim_main.cpp realtime.cpp)
target_link_libraries(vfo-robot-sim PRIVATE vfo::robot_sim CLI11::CLI11)
target_link_libraries(vfo-robot-sim PRIVATE vfo::warnings)
target_compile_definitions(vfo-robot-sim PRIVATE VFO_VERSION="${PROJECT_VERSION}")

if(SKBUILD)
  install(TARGETS vfo-station vfo-robot-sim RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
else()
  install(TARGETS vfo-station vfo-robot-sim RUNTIME DESTINATION bin)
endif()
