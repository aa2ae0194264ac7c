#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""No "issue N" in the code, tests, documents or scripts.

An issue number means nothing to a reader of the repository (the tracker is not part of it), so
a comment or a document says what the requirement is instead: "published in the README",
"required: the joint that sets T reaches a limit". Lists every "issue 7", "issues 3-5",
"issue #12" in src/, lessons/, tests/, docs/, examples/, scripts/, README.md and CMakeLists.txt.

Usage: scripts/check_issue_references.py [REPO_ROOT]. Exit 0 when there is none, 1 otherwise.
"""
import os
import re
import sys

SCANNED = ("src", "lessons", "tests", "docs", "examples", "scripts", "README.md", "CMakeLists.txt")
ISSUE_NUMBER = re.compile(r"\bissues?\s*#?\d+", re.IGNORECASE)
THIS_FILE = os.path.abspath(__file__)


def files_under(root):
    for entry in SCANNED:
        path = os.path.join(root, entry)
        if os.path.isfile(path):
            yield path
        for folder, dirs, names in os.walk(path):
            dirs[:] = [d for d in dirs if d != "corpus"]  # fuzzing inputs, not text
            for name in names:
                yield os.path.join(folder, name)


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(THIS_FILE), ".."))
    found = []
    for path in files_under(root):
        if os.path.abspath(path) == THIS_FILE:
            continue
        try:
            with open(path, encoding="utf-8") as f:
                lines = f.read().split("\n")
        except UnicodeDecodeError:
            continue  # a picture or another binary file
        for number, line in enumerate(lines, 1):
            for match in ISSUE_NUMBER.finditer(line):
                found.append(f"{os.path.relpath(path, root)}:{number}: {match.group(0)}")
    for line in found:
        print(line)
    if found:
        print(f"check_issue_references: {len(found)} issue number(s); say what they mean instead",
              file=sys.stderr)
        return 1
    print("check_issue_references: no issue numbers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
