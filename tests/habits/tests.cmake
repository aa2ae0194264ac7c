# SPDX-License-Identifier: MIT
# Habits the repository keeps, checked on its text (nothing to build): every file path named in a
# comment or a document exists (scripts/check_paths.py), no comment or document cites an issue
# number (scripts/check_issue_references.py), no test compares with a bare Catch Approx(x)
# (scripts/check_bare_approx.py), no function body in src/ or lessons/ runs over 80 lines
# (scripts/check_function_length.py), and every C++ file is as clang-format writes it
# (scripts/check_format.sh, the repository's .clang-format). Included from tests/CMakeLists.txt.
find_program(ROBOMECH_PYTHON3 python3 REQUIRED)
add_test(NAME "habits/every file path named in comments and docs exists"
  COMMAND ${ROBOMECH_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_paths.py ${PROJECT_SOURCE_DIR})
add_test(NAME "habits/no issue numbers in code, tests or docs"
  COMMAND ${ROBOMECH_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_issue_references.py
    ${PROJECT_SOURCE_DIR})
add_test(NAME "habits/no bare Approx in the tests"
  COMMAND ${ROBOMECH_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_bare_approx.py
    ${PROJECT_SOURCE_DIR})
add_test(NAME "habits/no function over 80 lines in src or lessons"
  COMMAND ${ROBOMECH_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check_function_length.py)
add_test(NAME "habits/every C++ file is formatted by clang-format"
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
