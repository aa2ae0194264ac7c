#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Shared by scripts/lessons.sh and scripts/test.sh: install the missing Debian packages
# (non-interactive, idempotent: nothing is downloaded when everything is there), then configure
# and build robomech in build/ (Release). Sourced, not run.
set -euo pipefail

ROBOMECH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ROBOMECH_BUILD="${ROBOMECH_BUILD:-$ROBOMECH_ROOT/build}"

robomech_install_packages() {
    local wanted=() missing=()
    mapfile -t wanted < <(grep -v '^\s*#' "$ROBOMECH_ROOT/scripts/packages.txt" | grep -v '^\s*$')
    for package in "${wanted[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$package")
        fi
    done
    if [ ${#missing[@]} -eq 0 ]; then
        echo "robomech: all ${#wanted[@]} packages are installed."
        return
    fi
    echo "robomech: installing ${missing[*]}"
    local sudo=""
    if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
    export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get update -qq
    $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

robomech_build() {
    local jobs
    jobs="$(nproc 2>/dev/null || echo 2)"
    cmake -S "$ROBOMECH_ROOT" -B "$ROBOMECH_BUILD" -DCMAKE_BUILD_TYPE=Release
    cmake --build "$ROBOMECH_BUILD" -j "$jobs"
}
