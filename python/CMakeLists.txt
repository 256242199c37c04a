# The Python module `tgrsim` (pybind11; docs/python.md): the C++ library for Python code. Built into
# this folder of the build tree: PYTHONPATH=<build>/python (scripts/pythonpath.sh prints it).
# Debian's interpreter (its packages: numpy, pytest), not another python3 earlier on PATH
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
pybind11_add_module(tgrsim_python MODULE module.cc convert.cc)
set_target_properties(tgrsim_python PROPERTIES OUTPUT_NAME tgrsim LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(tgrsim_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tgrsim_python PRIVATE tgrsim::search tgrsim::harness tgrsim::metrics tgrsim::tracker tgrsim::yaml
                                            tgrsim::common yaml-cpp tgrsim::options)
set(TGRSIM_PYTHON_INTERPRETER "${Python_EXECUTABLE}" CACHE INTERNAL "the interpreter the module is built for (tests/python)")
