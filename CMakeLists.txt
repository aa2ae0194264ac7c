# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(robomech VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROBOMECH_BUILD_TESTS "Build the Catch2 test suite" ON)
option(ROBOMECH_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ROBOMECH_SANITIZE)
  # A second build folder (scripts/test.sh makes build-asan): the whole suite runs under both.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # With the sanitizers' instrumentation GCC 12 warns inside third-party headers (Simbody's
  # Row.h, libstdc++'s regex and function): noise only there, so these two are off in this build.
  add_compile_options(-Wno-array-bounds -Wno-maybe-uninitialized)
  # Under ASan Eigen switches to its own aligned allocator, while the uninstrumented libraries we
  # link (Orocos KDL) free Eigen objects with plain free(): glibc's and ASan's malloc are 16-byte
  # aligned on x86-64, so keep Eigen on malloc in both.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
find_package(PNG REQUIRED)
find_package(Boost 1.74 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# ---- the core: Legnani's notation, the model, kinematics, dynamics. Eigen only. ----------------
file(GLOB ROBOMECH_CORE_SOURCES CONFIGURE_DEPENDS
  src/math/*.cpp src/model/*.cpp src/kinematics/*.cpp src/velocity/*.cpp
  src/trajectory/*.cpp src/dynamics/*.cpp)
add_library(robomech_core STATIC ${ROBOMECH_CORE_SOURCES})
target_include_directories(robomech_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(robomech_core PUBLIC Eigen3::Eigen)

# ---- I/O: robot files (YAML), JSON output, atomic writes. The course robot is embedded. -------
set(ROBOMECH_EMBEDDED_ROBOT ${CMAKE_CURRENT_SOURCE_DIR}/robots/cylindrical.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ROBOMECH_EMBEDDED_ROBOT})
file(READ ${ROBOMECH_EMBEDDED_ROBOT} ROBOMECH_EMBEDDED_ROBOT_TEXT)
configure_file(src/io/embedded_robot.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_robot.cpp
  @ONLY)
file(GLOB ROBOMECH_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
add_library(robomech_io STATIC ${ROBOMECH_IO_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_robot.cpp)
target_link_libraries(robomech_io PUBLIC robomech_core PRIVATE yaml-cpp nlohmann_json::nlohmann_json
  fmt::fmt PkgConfig::MATIO)

# ---- simulation: forward dynamics integrated in time with Boost.Odeint (header-only). ----------
file(GLOB ROBOMECH_SIMULATION_SOURCES CONFIGURE_DEPENDS src/simulation/*.cpp)
add_library(robomech_simulation STATIC ${ROBOMECH_SIMULATION_SOURCES})
target_link_libraries(robomech_simulation PUBLIC robomech_core PRIVATE robomech_io Boost::headers)

# ---- the Simbody twin. Debian's Simbody is built without NDEBUG and some of its class layouts
# depend on it (platform-notes.md), so everything that includes a Simbody header is compiled with
# -UNDEBUG. The twin's public header is Eigen-only, so nothing above it sees Simbody. -----------
file(GLOB ROBOMECH_SIMBODY_SOURCES CONFIGURE_DEPENDS src/simbody/*.cpp)
add_library(robomech_simbody STATIC ${ROBOMECH_SIMBODY_SOURCES})
target_include_directories(robomech_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_options(robomech_simbody PRIVATE -UNDEBUG)
target_link_libraries(robomech_simbody PUBLIC robomech_core PRIVATE ${Simbody_LIBRARIES})

# ---- rendering: meshes loaded with assimp become Simbody decorations on the twin's bodies, and
# an OSMesa renderer draws the twin's decorations to PNG. Sees Simbody, so -UNDEBUG too. --------
file(GLOB ROBOMECH_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)
if(ROBOMECH_RENDER_SOURCES)
  add_library(robomech_render STATIC ${ROBOMECH_RENDER_SOURCES})
  target_include_directories(robomech_render SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_compile_options(robomech_render PRIVATE -UNDEBUG)
  target_link_libraries(robomech_render PUBLIC robomech_core robomech_simbody
    PRIVATE robomech_io ${Simbody_LIBRARIES} assimp::assimp PkgConfig::OSMESA PNG::PNG)
endif()

# ---- figures: CSV data and gnuplot line plots (PNG and SVG). ----------------------------------
file(GLOB ROBOMECH_FIGURES_SOURCES CONFIGURE_DEPENDS src/figures/*.cpp)
if(ROBOMECH_FIGURES_SOURCES)
  add_library(robomech_figures STATIC ${ROBOMECH_FIGURES_SOURCES})
  target_link_libraries(robomech_figures PUBLIC robomech_core robomech_io PRIVATE fmt::fmt)
endif()

# ---- what lessons share: command line, narration, cross-check tables. --------------------------
file(GLOB ROBOMECH_LESSON_SOURCES CONFIGURE_DEPENDS src/lesson/*.cpp)
add_library(robomech_lesson STATIC ${ROBOMECH_LESSON_SOURCES})
target_link_libraries(robomech_lesson PUBLIC robomech_core robomech_io robomech_simbody
  robomech_simulation fmt::fmt
  nlohmann_json::nlohmann_json)
target_link_libraries(robomech_lesson PUBLIC CLI11::CLI11)
foreach(optional robomech_render robomech_figures)
  if(TARGET ${optional})
    target_link_libraries(robomech_lesson PUBLIC ${optional})
  endif()
endforeach()

# ---- lessons: lessons/NN_topic.cpp -> lessonNN_topic ------------------------------------------
file(GLOB ROBOMECH_LESSONS CONFIGURE_DEPENDS lessons/[0-9][0-9]_*.cpp)
set(ROBOMECH_LESSON_TARGETS "")
foreach(lesson_file ${ROBOMECH_LESSONS})
  get_filename_component(stem ${lesson_file} NAME_WE)
  set(target lesson${stem})
  add_executable(${target} ${lesson_file})
  target_link_libraries(${target} PRIVATE robomech_lesson)
  list(APPEND ROBOMECH_LESSON_TARGETS ${target})
endforeach()

# ---- the course report and the answer checker, and the benchmark against Simbody, KDL and
# MuJoCo: each folder says how it is built. ------------------------------------------------------
foreach(part src/report src/bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# ---- libFuzzer targets for the file loaders (clang only; scripts/fuzz.sh builds them). -------
option(ROBOMECH_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(ROBOMECH_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()

# ---- tests ----------------------------------------------------------------------------------
if(ROBOMECH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
