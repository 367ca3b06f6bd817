# A controller of your own in C++, run beside the paper's stack: a separate project that finds
# the installed corridor-sim (cmake --install build/release --prefix PREFIX, then
# cmake -S examples/cpp_controller -B build-example -DCMAKE_PREFIX_PATH=PREFIX).
cmake_minimum_required(VERSION 3.22)
project(cpp_controller LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(CorridorSim 0.1 REQUIRED)

add_executable(cpp_controller main.cpp)
target_link_libraries(cpp_controller PRIVATE CorridorSim::corridor_sim)
