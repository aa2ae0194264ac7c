# SPDX-License-Identifier: MIT
# The hardening tests: the bad-input catalogue run through the real lesson programs,
# outputs that are never half-written, byte-identical outputs across runs. docs/bad-input.md lists
# each case with the test that checks it. Included from tests/CMakeLists.txt.
robomech_add_test_area(hardening robomech_simulation robomech_lesson nlohmann_json::nlohmann_json)
if(TARGET test_hardening)
  foreach(lesson ${ROBOMECH_LESSON_TARGETS})
    string(TOUPPER ${lesson} upper)
    target_compile_definitions(test_hardening PRIVATE ${upper}_EXE="$<TARGET_FILE:${lesson}>")
    add_dependencies(test_hardening ${lesson})
  endforeach()
endif()
