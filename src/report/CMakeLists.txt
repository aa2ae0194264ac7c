# SPDX-License-Identifier: MIT
# The course report (output/report/index.html) and the answer checker (--check): the executable
# robomech_report runs every lesson beside it in bin/ and turns their JSON into one page.

# The answers-file reader alone (core + io + yaml-cpp), so a fuzz target can link just it.
add_library(robomech_answers STATIC answers_file.cpp)
target_include_directories(robomech_answers PUBLIC ${ROBOMECH_LAYER_VIEWS}/report)
target_link_libraries(robomech_answers PUBLIC robomech_core robomech_io PRIVATE yaml-cpp fmt::fmt)

file(GLOB ROBOMECH_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM ROBOMECH_REPORT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/answers_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/robomech_report_main.cpp)
add_library(robomech_report_library STATIC ${ROBOMECH_REPORT_SOURCES})
target_link_libraries(robomech_report_library PUBLIC robomech_answers robomech_core robomech_io
  nlohmann_json::nlohmann_json PRIVATE robomech_lesson fmt::fmt)

# KaTeX (Debian's libjs-katex) renders the lessons' symbolic forms; the report copies it beside
# the page (report_math.hpp), so the page needs no network.
find_path(ROBOMECH_KATEX_DIR katex.min.js PATHS /usr/share/javascript/katex NO_DEFAULT_PATH)
if(ROBOMECH_KATEX_DIR)
  target_compile_definitions(robomech_report_library PRIVATE
    ROBOMECH_KATEX_DIR="${ROBOMECH_KATEX_DIR}")
endif()

add_executable(robomech_report robomech_report_main.cpp)
target_link_libraries(robomech_report PRIVATE robomech_report_library robomech_io fmt::fmt
  CLI11::CLI11)
# The report runs the lessons, so building it builds them.
add_dependencies(robomech_report ${ROBOMECH_LESSON_TARGETS})
