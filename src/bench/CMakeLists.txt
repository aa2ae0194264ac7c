# SPDX-License-Identifier: MIT
# robomech_bench: robomech against the Simbody twin and, when CMake finds them, Orocos KDL
# (liborocos-kdl-dev) and MuJoCo (libmujoco-dev: headers and libmujoco.so, no CMake package).
# The engines live in a library so that tests/bench can check the KDL chain and the MJCF model
# (written by io/mjcf_writer, robomech_convert's writer too).
find_package(orocos_kdl QUIET)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)

set(sources engine.cpp bench_robots.cpp agreement.cpp measurement.cpp report.cpp
  robomech_engine.cpp simbody_engine.cpp)
# The count of floating-point operations per operation (operation_counts.hpp): the core's files
# compiled a second time with a counting scalar (counting/CMakeLists.txt). scripts/sanitize.sh
# turns it off: the counts are the same under the sanitizers, and its build would add minutes.
option(ROBOMECH_BENCH_COUNTING "Count the benchmark's floating-point operations" ON)
if(ROBOMECH_BENCH_COUNTING)
  add_subdirectory(counting)
  list(APPEND sources operation_counts.cpp)
endif()
if(orocos_kdl_FOUND)
  list(APPEND sources kdl_chain.cpp kdl_engine.cpp)
endif()
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  set(ROBOMECH_BENCH_HAVE_MUJOCO ON)
  list(APPEND sources mujoco_engine.cpp)
endif()

add_library(robomech_bench_engines STATIC ${sources})
target_include_directories(robomech_bench_engines PUBLIC ${ROBOMECH_LAYER_VIEWS}/bench)
target_link_libraries(robomech_bench_engines PUBLIC robomech_core robomech_io robomech_simbody
  nlohmann_json::nlohmann_json PRIVATE fmt::fmt ${Simbody_LIBRARIES})
# The Simbody engine reads the twin's SimTK state: Simbody headers, so -UNDEBUG (docs/platform.md).
set_source_files_properties(simbody_engine.cpp PROPERTIES COMPILE_OPTIONS -UNDEBUG)
target_include_directories(robomech_bench_engines SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
if(ROBOMECH_BENCH_COUNTING)
  target_compile_definitions(robomech_bench_engines PUBLIC ROBOMECH_BENCH_HAVE_COUNTING)
  target_link_libraries(robomech_bench_engines PUBLIC robomech_counting)
endif()
if(orocos_kdl_FOUND)
  target_compile_definitions(robomech_bench_engines PUBLIC ROBOMECH_BENCH_HAVE_KDL)
  target_include_directories(robomech_bench_engines SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(robomech_bench_engines PUBLIC ${orocos_kdl_LIBRARIES})
endif()
if(ROBOMECH_BENCH_HAVE_MUJOCO)
  target_compile_definitions(robomech_bench_engines PUBLIC ROBOMECH_BENCH_HAVE_MUJOCO)
  target_include_directories(robomech_bench_engines SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(robomech_bench_engines PUBLIC ${MUJOCO_LIBRARY})
endif()

add_executable(robomech_bench bench_main.cpp)
target_link_libraries(robomech_bench PRIVATE robomech_bench_engines robomech_io CLI11::CLI11)
