#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Every repository file named in a comment or a document exists.

Reads the comments of the C++ files in src/, lessons/, tests/, examples/ and meshes/, and the
whole of docs/, README.md, scripts/, robots/ and the CMake files, for things that look like
repository paths, and lists the ones that name nothing:

  - a path with a folder: `src/model/dh.hpp`, `tests/io/robot_file_test.cpp`, `docs/notation.md`,
    `simbody/twin_internals.hpp` (as an #include writes it), `platform.md` in a Markdown link;
  - a bare file name with a source or document extension: `dh.cpp`, `performance.md`;
  - an absolute path outside the system folders: the repository must not point outside itself.

A path with a folder resolves against the repository root, src/ (where #include paths start),
tests/ (where the suite's own includes start) or the folder of the file that names it. A bare
file name resolves when some file of the repository has that name, or is the template of it
(`embedded_robot.cpp`, generated from `embedded_robot.cpp.in`). Not checked, because they
name no repository file: string literals in C++ (test inputs, messages), what the build or a
program writes (build/, output/), third-party headers (`.h`; the project's are `.hpp`), paths
with placeholders (`<layer>`, `NN_topic.cpp`, `DIR/x.txt`) and a path quoted in an example
message as FILE:LINE: (`robots/arm.yaml:16: field ...`).

Usage: scripts/check_paths.py [REPO_ROOT]. Exit 0 when every path resolves, 1 otherwise (each
miss printed as FILE:LINE: PATH).
"""
import os
import re
import subprocess
import sys

SCANNED_FOLDERS = ("src", "lessons", "tests", "docs", "examples", "scripts", "robots", "meshes",
                   ".ci")
SCANNED_TOP_FILES = ("README.md", "CMakeLists.txt")
CPP_SUFFIXES = (".cpp", ".hpp", ".cpp.in")
TEXT_SUFFIXES = (".md", ".py", ".sh", ".cmake", ".txt", ".yaml", "/run")
# The extensions of files a reader would look up in the repository. Pictures, data and outputs
# (.png, .json, .csv, .mat, .mp4) are written by programs.
CHECKED_EXTENSIONS = ("cpp", "hpp", "md", "py", "sh", "cmake", "in", "txt", "yaml", "supp",
                      "dict")
BARE_EXTENSIONS = ("cpp", "hpp", "md", "py", "sh", "cmake", "in", "supp")
# Where programs write: not the repository.
GENERATED_PREFIXES = ("build/", "build-asan/", "build-fuzz/", "output/", "layer_views/",
                      "generated/", "bin/")
# Absolute paths that may be named (the system's); any other absolute path is a miss.
SYSTEM_PREFIXES = ("/usr/", "/etc/", "/tmp/", "/dev/", "/proc/", "/opt/")

EXTENSION = r"\.(?:%s)\b" % "|".join(CHECKED_EXTENSIONS)
# Segments of letters, digits, '_', '-', '.' joined by '/', ending in a checked extension; not
# the tail of a longer token (a URL, ${VAR}/x, $(dirname ...)/x, <layer>/x). A FILE:LINE: after
# it marks a quoted message.
PATH = re.compile(r"(?<![\w./<>{})*$@:-])((?:\.{1,2}/|/)?(?:[\w.-]+/)*[\w-][\w.-]*" +
                  EXTENSION + r")(?![\w/])(:\d+:)?")
# NN (a lesson number), an upper-case folder (DIR/), /abs/ (an absolute folder in a message).
PLACEHOLDER = re.compile(r"NN|(?:^|/)[A-Z]+(?:/|$)|^/abs/")


def repository_files(root):
    """The files git tracks or would track (without git: every file outside .git and build/)."""
    try:
        listed = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others",
                                 "--exclude-standard"], check=True,
                                capture_output=True, text=True).stdout.split("\n")
        # A tracked file deleted in the work tree is not a file of the repository any more.
        return {f for f in listed if f and os.path.exists(os.path.join(root, f))}
    except (OSError, subprocess.CalledProcessError):
        found = set()
        for folder, dirs, names in os.walk(root):
            dirs[:] = [d for d in dirs if not d.startswith((".git", "build"))]
            for name in names:
                found.add(os.path.relpath(os.path.join(folder, name), root))
        return found


def scanned_files(files):
    for path in sorted(files):
        if path in SCANNED_TOP_FILES:
            yield path
        elif path.startswith(tuple(f + "/" for f in SCANNED_FOLDERS)) and \
                path.endswith(CPP_SUFFIXES + TEXT_SUFFIXES):
            yield path


def cpp_comments(text):
    """The text of a C++ file with everything outside comments blanked (line breaks kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        if text.startswith("//", i):
            end = text.find("\n", i)
            end = n if end < 0 else end
            out.append(text[i:end])
            i = end
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(text[i:end])
            i = end
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or
                                                           text[i - 1] == "_")):
            open_paren = text.find("(", i)
            delimiter = ")" + text[i + 2:open_paren] + '"'
            end = text.find(delimiter, open_paren)
            end = n if end < 0 else end + len(delimiter)
            out.append("\n" * text.count("\n", i, end))
            i = end
        elif text[i] in "\"'":
            quote, j = text[i], i + 1
            while j < n and text[j] != quote and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" ")
            i = j + 1
        else:
            out.append(text[i] if text[i] == "\n" else " ")
            i += 1
    return "".join(out)


def resolves(candidate, naming_file, root, files, basenames, folders):
    if candidate.startswith("/"):
        return False
    if "/" not in candidate:
        return candidate in basenames or candidate + ".in" in basenames
    for start in ("", "src/", "tests/", os.path.dirname(naming_file) + "/"):
        path = os.path.normpath(start + candidate)
        if path.startswith(".."):
            continue
        if path in files or path in folders or os.path.exists(os.path.join(root, path)):
            return True
    return False


def wanted(match):
    candidate, quoted_as_file_line = match.group(1), match.group(2)
    if quoted_as_file_line or candidate.startswith(GENERATED_PREFIXES + SYSTEM_PREFIXES):
        return False
    if PLACEHOLDER.search(candidate):
        return False
    if "/" not in candidate:
        return candidate.rsplit(".", 1)[-1] in BARE_EXTENSIONS
    return True


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    files = repository_files(root)
    basenames = {os.path.basename(f) for f in files}
    folders = {os.path.dirname(f) for f in files}
    misses = []
    for naming_file in scanned_files(files):
        with open(os.path.join(root, naming_file), encoding="utf-8", errors="replace") as f:
            text = f.read()
        if naming_file.endswith(CPP_SUFFIXES):
            text = cpp_comments(text)
        for number, line in enumerate(text.split("\n"), 1):
            for match in PATH.finditer(line):
                if wanted(match) and not resolves(match.group(1), naming_file, root, files,
                                                  basenames, folders):
                    misses.append(f"{naming_file}:{number}: {match.group(1)}")
    for miss in misses:
        print(miss)
    if misses:
        print(f"check_paths: {len(misses)} path(s) name no file of the repository",
              file=sys.stderr)
        return 1
    print("check_paths: every file path named in comments and documents exists")
    return 0


if __name__ == "__main__":
    sys.exit(main())
