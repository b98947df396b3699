# vfo::vision: the overhead camera (OpenCV 4: Debian libopencv-dev) and its marker detectors
# (LEDs; AprilTags through libapriltag: Debian libapriltag-dev). vision_params.cpp belongs to
# vfo::core (the configuration holds VisionParams without OpenCV).
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d videoio imgcodecs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)
add_library(vfo_vision STATIC
  apriltag_detector.cpp
  apriltag_family.cpp
  calibration.cpp
  camera_model.cpp
  led3_detector.cpp
  marker_detector.cpp
  rigid_fit.cpp
  synthetic_camera.cpp)
add_library(vfo::vision ALIAS vfo_vision)
target_link_libraries(vfo_vision PUBLIC vfo::core ${OpenCV_LIBS} PRIVATE PkgConfig::APRILTAG vfo::warnings)
target_include_directories(vfo_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
