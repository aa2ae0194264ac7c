#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's first command: set up, build, and run every lesson through the report generator,
# which writes each lesson's narration (.txt), results (.json) and figures (<lesson>/) to output/
# and the course report output/report/index.html. Extra arguments go to the report
# (e.g. --robot my_robot.yaml, --no-figures, --check answers.yaml).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
robomech_install_packages
robomech_build
exec "$ROBOMECH_BUILD/bin/robomech_report" --output "$ROBOMECH_ROOT/output" "$@"
