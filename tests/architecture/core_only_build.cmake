# SPDX-License-Identifier: MIT
# Run by ctest (cmake -P): configures robomech with -DROBOMECH_CORE_ONLY=ON in a scratch folder,
# with every package above the core disabled (a find_package of one of them then fails the
# configure), builds it and runs its ctest. About 15 s on 2 cores with a warm ccache, about
# 4 min without one.
#   -DSOURCE_DIR=<robomech> -DSCRATCH=<folder> [-DCXX_COMPILER=...] [-DCXX_LAUNCHER=ccache]
#   [-DJOBS=2]
foreach(required SOURCE_DIR SCRATCH)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "core_only_build.cmake: -D${required}=... is required")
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

# Everything the layers above the core look for.
set(arguments -S ${SOURCE_DIR} -B ${SCRATCH} -DCMAKE_BUILD_TYPE=Release -DROBOMECH_CORE_ONLY=ON)
foreach(package Simbody yaml-cpp nlohmann_json fmt CLI11 assimp PkgConfig PNG Boost orocos_kdl)
  list(APPEND arguments -DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON)
endforeach()
if(CXX_COMPILER)
  list(APPEND arguments -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(CXX_LAUNCHER)
  list(APPEND arguments -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()

# A fresh configure each time (the object files come back from ccache when it is there).
file(REMOVE_RECURSE ${SCRATCH})
run_step("configure the core alone" ${CMAKE_COMMAND} ${arguments})
message("${step_output}")
run_step("build the core and its tests" ${CMAKE_COMMAND} --build ${SCRATCH} -j ${JOBS})
run_step("ctest in the core-only build" ${CMAKE_CTEST_COMMAND} --test-dir ${SCRATCH} -j ${JOBS}
  --output-on-failure)
message("${step_output}")
