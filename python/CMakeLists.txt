# Python: a controller class written in Python behind nav::Controller (linked into corridor-sim,
# which embeds an interpreter, and into the module), and the module corridor_sim itself. Python
# and pybind11 are found at the top level, where corridor-sim sees their targets too.

add_library(corridor_python_controller STATIC python_controller.cpp python_fork_hooks.cpp)
# pybind11's types are hidden; a class holding one must be too.
set_target_properties(corridor_python_controller PROPERTIES CXX_VISIBILITY_PRESET hidden)
target_include_directories(corridor_python_controller PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corridor_python_controller PUBLIC corridor_experiment pybind11::headers
                                                        Python::Module
                                                 PRIVATE corridor_warnings)

# An interpreter inside a program that is not Python: corridor-sim and corridor-bench.
add_library(corridor_python_embedded STATIC embedded_interpreter.cpp)
set_target_properties(corridor_python_embedded PROPERTIES CXX_VISIBILITY_PRESET hidden)
target_link_libraries(corridor_python_embedded PUBLIC corridor_python_controller pybind11::embed
                                               PRIVATE corridor_warnings)

# The module is a shared object that Python's own (uninstrumented) interpreter loads: it is not
# built under the sanitizers, whose runtime must come first in the process.
if(CORRIDOR_BUILD_PYTHON_MODULE)
  pybind11_add_module(corridor_sim_core MODULE module.cpp)
  target_link_libraries(corridor_sim_core PRIVATE corridor_python_controller corridor_warnings)
  set_target_properties(corridor_sim_core PROPERTIES
    OUTPUT_NAME _core
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/corridor_sim)
  # The package's Python files beside the module, so that PYTHONPATH=build/dev/python works.
  file(GLOB corridor_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corridor_sim/*.py)
  foreach(source ${corridor_python_sources})
    get_filename_component(name ${source} NAME)
    configure_file(${source} ${CMAKE_BINARY_DIR}/python/corridor_sim/${name} COPYONLY)
  endforeach()
endif()
