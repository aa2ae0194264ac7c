#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer: configures build-asan/
# with -DROBOMECH_SANITIZE=ON (RelWithDebInfo without NDEBUG, -O2 -g1: optimised enough for the
# numeric tests to run in minutes, line tables enough for the reports' stack traces, Eigen's and
# our assertions kept on), builds everything and runs ctest. Every sanitizer report, also one from a lesson a test runs as a child process, is written
# to build-asan/sanitizer-logs/ and fails the run. Leaks inside third-party libraries (Mesa's
# llvmpipe, Simbody) are suppressed in scripts/lsan.supp, never one in robomech's own code.
# The tests that build, install or read the sources rather than run robomech's code (architecture/,
# install/, habits/) are left out: the first ctest run of scripts/test.sh has run them, and under
# the sanitizer they would only rebuild the same things slower. So is the gallery (gallery/: the
# report on every robot file), which runs the lessons' code paths the lesson tests run here,
# once per robot, and would cost several minutes of CI's budget. Four cases that repeat under the
# sanitizer what cheaper cases there already cover are left out too (about 290 of its 1290
# CPU-seconds): the symbolic chains and Jacobians of random robots (the same symbolic code as the
# course robot's symbolic tests, on more and larger chains), the width of every lesson's default
# output (the lesson tests run every lesson), and the interrupted report (the interrupted
# lesson 7 runs the same signal handling and staging).
# The benchmark's counting build (-DROBOMECH_BENCH_COUNTING=OFF: src/bench/counting/, the core
# compiled a second time with a counting scalar) is left out as well: about two minutes of
# compiling at -j2 for code the Release run's tests have already checked against the library.
# Usage: bash scripts/sanitize.sh [ctest arguments, e.g. -R lesson]
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ROBOMECH_ASAN_BUILD:-$root/build-asan}"
jobs="$(nproc 2>/dev/null || echo 2)"
start=$(date +%s)

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" -DROBOMECH_SANITIZE=ON \
    -DROBOMECH_BENCH_COUNTING=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$jobs"
built=$(date +%s)

logs="$build/sanitizer-logs"
rm -rf "$logs"
mkdir -p "$logs"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_init_order=1:log_path=$logs/asan"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$logs/ubsan"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
excluded='^(architecture|install|habits|gallery)/'
excluded+='|^symbolic/random chains in both conventions|^symbolic/the symbolic Jacobian equals'
excluded+="|^lessons/No line of any lesson's default output|^hardening/an interrupted report"
status=0
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 1500 \
    -E "$excluded" "$@" || status=$?
finished=$(date +%s)

if compgen -G "$logs/*" >/dev/null; then
    echo "sanitize.sh: sanitizer reports (in $logs):"
    for report in "$logs"/*; do
        echo "==== $report"
        head -n 80 "$report"
    done
    status=1
fi
echo "sanitize.sh: build $((built - start)) s, tests $((finished - built)) s"
exit "$status"
