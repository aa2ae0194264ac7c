# SPDX-License-Identifier: MIT
# Run by ctest (cmake -P): installs the build into a scratch prefix, configures and builds
# examples/install_example against that prefix alone, and runs it. The README shows that program,
# so this is what a user of the installed package does.
#   -DBUILD_DIR=<robomech's build> -DEXAMPLE_DIR=<examples/install_example> -DSCRATCH=<folder>
#   -DREADME=<README.md> [-DCXX_COMPILER=...] [-DCXX_LAUNCHER=ccache] [-DJOBS=2]
foreach(required BUILD_DIR EXAMPLE_DIR SCRATCH README)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "build_installed_example.cmake: -D${required}=... is required")
  endif()
endforeach()
if(NOT DEFINED JOBS)
  set(JOBS 2)
endif()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: done")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# The README shows the example's main.cpp verbatim: what is tested is what a reader copies.
file(READ ${EXAMPLE_DIR}/main.cpp example_source)
file(READ ${README} readme)
string(FIND "${readme}" "```cpp\n${example_source}```" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md does not show ${EXAMPLE_DIR}/main.cpp as it is: copy the file "
    "into the README's \"Use robomech from your own CMake project\" section")
endif()

# A fresh prefix and example build each time: nothing from an earlier run can stand in.
set(prefix ${SCRATCH}/prefix)
set(example_build ${SCRATCH}/example_build)
file(REMOVE_RECURSE ${SCRATCH})
run_step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

set(configure_arguments -S ${EXAMPLE_DIR} -B ${example_build} -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_PREFIX_PATH=${prefix})
if(CXX_COMPILER)
  list(APPEND configure_arguments -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(CXX_LAUNCHER)
  list(APPEND configure_arguments -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
run_step("configure the example" ${CMAKE_COMMAND} ${configure_arguments})
run_step("build the example" ${CMAKE_COMMAND} --build ${example_build} -j ${JOBS})
run_step("run the example" ${example_build}/install_example)
message("${step_output}")
