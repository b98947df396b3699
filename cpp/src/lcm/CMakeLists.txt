# The LCM layer in three libraries, so that each program links only what it runs:
# vfo::lcm_common (the authenticated-LCM envelope, HMAC-SHA256 from libsodium: Debian
# libsodium-dev; channel names; the programs' clocks; LcmEndpoint), vfo::station (FrameGuard,
# StationCore, the message conversion station_lcm, StationDriver: the tracking loop and the
# configuration, no simulation) and vfo::robot_sim (RobotSimCore and RobotSimDriver over the plant).
# vfo::lcm_driver is all three (tests, fuzzers, benchmarks).
find_package(PkgConfig REQUIRED)
pkg_check_modules(VFO_SODIUM REQUIRED IMPORTED_TARGET libsodium)

add_library(vfo_lcm_common STATIC auth.cpp channels.cpp clock.cpp lcm_endpoint.cpp)
add_library(vfo::lcm_common ALIAS vfo_lcm_common)
target_link_libraries(vfo_lcm_common PUBLIC vfo::config vfo::lcm_types)
target_link_libraries(vfo_lcm_common PRIVATE vfo::warnings GLib2::glib PkgConfig::VFO_SODIUM)

add_library(vfo_station STATIC frame_guard.cpp station_config.cpp station_core.cpp station_driver.cpp
                               station_lcm.cpp station_map.cpp)
add_library(vfo::station ALIAS vfo_station)
target_link_libraries(vfo_station PUBLIC vfo::lcm_common vfo::config vfo::tracking)
target_link_libraries(vfo_station PRIVATE vfo::warnings GLib2::glib)

add_library(vfo_robot_sim STATIC robot_sim_core.cpp robot_sim_driver.cpp)
add_library(vfo::robot_sim ALIAS vfo_robot_sim)
target_link_libraries(vfo_robot_sim PUBLIC vfo::lcm_common vfo::sim)
target_link_libraries(vfo_robot_sim PRIVATE vfo::warnings GLib2::glib)

add_library(vfo_lcm_driver INTERFACE)
add_library(vfo::lcm_driver ALIAS vfo_lcm_driver)
target_link_libraries(vfo_lcm_driver INTERFACE vfo::lcm_common vfo::station vfo::robot_sim)
