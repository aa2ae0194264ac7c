#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's second command: set up, build, and run the whole test suite through ctest.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
robomech_install_packages
robomech_build
ctest --test-dir "$ROBOMECH_BUILD" --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" "$@"
