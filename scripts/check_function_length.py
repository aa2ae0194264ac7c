#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Lists the functions in src/ and lessons/ longer than a limit (80 lines by default).

A function is a definition whose body opens with '{' at the end of a line that starts at the
file's top level or one indent in (a member defined in a class), and closes with the matching '}'.
Lambdas and blocks inside a function count towards it. Tables of data (an initialiser list, a
struct array) are not functions and are not counted. Exit 1 when a function is over the limit.
Usage: scripts/check_function_length.py [--limit N] [--summary]
"""
import argparse
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SIGNATURE = re.compile(r"^( {0,4})[A-Za-z_][\w:<>,&*\s~]*\([^;]*\)\s*(const)?\s*(override)?\s*\{\s*$")


def long_functions(path, limit):
    lines = path.read_text(encoding="utf-8").splitlines()
    found = []
    k = 0
    while k < len(lines):
        line = lines[k]
        start = k
        # A signature may span lines: join until the '{' that ends it.
        if re.match(r"^ {0,4}[A-Za-z_]", line) and not line.rstrip().endswith(";"):
            joined, j = line, k
            while not joined.rstrip().endswith("{") and j + 1 < len(lines) and j - k < 6:
                if joined.rstrip().endswith(";") or joined.rstrip().endswith("}"):
                    break
                j += 1
                joined += " " + lines[j].strip()
            if SIGNATURE.match(joined) and not re.match(r"^\s*(namespace|struct|class|enum|if|for|while|switch)\b", joined):
                depth, m = 0, k
                for m in range(k, len(lines)):
                    depth += lines[m].count("{") - lines[m].count("}")
                    if m >= j and depth == 0:
                        break
                length = m - start + 1
                if length > limit:
                    name = re.search(r"([\w:~]+)\s*\(", joined)
                    found.append((length, start + 1, name.group(1) if name else "?"))
                k = m + 1
                continue
        k += 1
    return found


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--limit", type=int, default=80)
    args = parser.parse_args()
    over = []
    for folder in ("src", "lessons"):
        for path in sorted((ROOT / folder).rglob("*.cpp")):
            for length, line, name in long_functions(path, args.limit):
                over.append((length, f"{path.relative_to(ROOT)}:{line}: {name}"))
    for length, where in sorted(over, reverse=True):
        print(f"{where}: {length} lines")
    print(f"check_function_length: {len(over)} function(s) over {args.limit} lines")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
