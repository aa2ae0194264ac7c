# SPDX-License-Identifier: MIT
# The installed package works for another project: the README's example (examples/
# install_example) is built against a scratch install of this build and run. Included from
# tests/CMakeLists.txt. A few seconds (one file to compile). Not under the sanitizers: the
# package does not depend on them, and the example would have to be built with their flags.
if(ROBOMECH_SANITIZE)
  return()
endif()
set(ROBOMECH_EXAMPLE_ARGUMENTS -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/install_example
  -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/install_example -DREADME=${PROJECT_SOURCE_DIR}/README.md
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER})
# The compiler launcher of this build (ccache, from the cache or the environment) serves the
# example too.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND ROBOMECH_EXAMPLE_ARGUMENTS -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
add_test(NAME "install/the README example builds against the installed package"
  COMMAND ${CMAKE_COMMAND} ${ROBOMECH_EXAMPLE_ARGUMENTS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/build_installed_example.cmake)
set_tests_properties("install/the README example builds against the installed package"
  PROPERTIES TIMEOUT 600)
