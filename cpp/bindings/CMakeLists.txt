find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT pybind11_DIR)
  # Outside scikit-build-core, ask the interpreter's pybind11 where its CMake package is.
  execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
                  OUTPUT_VARIABLE pybind11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
find_package(pybind11 2.12 CONFIG REQUIRED)

file(GLOB VFO_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
python_add_library(_core MODULE WITH_SOABI ${VFO_BINDING_SOURCES})
target_link_libraries(_core PRIVATE vfo::core pybind11::headers tomlplusplus::tomlplusplus)
if(TARGET vfo::lcm_driver)
  target_link_libraries(_core PRIVATE vfo::lcm_driver)
endif()
# vfo_py._core.vision: the vision system (OpenCV, libapriltag).
target_link_libraries(_core PRIVATE vfo::vision)
target_link_libraries(_core PRIVATE vfo::warnings)
install(TARGETS _core LIBRARY DESTINATION vfo_py)
