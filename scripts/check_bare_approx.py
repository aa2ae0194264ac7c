#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""No bare Catch Approx(x) in the tests.

A bare Approx(x) compares with Catch's default, about 1e-5 relative (100 float epsilons): none of
the published tolerances (src/math/tolerances.hpp), and looser than all but the integrators' by
orders of magnitude. So every Approx(...) in tests/ carries .epsilon(...)
and/or .margin(...) in the same statement. Eigen's isApprox is not Catch's Approx and is not
looked at; comments and string literals are skipped.

Usage: scripts/check_bare_approx.py [REPO_ROOT]. Exit 0 when there is none, 1 otherwise.
"""
import os
import re
import sys

APPROX = re.compile(r"(?<![\w.])(?:Catch::)?Approx\s*\(")
SOURCE_ENDINGS = (".cpp", ".hpp", ".h", ".cc")


def blank_comments_and_strings(text):
    """The text with comments and string/char literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def statement_end(code, start):
    """Index of the ';' (or '{' / '}' at depth 0) that ends the statement holding start."""
    depth = 0
    for k in range(start, len(code)):
        ch = code[k]
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        elif ch in ";{}" and depth <= 0:
            return k
    return len(code)


def bare_approx(code):
    """Offsets of every Approx( whose statement names neither .epsilon( nor .margin(."""
    found = []
    for match in APPROX.finditer(code):
        rest = code[match.start():statement_end(code, match.end())]
        if not re.search(r"\.\s*(epsilon|margin)\s*\(", rest):
            found.append(match.start())
    return found


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    found = []
    for folder, dirs, names in os.walk(os.path.join(root, "tests")):
        dirs[:] = sorted(d for d in dirs if d != "corpus")  # fuzzing inputs, not code
        for name in sorted(names):
            if not name.endswith(SOURCE_ENDINGS):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8") as f:
                code = blank_comments_and_strings(f.read())
            for offset in bare_approx(code):
                line = code.count("\n", 0, offset) + 1
                found.append(f"{os.path.relpath(path, root)}:{line}: bare Approx(")
    for line in found:
        print(line)
    if found:
        print(f"check_bare_approx: {len(found)} bare Approx(; give each a named .epsilon or "
              ".margin from src/math/tolerances.hpp", file=sys.stderr)
        return 1
    print("check_bare_approx: every Approx( has an epsilon or a margin")
    return 0


if __name__ == "__main__":
    sys.exit(main())
