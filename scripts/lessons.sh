#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's first command: set up, build, and run every lesson on the course robot, writing
# each lesson's narration (.txt) and results (.json) to output/. Extra arguments are passed to
# every lesson (e.g. --robot my_robot.yaml).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
robomech_install_packages
robomech_build

output="$ROBOMECH_ROOT/output"
mkdir -p "$output"
failed=0
for lesson in "$ROBOMECH_BUILD"/bin/lesson*; do
    name="$(basename "$lesson")"
    if "$lesson" --json "$output/$name.json" "$@" > "$output/$name.txt"; then
        echo "robomech: $name ok -> output/$name.txt, output/$name.json"
    else
        echo "robomech: $name FAILED (exit $?), see output/$name.txt" >&2
        failed=1
    fi
done
exit $failed
