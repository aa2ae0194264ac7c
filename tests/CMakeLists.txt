# SPDX-License-Identifier: MIT
# tests/ mirrors src/: one Catch2 executable per area, every TEST_CASE registered with ctest.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(robomech_test_main STATIC test_main.cpp support/random_states.cpp
  support/run_program.cpp)
target_include_directories(robomech_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robomech_test_main PUBLIC Catch2::Catch2 robomech_core robomech_io)
target_compile_definitions(robomech_test_main PUBLIC
  ROBOMECH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROBOMECH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

function(robomech_add_test_area area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target test_${area})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE robomech_test_main ${ARGN})
  # "area/": CatchAddTests drops a prefix's trailing space. --warn NoTests makes a ctest case
  # that matches no Catch test fail: a name CMake splits (a ';' or an unmatched '[' in it) would
  # otherwise pass without running anything.
  catch_discover_tests(${target} TEST_PREFIX "${area}/" EXTRA_ARGS --warn NoTests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

robomech_add_test_area(math)
robomech_add_test_area(model)
robomech_add_test_area(kinematics robomech_simbody)
robomech_add_test_area(velocity robomech_simbody)
robomech_add_test_area(trajectory)
robomech_add_test_area(dynamics robomech_simbody)
if(TARGET robomech_render)
  robomech_add_test_area(render robomech_render)
  if(TARGET test_render)
    target_include_directories(test_render SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
    target_compile_options(test_render PRIVATE -UNDEBUG)
    target_link_libraries(test_render PRIVATE ${Simbody_LIBRARIES})
  endif()
endif()
if(TARGET robomech_figures)
  robomech_add_test_area(figures robomech_figures)
endif()
robomech_add_test_area(simulation robomech_simulation robomech_simbody)
robomech_add_test_area(io nlohmann_json::nlohmann_json PkgConfig::MATIO)
robomech_add_test_area(simbody robomech_simbody)
if(TARGET test_simbody)
  # The bridge's conversions are tested on their own, so this target sees Simbody headers.
  target_include_directories(test_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_compile_options(test_simbody PRIVATE -UNDEBUG)
  target_link_libraries(test_simbody PRIVATE ${Simbody_LIBRARIES})
endif()
robomech_add_test_area(lessons nlohmann_json::nlohmann_json robomech_lesson PkgConfig::MATIO)
if(TARGET test_lessons)
  foreach(lesson ${ROBOMECH_LESSON_TARGETS})
    string(TOUPPER ${lesson} upper)
    target_compile_definitions(test_lessons PRIVATE ${upper}_EXE="$<TARGET_FILE:${lesson}>")
    add_dependencies(test_lessons ${lesson})
  endforeach()
endif()

# Areas whose libraries are optional: each adds its own tests in a tests/<area>/tests.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/report/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bench/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/hardening/tests.cmake OPTIONAL)

# Every lesson also runs on its own, as a user runs it: the exit code is non-zero when a
# cross-check against Simbody fails.
foreach(lesson ${ROBOMECH_LESSON_TARGETS})
  add_test(NAME "lesson/${lesson} runs" COMMAND $<TARGET_FILE:${lesson}>
    --json ${CMAKE_CURRENT_BINARY_DIR}/lesson_output/${lesson}.json)
endforeach()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lesson_output)
