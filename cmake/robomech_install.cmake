# SPDX-License-Identifier: MIT
# Installs robomech as a CMake package (included from the top CMakeLists.txt after every layer is
# defined). What goes where, under the prefix P of `cmake --install build --prefix P`:
#   P/include/robomech/<layer>/*.hpp      the headers, included as "<layer>/<file>.hpp"
#   P/lib/librobomech_<layer>.a           one static library per layer
#   P/lib/cmake/robomech/                 robomechConfig.cmake, its version file, the targets
#   P/share/robomech/robots, meshes       the robot files and the course robot's meshes
include(CMakePackageConfigHelpers)
set(ROBOMECH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/robomech)

# robomech::robomech: every layer the build defined (the six of the core alone with
# ROBOMECH_CORE_ONLY), for a program that wants the whole library.
get_property(ROBOMECH_INSTALLED_LAYERS GLOBAL PROPERTY ROBOMECH_LAYERS)
add_library(robomech_everything INTERFACE)
add_library(robomech::robomech ALIAS robomech_everything)
set_target_properties(robomech_everything PROPERTIES EXPORT_NAME robomech)
target_link_libraries(robomech_everything INTERFACE ${ROBOMECH_INSTALLED_LAYERS})

# Every layer with its headers, and the interface targets that gather them.
install(TARGETS ${ROBOMECH_INSTALLED_LAYERS} robomech_core robomech_everything
  EXPORT robomechTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(target ${ROBOMECH_INSTALLED_LAYERS})
  string(REPLACE "robomech_" "" layer ${target})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${layer}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/robomech/${layer} FILES_MATCHING PATTERN "*.hpp")
endforeach()

# The course robot is compiled into robomech_io and finds its meshes in the source tree it was
# built from; these copies let a program load robots/cylindrical.yaml without that tree.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots DESTINATION ${CMAKE_INSTALL_DATADIR}/robomech)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/meshes DESTINATION ${CMAKE_INSTALL_DATADIR}/robomech
  FILES_MATCHING PATTERN "*.obj" PATTERN generator EXCLUDE)

# The imported targets robomech::<layer>, robomech::core and robomech::robomech, and the config
# that finds what the static libraries link before it defines them.
install(EXPORT robomechTargets NAMESPACE robomech:: DESTINATION ${ROBOMECH_INSTALL_CMAKEDIR})
set(ROBOMECH_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/robomech)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/robomechConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/robomechConfig.cmake
  INSTALL_DESTINATION ${ROBOMECH_INSTALL_CMAKEDIR}
  PATH_VARS ROBOMECH_DATA_INSTALL_DIR)
# 0.x: a new minor version may change the interface, so only the same minor version matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/robomechConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/robomechConfig.cmake
  ${PROJECT_BINARY_DIR}/package/robomechConfigVersion.cmake
  DESTINATION ${ROBOMECH_INSTALL_CMAKEDIR})
