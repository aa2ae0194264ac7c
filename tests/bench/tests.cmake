# SPDX-License-Identifier: MIT
# The benchmark's peers (the KDL chain, the MJCF model) against robomech, and robomech_bench
# itself run with a tiny iteration count, so that it cannot rot.
if(TARGET robomech_bench_engines)
  robomech_add_test_area(bench robomech_bench_engines)
  if(TARGET test_bench)
    target_compile_definitions(test_bench PRIVATE
      ROBOMECH_BENCH_EXE="$<TARGET_FILE:robomech_bench>")
    add_dependencies(test_bench robomech_bench)
  endif()
  add_test(NAME "bench/robomech_bench runs with a tiny iteration count"
    COMMAND $<TARGET_FILE:robomech_bench> --calls 2 --repetitions 5
      --json ${CMAKE_CURRENT_BINARY_DIR}/bench_output.json)
endif()
