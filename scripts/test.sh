#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's second command, and what CI runs: set up, build, run the whole test suite through
# ctest, then 60 s of libFuzzer per file loader (build-fuzz/, scripts/fuzz.sh), then the whole
# suite again under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/,
# scripts/sanitize.sh; about 35 min to build on a 2-core machine). ROBOMECH_TEST_QUICK=1 stops
# after the first ctest run. Extra arguments go to the first ctest run (e.g. -R lesson).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
robomech_install_packages
robomech_build
ctest --test-dir "$ROBOMECH_BUILD" --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" "$@"
if [ "${ROBOMECH_TEST_QUICK:-0}" = "1" ]; then
    exit 0
fi
bash "$ROBOMECH_ROOT/scripts/fuzz.sh" "${ROBOMECH_FUZZ_SECONDS:-60}"
bash "$ROBOMECH_ROOT/scripts/sanitize.sh"
