cmake_minimum_required(VERSION 3.22)
project(corridor_sim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CORRIDOR_WERROR "Treat compiler warnings as errors" OFF)
option(CORRIDOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CORRIDOR_SANITIZE_THREAD "Build with ThreadSanitizer (tools/tsan.sh)" OFF)
option(CORRIDOR_FUZZ "Build the libFuzzer targets (YAML loaders, journal) with clang (tools/fuzz.sh)" OFF)
option(CORRIDOR_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CORRIDOR_BUILD_BENCHMARKS "Build corridor-bench (Google Benchmark)" ON)
if(CORRIDOR_SANITIZE OR CORRIDOR_SANITIZE_THREAD OR CORRIDOR_FUZZ)
  set(corridor_python_module_default OFF)
else()
  set(corridor_python_module_default ON)
endif()
option(CORRIDOR_BUILD_PYTHON_MODULE "Build the Python module corridor_sim (not under sanitizers)"
       ${corridor_python_module_default})

# The Python module links every library into one shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/CorridorWarnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian's python3 is the one with Debian's numpy and pandas (a pyenv python first on PATH has
# neither).
set(PYBIND11_FINDPYTHON ON)
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
find_package(pybind11 2.6 CONFIG REQUIRED)

add_subdirectory(nav)
add_subdirectory(sensors)
add_subdirectory(sim)
add_subdirectory(python)
add_subdirectory(tools)
include(cmake/CorridorInstall.cmake)

if(CORRIDOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CORRIDOR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
