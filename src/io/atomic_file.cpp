// SPDX-License-Identifier: MIT
#include "io/atomic_file.hpp"

#include <fcntl.h>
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

// Empty when a file can be created in `folder`, else why not (strerror). access(W_OK) is not
// enough: root passes it on a read-only file system.
std::string why_not_writable(const fs::path& folder) {
    const fs::path probe = folder / (".robomech-write-test-" + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) return std::strerror(errno);
    ::close(fd);
    ::unlink(probe.c_str());
    return "";
}

// "folder 'a/b'" is not a folder / not writable: one wording for both checks.
void check_writable_folder(const fs::path& folder, const std::string& what,
                           const std::string& context) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw InputError(what + ": '" + folder.string() + "'" + context +
                         " is not a folder; give a path in an existing, writable folder");
    const std::string why = why_not_writable(folder);
    if (!why.empty())
        throw InputError(what + ": folder '" + folder.string() + "'" + context +
                         " is not writable (" + why + "); give a path in a writable folder");
}
}  // namespace

void check_output_path(const std::string& path, const std::string& what) {
    if (path.empty()) throw InputError(what + ": the output path is empty");
    const fs::path folder = folder_of(path);
    std::error_code ec;
    if (!fs::exists(folder, ec))
        throw InputError(what + ": folder '" + folder.string() + "' of '" + path +
                         "' does not exist; give a path in an existing, writable folder");
    if (fs::is_directory(fs::path(path), ec))
        throw InputError(what + ": '" + path + "' is a folder, expected a file name");
    check_writable_folder(folder, what, " of '" + path + "'");
}

void check_output_folder(const std::string& folder, const std::string& what) {
    if (folder.empty()) throw InputError(what + ": the output folder is empty");
    std::error_code ec;
    fs::path existing = fs::absolute(fs::path(folder), ec).lexically_normal();
    if (ec) throw InputError(what + ": cannot resolve '" + folder + "': " + ec.message());
    // The folder itself, or the nearest parent that exists: the one a new folder goes into.
    while (!fs::exists(existing, ec) && existing.has_relative_path()) existing = existing.parent_path();
    const std::string context = existing == fs::absolute(fs::path(folder), ec).lexically_normal()
                                    ? ""
                                    : " (the existing part of '" + folder + "')";
    check_writable_folder(existing, what, context);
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
        out.close();  // a full disk may only show when the buffer is written out
        if (!out) {
            std::remove(temporary.c_str());
            throw InputError(what + ": could not write '" + path + "' (through '" +
                             temporary.string() + "'); the previous file, if any, is unchanged");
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
