# vfo::vision: the overhead camera (OpenCV 4: Debian libopencv-dev) and its marker detectors
# (LEDs; AprilTags through libapriltag: Debian libapriltag-dev). vision_params.cpp belongs to
# vfo::config (the configuration holds VisionParams without OpenCV).
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d videoio imgcodecs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)
add_library(vfo_vision STATIC
  apriltag_detector.cpp
  apriltag_family.cpp
  calibration.cpp
  camera_model.cpp
  frame_source.cpp
  led3_detector.cpp
  marker_detector.cpp
  rigid_fit.cpp
  synthetic_camera.cpp)
add_library(vfo::vision ALIAS vfo_vision)
target_link_libraries(vfo_vision PUBLIC vfo::config ${OpenCV_LIBS} PRIVATE PkgConfig::APRILTAG vfo::warnings)
target_include_directories(vfo_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

# vfo::vision_lcm: vfo-vision's core (frame → vision_pose_t) and its LCM driver.
if(TARGET vfo::lcm_driver)
  add_library(vfo_vision_lcm STATIC vision_core.cpp vision_driver.cpp)
  add_library(vfo::vision_lcm ALIAS vfo_vision_lcm)
  target_link_libraries(vfo_vision_lcm PUBLIC vfo::vision vfo::lcm_common PRIVATE vfo::warnings GLib2::glib)
endif()
