# Finds LCM from PyPI's `lcm` wheel, so that lcm-gen, liblcm and the Python runtime agree.
# The wheel installs its CMake package under site-packages/lib/lcm/cmake.
if(NOT lcm_DIR)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c
            "import lcm, os; print(os.path.join(os.path.dirname(os.path.dirname(lcm.__file__)), 'lib', 'lcm', 'cmake'))"
    OUTPUT_VARIABLE _vfo_lcm_dir
    OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _vfo_lcm_result)
  if(NOT _vfo_lcm_result EQUAL 0)
    message(FATAL_ERROR "The Python package 'lcm' (pip install lcm==1.5.3) was not found by ${Python_EXECUTABLE}")
  endif()
  set(lcm_DIR "${_vfo_lcm_dir}" CACHE PATH "CMake package directory of the lcm wheel")
endif()

# The wheel's lcm-static target links GLib2::glib without defining it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(VFO_GLIB REQUIRED IMPORTED_TARGET glib-2.0)
if(NOT TARGET GLib2::glib)
  add_library(GLib2::glib INTERFACE IMPORTED)
  target_link_libraries(GLib2::glib INTERFACE PkgConfig::VFO_GLIB)
endif()
find_package(lcm 1.5 REQUIRED CONFIG)
include(${LCM_USE_FILE})
