// SPDX-License-Identifier: MIT
// Output files are never half-written and never land on what is not theirs: the text goes to a
// temporary file in the same folder (a short hidden name unique to the process, so it fits
// beside any legal final name and concurrent runs never share one), which is renamed over the
// target only once it is complete. Only a regular file, or a name that does not exist yet, is
// ever replaced: a device (/dev/null, /dev/full, one made with mknod), a FIFO, a socket or a
// folder is refused before any work. A symbolic link is followed: the file it names is
// replaced. Tested in tests/hardening/output_integrity_test.cpp and
// tests/hardening/round_two_catalogue_test.cpp.
#pragma once

#include <string>

namespace robomech {

// Throws InputError naming `what` (e.g. "--json") when `path` is empty or "-", its name is
// longer than the folder allows (NAME_MAX) or the whole path longer than PATH_MAX, the folder
// does not exist, is not a folder, or no file can be created in it (checked by creating and
// removing one, so a read-only file system is caught even when running as root), or the path
// names something other than a regular file. Call early, before a long computation.
void check_output_path(const std::string& path, const std::string& what);

// Throws InputError naming `what` (e.g. "--output") when `folder` cannot be used for output: it
// is empty, a name in it is too long, it exists but is not a folder or is not writable, or it
// does not exist and its nearest existing parent is not a writable folder. Creates nothing.
void check_output_folder(const std::string& folder, const std::string& what);

// A fresh temporary name in `folder` ("FOLDER/.robomech-PID-N.tmp", N counting up in this
// process): short enough for any folder, never the same twice, never another process's.
std::string make_temporary_path(const std::string& folder);

// Removes every temporary this process has named with make_temporary_path (the most recent
// 256; one already renamed to its final name is gone, and is left alone). Async-signal-safe:
// for a SIGINT or SIGTERM handler, so that an interrupted run leaves no temporary behind.
void remove_temporaries_of_this_process();

// The folder of `path` ("." when it has none).
std::string folder_of_path(const std::string& path);

// Writes `text` to `path` atomically (temporary file + rename). Throws InputError on failure;
// the previous content of `path`, if any, is then untouched and no temporary file is left.
// When `path` lies in this run's staged output set (io/output_staging.hpp), it is written to
// its staged copy, swapped in with the rest of the set.
void write_file_atomically(const std::string& path, const std::string& text,
                           const std::string& what);

}  // namespace robomech
