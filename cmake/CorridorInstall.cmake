# `cmake --install`: corridor-sim, one shared library of the simulator with its headers and a
# CMake package (find_package(CorridorSim)), the worlds and scenarios, and the Python module.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
find_package(nlohmann_json 3 REQUIRED)

set(CORRIDOR_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/corridor-sim)
set(CORRIDOR_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/corridor-sim)
set(CORRIDOR_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/CorridorSim)

# The simulator's static libraries' objects in one shared library; linking the libraries too
# brings their own dependencies (Bullet, Embree, PCL, yaml-cpp, libpng), private to it, and adds
# no object twice (an archive member is taken only for a symbol still missing).
set(corridor_installed_libraries corridor_experiment corridor_casting corridor_physics
    corridor_spec corridor_io corridor_file_io corridor_geometry corridor_sensors corridor_nav)
set(corridor_installed_objects)
foreach(library ${corridor_installed_libraries})
  list(APPEND corridor_installed_objects $<TARGET_OBJECTS:${library}>)
endforeach()
add_library(corridor_sim_library SHARED ${corridor_installed_objects})
target_link_libraries(corridor_sim_library
  PRIVATE ${corridor_installed_libraries}
  INTERFACE Eigen3::Eigen nlohmann_json::nlohmann_json)
target_include_directories(corridor_sim_library
  INTERFACE $<INSTALL_INTERFACE:${CORRIDOR_INSTALL_INCLUDEDIR}>)
set_target_properties(corridor_sim_library PROPERTIES
  OUTPUT_NAME corridor-sim EXPORT_NAME corridor_sim VERSION ${PROJECT_VERSION} SOVERSION 0)

install(TARGETS corridor_sim_library EXPORT CorridorSimTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS corridor-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY nav sensors DESTINATION ${CORRIDOR_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
foreach(part spec physics casting io experiment geometry)
  install(DIRECTORY sim/${part} DESTINATION ${CORRIDOR_INSTALL_INCLUDEDIR}/sim
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(DIRECTORY worlds scenarios DESTINATION ${CORRIDOR_INSTALL_DATADIR})
install(EXPORT CorridorSimTargets NAMESPACE CorridorSim:: DESTINATION ${CORRIDOR_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/CorridorSimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CorridorSimConfig.cmake
  INSTALL_DESTINATION ${CORRIDOR_INSTALL_CMAKEDIR}
  PATH_VARS CORRIDOR_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CorridorSimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CorridorSimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CorridorSimConfigVersion.cmake
        DESTINATION ${CORRIDOR_INSTALL_CMAKEDIR})

if(CORRIDOR_BUILD_PYTHON_MODULE)
  set(corridor_python_dir
      ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
  install(TARGETS corridor_sim_core LIBRARY DESTINATION ${corridor_python_dir}/corridor_sim)
  install(DIRECTORY python/corridor_sim DESTINATION ${corridor_python_dir}
          FILES_MATCHING PATTERN "*.py")
endif()
