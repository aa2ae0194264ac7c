#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's second command: set up, build, run the whole test suite through ctest, then
# 60 s of libFuzzer per file loader (build-fuzz/, scripts/fuzz.sh). ROBOMECH_TEST_QUICK=1 stops
# after the ctest run. The suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (scripts/sanitize.sh) is not part of it yet: it still reports in the KDL peer of the benchmark
# and in one velocity test (issue 10's notes).
# Extra arguments go to the first ctest run (e.g. -R lesson).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
robomech_install_packages
robomech_build
ctest --test-dir "$ROBOMECH_BUILD" --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" "$@"
if [ "${ROBOMECH_TEST_QUICK:-0}" = "1" ]; then
    exit 0
fi
bash "$ROBOMECH_ROOT/scripts/fuzz.sh" "${ROBOMECH_FUZZ_SECONDS:-60}"
