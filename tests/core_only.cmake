# SPDX-License-Identifier: MIT
# Which test files a core-only build (-DROBOMECH_CORE_ONLY=ON) compiles. The rule is read off the
# files themselves at configure time, so it never needs a list kept by hand: a file is built when
# everything it includes is in the core, and left out when it includes anything above it.
#   - #include "x": a header of the suite (tests/x, or x next to the including file: support/,
#     trajectory/trajectory_checks.hpp, motion_fixtures.hpp) is followed, with its own includes;
#     any other quoted include must be a core layer's header (src/math/ ... src/dynamics/).
#   - #include <x>: the libraries of the layers above the core (Simbody, yaml-cpp, nlohmann,
#     fmt, CLI11, assimp, OpenGL, libpng, matio, Boost, KDL, MuJoCo) leave the file out; Eigen,
#     Catch2 and the C++ and POSIX headers do not.
# Included from tests/CMakeLists.txt, which also prints how many files each area keeps.
set(ROBOMECH_ABOVE_CORE_SYSTEM_HEADERS
  "^(Simbody|SimTK|yaml-cpp/|nlohmann/|fmt/|CLI/|assimp/|GL/|png|matio|boost/|kdl/|mujoco/)")

# robomech_includes_only_core(<file> <result variable>): TRUE or FALSE.
function(robomech_includes_only_core file result)
  get_property(seen GLOBAL PROPERTY "ROBOMECH_CORE_ONLY_VERDICT:${file}" SET)
  if(seen)
    get_property(verdict GLOBAL PROPERTY "ROBOMECH_CORE_ONLY_VERDICT:${file}")
    set(${result} ${verdict} PARENT_SCOPE)
    return()
  endif()
  # Provisionally TRUE, so that two headers of the suite that include each other end the walk.
  set_property(GLOBAL PROPERTY "ROBOMECH_CORE_ONLY_VERDICT:${file}" TRUE)
  set(verdict TRUE)
  get_filename_component(folder ${file} DIRECTORY)
  file(STRINGS ${file} include_lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  foreach(line ${include_lines})
    string(REGEX MATCH "include[ \t]*([<\"])([^>\"]+)" matched "${line}")
    set(delimiter "${CMAKE_MATCH_1}")
    set(header "${CMAKE_MATCH_2}")
    if(delimiter STREQUAL "<")
      if(header MATCHES "${ROBOMECH_ABOVE_CORE_SYSTEM_HEADERS}")
        set(verdict FALSE)
      endif()
    elseif(EXISTS ${folder}/${header} OR EXISTS ${PROJECT_SOURCE_DIR}/tests/${header})
      if(EXISTS ${folder}/${header})
        set(suite_header ${folder}/${header})
      else()
        set(suite_header ${PROJECT_SOURCE_DIR}/tests/${header})
      endif()
      robomech_includes_only_core(${suite_header} suite_header_is_core)
      if(NOT suite_header_is_core)
        set(verdict FALSE)
      endif()
    else()
      string(REGEX MATCH "^[^/]+" layer "${header}")
      if(NOT layer IN_LIST ROBOMECH_CORE_LAYERS OR NOT EXISTS ${PROJECT_SOURCE_DIR}/src/${header})
        set(verdict FALSE)
      endif()
    endif()
  endforeach()
  set_property(GLOBAL PROPERTY "ROBOMECH_CORE_ONLY_VERDICT:${file}" ${verdict})
  set(${result} ${verdict} PARENT_SCOPE)
endfunction()

# robomech_keep_core_sources(<list variable>): removes the files that include anything above the
# core from the list, in place.
function(robomech_keep_core_sources sources_variable)
  set(kept "")
  foreach(source ${${sources_variable}})
    robomech_includes_only_core(${source} is_core)
    if(is_core)
      list(APPEND kept ${source})
    endif()
  endforeach()
  set(${sources_variable} ${kept} PARENT_SCOPE)
endfunction()
