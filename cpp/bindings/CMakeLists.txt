find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT pybind11_DIR)
  # Outside scikit-build-core, ask the interpreter's pybind11 where its CMake package is.
  execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
                  OUTPUT_VARIABLE pybind11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
find_package(pybind11 2.12 CONFIG REQUIRED)

file(GLOB VFO_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
python_add_library(_core MODULE WITH_SOABI ${VFO_BINDING_SOURCES})
# Each binding file spends most of its compile parsing pybind11 and Eigen: compiled as two unity
# sources (one per core of a 2-core machine), they parse them twice instead of once a file.
set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
target_link_libraries(_core PRIVATE vfo::core pybind11::headers tomlplusplus::tomlplusplus)
if(TARGET vfo::lcm_driver)
  target_link_libraries(_core PRIVATE vfo::lcm_driver)
endif()
# vfo_py._core.vision: the vision system (OpenCV, libapriltag).
target_link_libraries(_core PRIVATE vfo::vision)
target_link_libraries(_core PRIVATE vfo::warnings)
install(TARGETS _core LIBRARY DESTINATION vfo_py)
