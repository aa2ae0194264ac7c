// SPDX-License-Identifier: MIT
// Output files are never half-written: the text goes to a temporary file in the same folder,
// which is renamed over the target only once it is complete, so a failed or killed run leaves
// the previous output intact. Tested in tests/hardening/output_integrity_test.cpp.
#pragma once

#include <string>

namespace robomech {

// Throws InputError naming `what` (e.g. "--json") when the folder does not exist, is not a
// folder, or no file can be created in it (checked by creating and removing one, so a
// read-only file system is caught even when running as root). Call early, before a long
// computation, to fail fast.
void check_output_path(const std::string& path, const std::string& what);

// Throws InputError naming `what` (e.g. "--output") when `folder` cannot be used for output: it
// exists but is not a folder or is not writable, or it does not exist and its nearest existing
// parent is not a writable folder. Creates nothing.
void check_output_folder(const std::string& folder, const std::string& what);

// Writes `text` to `path` atomically (temporary file + rename). Throws InputError on failure;
// the previous content of `path`, if any, is then untouched and no temporary file is left.
void write_file_atomically(const std::string& path, const std::string& text,
                           const std::string& what);

}  // namespace robomech
