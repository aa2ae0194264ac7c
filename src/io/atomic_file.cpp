// SPDX-License-Identifier: MIT
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/output_staging.hpp"
#include "math/input_error.hpp"

namespace robomech {
namespace fs = std::filesystem;

namespace {

std::atomic<unsigned long> temporary_counter{0};

// The names of this process's most recent temporaries, for a signal handler to remove. Plain
// character arrays: the handler may use nothing that allocates or locks.
constexpr std::size_t kRememberedTemporaries = 256;
char remembered_temporaries[kRememberedTemporaries][PATH_MAX];

void remember_temporary(const std::string& path, unsigned long n) {
    if (path.size() >= PATH_MAX) return;
    char* slot = remembered_temporaries[n % kRememberedTemporaries];
    slot[0] = '\0';  // never a half-copied name, should a signal come now
    std::memcpy(slot + 1, path.c_str() + 1, path.size());
    slot[0] = path[0];
}

// The longest name a file may have in `folder` (NAME_MAX there; 255 where it cannot be asked).
std::size_t longest_name_in(const fs::path& folder) {
    const long limit = ::pathconf(folder.c_str(), _PC_NAME_MAX);
    return limit > 0 ? static_cast<std::size_t>(limit) : 255;
}

void check_name_lengths(const fs::path& path, const fs::path& existing_folder,
                        const std::string& what) {
    if (path.native().size() >= PATH_MAX)
        throw InputError(what + ": the path is " + std::to_string(path.native().size()) +
                         " characters long; a path may have at most " +
                         std::to_string(PATH_MAX - 1));
    const std::size_t longest = longest_name_in(existing_folder);
    for (const fs::path& part : path) {
        if (part.native().size() > longest)
            throw InputError(what + ": the name '" + part.string() + "' is " +
                             std::to_string(part.native().size()) +
                             " characters long; a file name may have at most " +
                             std::to_string(longest) + " here");
    }
}

// Empty when a file can be created in `folder`, else why not (strerror). access(W_OK) is not
// enough: root passes it on a read-only file system.
std::string why_not_writable(const fs::path& folder) {
    const std::string probe = make_temporary_path(folder.string());
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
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

// What a path names, in words, when it is something an output may not replace; empty for a
// regular file or a missing name. Follows symbolic links (a link to a device is a device).
std::string describe_unreplaceable(const std::string& path) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
        if (errno == ENOENT) return "";  // a new name (or a link to one)
        return std::string("cannot be examined (") + std::strerror(errno) + ")";
    }
    if (S_ISREG(info.st_mode)) return "";
    if (S_ISDIR(info.st_mode)) return "is a folder";
    if (S_ISCHR(info.st_mode)) return "is a character device";
    if (S_ISBLK(info.st_mode)) return "is a block device";
    if (S_ISFIFO(info.st_mode)) return "is a FIFO (named pipe)";
    if (S_ISSOCK(info.st_mode)) return "is a socket";
    return "is not a regular file";
}

void check_replaceable(const std::string& path, const std::string& what) {
    const std::string problem = describe_unreplaceable(path);
    if (problem.empty()) return;
    if (problem == "is a folder")
        throw InputError(what + ": '" + path + "' is a folder, expected a file name");
    throw InputError(what + ": '" + path + "' " + problem +
                     ", not a regular file; robomech writes (and replaces) regular files only, "
                     "so that it never touches what is not its own: give a file name (leave the "
                     "option out for no output)");
}

// The file a write replaces: `path` itself, or the file a symbolic link at `path` names.
std::string resolve_target(const std::string& path) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(path, ec))) return path;
    const fs::path resolved = fs::weakly_canonical(fs::path(path), ec);
    return ec ? path : resolved.string();
}

}  // namespace

std::string folder_of_path(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? std::string(".") : parent.string();
}

std::string make_temporary_path(const std::string& folder) {
    const unsigned long n = temporary_counter.fetch_add(1);
    const std::string path = (fs::path(folder) / (".robomech-" + std::to_string(::getpid()) + "-" +
                                                  std::to_string(n) + ".tmp"))
                                 .string();
    remember_temporary(path, n);
    return path;
}

void remove_temporaries_of_this_process() {
    for (const char* name : remembered_temporaries)
        if (name[0] != '\0') ::unlink(name);
}

void check_output_path(const std::string& path, const std::string& what) {
    if (path.empty()) throw InputError(what + ": the output path is empty; give a file name");
    if (path == "-")
        throw InputError(what +
                         ": '-' (standard output) is not an output file here: the "
                         "narration goes to standard output; give a file name (./- for "
                         "a file named '-')");
    const fs::path folder = folder_of_path(path);
    std::error_code ec;
    if (!fs::exists(folder, ec))
        throw InputError(what + ": folder '" + folder.string() + "' of '" + path +
                         "' does not exist; give a path in an existing, writable folder");
    if (fs::is_directory(folder, ec)) check_name_lengths(fs::path(path), folder, what);
    if (fs::is_directory(folder, ec)) check_replaceable(path, what);
    check_writable_folder(folder, what, " of '" + path + "'");
}

void check_output_folder(const std::string& folder, const std::string& what) {
    if (folder.empty()) throw InputError(what + ": the output folder is empty; give a folder");
    std::error_code ec;
    const fs::path wanted = fs::absolute(fs::path(folder), ec).lexically_normal();
    if (ec) throw InputError(what + ": cannot resolve '" + folder + "': " + ec.message());
    fs::path existing = wanted;
    // The folder itself, or the nearest parent that exists: the one a new folder goes into.
    while (!fs::exists(existing, ec) && existing.has_relative_path())
        existing = existing.parent_path();
    const std::string context =
        existing == wanted ? "" : " (the existing part of '" + folder + "')";
    if (fs::is_directory(existing, ec)) check_name_lengths(wanted, existing, what);
    check_writable_folder(existing, what, context);
}

void write_file_atomically(const std::string& path, const std::string& text,
                           const std::string& what) {
    // Inside a staged output set the bytes go to the staged copy; the content names `path`.
    const std::string where = staged_path(path);
    if (where != path) {
        std::error_code ec;
        fs::create_directories(fs::path(where).parent_path(), ec);
    }
    check_output_path(where, what);
    const std::string target = resolve_target(where);
    const std::string temporary = make_temporary_path(folder_of_path(target));
    const auto fail = [&](const std::string& why) {
        ::unlink(temporary.c_str());
        throw InputError(what + ": could not write '" + path + "' (through '" + temporary +
                         "'): " + why + "; the previous file, if any, is unchanged");
    };
    const int fd =
        ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) fail(std::strerror(errno));
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const std::string why = n < 0 ? std::strerror(errno) : "nothing written";
            ::close(fd);
            fail(why);
        }
        written += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) fail(std::strerror(errno));  // a full disk may only show here
    // Checked again just before the rename: the name may have become a device meanwhile.
    if (!describe_unreplaceable(target).empty()) {
        ::unlink(temporary.c_str());
        check_replaceable(target, what);
    }
    if (std::rename(temporary.c_str(), target.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        ::unlink(temporary.c_str());
        throw InputError(what + ": could not rename '" + temporary + "' to '" + path +
                         "': " + reason);
    }
}

}  // namespace robomech
