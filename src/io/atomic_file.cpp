// SPDX-License-Identifier: MIT
#include "io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "model/input_error.hpp"

namespace robomech {
namespace fs = std::filesystem;

namespace {
fs::path folder_of(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? fs::path(".") : parent;
}
}  // namespace

void check_output_path(const std::string& path, const std::string& what) {
    if (path.empty()) throw InputError(what + ": the output path is empty");
    const fs::path folder = folder_of(path);
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw InputError(what + ": folder '" + folder.string() + "' of '" + path +
                         "' does not exist");
    if (fs::is_directory(fs::path(path), ec))
        throw InputError(what + ": '" + path + "' is a folder, expected a file name");
    if (::access(folder.c_str(), W_OK) != 0)
        throw InputError(what + ": folder '" + folder.string() + "' is not writable");
}

void write_file_atomically(const std::string& path, const std::string& text,
                           const std::string& what) {
    check_output_path(path, what);
    const fs::path target(path);
    const fs::path temporary =
        folder_of(path) / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            out.close();
            std::remove(temporary.c_str());
            throw InputError(what + ": could not write '" + temporary.string() + "'");
        }
    }
    if (std::rename(temporary.c_str(), target.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(temporary.c_str());
        throw InputError(what + ": could not rename '" + temporary.string() + "' to '" + path +
                         "': " + reason);
    }
}

}  // namespace robomech
