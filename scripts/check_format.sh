#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Lists the C++ files under src/, lessons/ and tests/ that clang-format (Debian's clang-format
# package, with the repository's .clang-format) would change, and exits 1 if there is any; 0 when
# every file is formatted. Nothing is rewritten: `clang-format -i FILE` formats one.
# Usage: scripts/check_format.sh [FILE...]  (default: every *.cpp / *.hpp / *.cpp.in tracked there)
set -euo pipefail

ROBOMECH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CLANG_FORMAT="${CLANG_FORMAT:-clang-format}"
if ! command -v "$CLANG_FORMAT" >/dev/null; then
    echo "check_format: $CLANG_FORMAT not found (apt-get install clang-format)" >&2
    exit 2
fi

cd "$ROBOMECH_ROOT"
if [ $# -gt 0 ]; then
    files=("$@")
else
    mapfile -t files < <(git ls-files --cached --others --exclude-standard -- \
        'src/*.cpp' 'src/*.hpp' 'src/*.cpp.in' 'lessons/*.cpp' 'lessons/*.hpp' \
        'tests/*.cpp' 'tests/*.hpp')
fi

unformatted=0
for file in "${files[@]}"; do
    # --style=file reads .clang-format from the file's folder upwards, i.e. the repository's;
    # a .cpp.in is C++ with @VARIABLES@, so it is told its language.
    if ! "$CLANG_FORMAT" --style=file --assume-filename="${file%.in}" < "$file" \
            | cmp -s - "$file"; then
        echo "$file"
        unformatted=$((unformatted + 1))
    fi
done
if [ "$unformatted" -gt 0 ]; then
    echo "check_format: $unformatted of ${#files[@]} files differ from clang-format" >&2
    exit 1
fi
echo "check_format: all ${#files[@]} files are formatted"
