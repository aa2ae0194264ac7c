// SPDX-License-Identifier: MIT
// Output files are never half-written: the text goes to a temporary file in the same folder,
// which is renamed over the target only once it is complete, so a failed or killed run leaves
// the previous output intact.
#pragma once

#include <string>

namespace robomech {

// Throws InputError naming `what` (e.g. "--json") when the folder does not exist or the file
// cannot be written. Call early, before a long computation, to fail fast.
void check_output_path(const std::string& path, const std::string& what);

// Writes `text` to `path` atomically (temporary file + rename). Throws InputError on failure.
void write_file_atomically(const std::string& path, const std::string& text,
                           const std::string& what);

}  // namespace robomech
