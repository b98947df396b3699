# vfo::lcm_driver: the cores of the station and the simulated robot (StationCore with its
# FrameGuard, RobotSimCore; no network), the station's message conversion (station_lcm), the
# clocks of the programs, the drivers of both programs and their LcmEndpoint, the authenticated-LCM envelope
# (auth.cpp, HMAC-SHA256 from libsodium: Debian libsodium-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(VFO_SODIUM REQUIRED IMPORTED_TARGET libsodium)
add_library(vfo_lcm_driver STATIC auth.cpp channels.cpp clock.cpp frame_guard.cpp lcm_endpoint.cpp
                           robot_sim_core.cpp robot_sim_driver.cpp station_config.cpp station_core.cpp
                           station_driver.cpp station_lcm.cpp)
add_library(vfo::lcm_driver ALIAS vfo_lcm_driver)
target_link_libraries(vfo_lcm_driver PUBLIC vfo::core vfo::lcm_types)
target_link_libraries(vfo_lcm_driver PRIVATE vfo::warnings GLib2::glib PkgConfig::VFO_SODIUM)
