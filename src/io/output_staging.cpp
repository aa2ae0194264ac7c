// SPDX-License-Identifier: MIT
#include "io/output_staging.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "io/atomic_file.hpp"
#include "math/input_error.hpp"

namespace robomech {
namespace fs = std::filesystem;

namespace {

struct StagedEntry {
    fs::path final_path;  // as content names it, absolute and normal
    fs::path target;      // what the swap replaces: final_path, or the folder a link names
    fs::path staged;      // its copy in the staging folder
    OutputKind kind = OutputKind::Folder;
    bool ours = true;  // false: the caller that staged this run swaps it in
};

struct StagingFolder {
    fs::path parent;
    fs::path path;
};

std::vector<StagedEntry> entries;
std::vector<StagingFolder> staging_folders;
std::atomic<unsigned long> staging_counter{0};
volatile sig_atomic_t committed = 0;

// The staging folders' names for a signal handler, in plain arrays (it may not allocate).
constexpr std::size_t kStagingSlots = 8;
char staging_slots[kStagingSlots][PATH_MAX];

void remember_staging_folder(const std::string& path) {
    for (char* slot : staging_slots) {
        if (slot[0] != '\0' || path.size() >= PATH_MAX) continue;
        std::memcpy(slot + 1, path.c_str() + 1, path.size());
        slot[0] = path[0];  // the name is whole before the handler can see it
        return;
    }
}

void forget_staging_folders() {
    for (char* slot : staging_slots) slot[0] = '\0';
}

// The pid in a name ".robomech-PID-N.tmp" or ".robomech-PID-N.staging", 0 for any other name.
long pid_in_output_name(const std::string& name) {
    static const std::string prefix = ".robomech-";
    if (name.compare(0, prefix.size(), prefix) != 0) return 0;
    std::size_t at = prefix.size();
    long pid = 0;
    const std::size_t pid_start = at;
    while (at < name.size() && std::isdigit(static_cast<unsigned char>(name[at])) &&
           at - pid_start < 10)
        pid = pid * 10 + (name[at++] - '0');
    if (at == pid_start || at >= name.size() || name[at] != '-') return 0;
    const std::size_t n_start = ++at;
    while (at < name.size() && std::isdigit(static_cast<unsigned char>(name[at]))) ++at;
    if (at == n_start) return 0;
    const std::string suffix = name.substr(at);
    return suffix == ".tmp" || suffix == ".staging" ? pid : 0;
}

bool process_is_gone(long pid) {
    return pid > 0 && pid != static_cast<long>(::getpid()) &&
           ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

fs::path normal_absolute(const std::string& path) {
    std::error_code ec;
    fs::path abs = fs::absolute(fs::path(path), ec).lexically_normal();
    if (ec) throw InputError("cannot resolve the path '" + path + "': " + ec.message());
    if (abs.filename().empty() && abs.has_parent_path() && abs != abs.root_path())
        abs = abs.parent_path();  // "out/" is the folder "out"
    return abs;
}

// The part of `path` below `root`, or an empty path when `path` is not at or under `root`.
fs::path relative_below(const fs::path& path, const fs::path& root) {
    const fs::path rel = path.lexically_relative(root);
    if (rel.empty() || *rel.begin() == "..") return {};
    return rel;
}

std::set<std::string> read_output_list(const fs::path& folder) {
    std::set<std::string> listed;
    std::ifstream in(folder / kOutputListName);
    std::string line;
    while (std::getline(in, line))
        if (!line.empty() && line[0] != '#') listed.insert(line);
    return listed;
}

bool is_real_folder(const fs::path& path) {
    std::error_code ec;
    return fs::is_directory(fs::symlink_status(path, ec));
}

// The first file or folder under `folder` (relative to `root`) that no run listed, or "".
std::string find_foreign_entry(const fs::path& root, const fs::path& folder,
                               const std::set<std::string>& listed) {
    std::error_code ec;
    std::vector<fs::path> children;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec))
        children.push_back(entry.path());
    std::sort(children.begin(), children.end());
    for (const fs::path& child : children) {
        const std::string name = child.filename().string();
        const std::string rel = child.lexically_relative(root).generic_string();
        if (name == kOutputListName || pid_in_output_name(name) != 0) continue;
        if (listed.count(rel) != 0) {
            if (is_real_folder(child)) {
                const std::string inner = find_foreign_entry(root, child, listed);
                if (!inner.empty()) return inner;
            }
            continue;
        }
        if (is_real_folder(child) && fs::exists(child / kOutputListName, ec)) {
            // A subfolder written by a run of its own (a lesson's folder in the report's).
            const std::string inner = find_foreign_entry(child, child, read_output_list(child));
            if (!inner.empty()) return (fs::path(rel) / inner).generic_string();
            continue;
        }
        return rel;
    }
    return "";
}

fs::path make_staging_folder_in(const fs::path& parent) {
    for (const StagingFolder& staging : staging_folders)
        if (staging.parent == parent) return staging.path;
    remove_stale_outputs_in(parent.string());
    const fs::path path = parent / (".robomech-" + std::to_string(::getpid()) + "-" +
                                    std::to_string(staging_counter.fetch_add(1)) + ".staging");
    remember_staging_folder(path.string());
    if (::mkdir(path.c_str(), 0777) != 0) {
        const std::string why = std::strerror(errno);
        throw InputError("cannot create the staging folder '" + path.string() + "': " + why);
    }
    staging_folders.push_back({parent, path});
    return path;
}

void write_output_list(const fs::path& folder) {
    std::vector<std::string> names;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(folder, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const std::string rel = it->path().lexically_relative(folder).generic_string();
        if (rel != kOutputListName) names.push_back(rel);
    }
    std::sort(names.begin(), names.end());
    std::string text =
        "# robomech: the files of one complete run. The next run into this folder replaces it\n"
        "# whole, and takes it only while it holds nothing but what is listed here.\n";
    for (const std::string& name : names) text += name + "\n";
    write_file_atomically((folder / kOutputListName).string(), text, "the output list");
}

bool exists_no_follow(const fs::path& path) {
    struct stat info {};
    return ::lstat(path.c_str(), &info) == 0;
}

bool is_empty_folder(const fs::path& path) {
    std::error_code ec;
    return is_real_folder(path) && fs::is_empty(path, ec);
}

// Moves `from` to `to`, replacing what is there: a file in one rename, a folder exchanged in one
// step. What was at `to` ends at `from`. Returns 0, or the errno of the failure.
int move_replacing(const fs::path& from, const fs::path& to) {
    if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
    if (errno == EEXIST) {
        if (!is_real_folder(from) && !is_real_folder(to))
            return std::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
        if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0)
            return 0;
    }
    if (errno != EINVAL) return errno;
    // A file system without renameat2's flags: move the old one aside, then the new one in.
    const fs::path previous = from.string() + ".previous";
    if (exists_no_follow(to) && std::rename(to.c_str(), previous.c_str()) != 0) return errno;
    return std::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

[[noreturn]] void fail_swap(const StagedEntry& entry, const std::string& why) {
    throw InputError("could not swap the new '" + entry.final_path.string() + "' in (from '" +
                     entry.staged.string() + "'): " + why + "; the previous one is unchanged");
}

void swap_in(const StagedEntry& entry) {
    const char* staged = entry.staged.c_str();
    const char* target = entry.target.c_str();
    // A folder the run staged but left empty (a lesson run without figures) is not written.
    if (entry.kind == OutputKind::Folder && is_empty_folder(entry.staged)) ::rmdir(staged);
    if (!exists_no_follow(entry.staged)) {
        // Staged but never written: this run's set has no such entry, so the old one goes.
        if (exists_no_follow(entry.target) && std::rename(target, staged) != 0)
            fail_swap(entry, std::strerror(errno));
        return;
    }
    if (entry.kind == OutputKind::File || !is_real_folder(entry.target) ||
        find_entry_not_from_a_run(entry.target.string()).empty()) {
        // A file, or a folder of robomech's alone: replaced in one step, so the final name
        // always holds one complete set.
        if (const int failed = move_replacing(entry.staged, entry.target))
            fail_swap(entry, std::strerror(failed));
        return;
    }
    // A folder that holds what no run wrote (the user's files, the current folder, an output
    // folder older than the lists): the run's files and folders replace theirs one by one, and
    // nothing else in it is touched.
    std::error_code ec;
    std::vector<fs::path> children;
    for (const fs::directory_entry& child : fs::directory_iterator(entry.staged, ec))
        children.push_back(child.path());
    for (const fs::path& child : children)
        if (const int failed = move_replacing(child, entry.target / child.filename()))
            fail_swap(entry, std::strerror(failed));
}

// Holds an exclusive lock on each folder that receives an entry, so that concurrent runs swap
// their sets in one after another and never interleave.
class FolderLocks {
public:
    explicit FolderLocks(const std::vector<fs::path>& folders) {
        for (const fs::path& folder : folders) {
            const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
            if (fd < 0) continue;
            while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
            }
            fds_.push_back(fd);
        }
    }
    ~FolderLocks() {
        for (const int fd : fds_) ::close(fd);
    }
    FolderLocks(const FolderLocks&) = delete;
    FolderLocks& operator=(const FolderLocks&) = delete;

private:
    std::vector<int> fds_;
};

class SignalsHeld {
public:
    SignalsHeld() {
        sigset_t held;
        sigemptyset(&held);
        sigaddset(&held, SIGINT);
        sigaddset(&held, SIGTERM);
        ::sigprocmask(SIG_BLOCK, &held, &previous_);
    }
    ~SignalsHeld() { ::sigprocmask(SIG_SETMASK, &previous_, nullptr); }
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
    sigset_t previous_;
};

void remove_staging_folders() {
    forget_staging_folders();
    for (const StagingFolder& staging : staging_folders) remove_tree(staging.path.c_str());
    staging_folders.clear();
    entries.clear();
}

// getdents64's record (the kernel's struct linux_dirent64).
struct DirectoryRecord {
    unsigned long long inode;
    long long offset;
    unsigned short length;
    unsigned char type;
    char name[1];
};

constexpr int kDeepestRemoval = 32;

void remove_tree_at(int folder_fd, const char* name, int depth) {
    if (::unlinkat(folder_fd, name, 0) == 0 || errno == ENOENT) return;
    if (depth > kDeepestRemoval) return;
    const int fd = ::openat(folder_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    // Passes until a pass finds nothing: removing while reading may let a pass skip a name.
    for (int pass = 0; pass < 8; ++pass) {
        bool removed_any = false;
        ::lseek(fd, 0, SEEK_SET);
        alignas(8) char buffer[2048];
        for (;;) {
            const long got = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
            if (got <= 0) break;
            for (long at = 0; at < got;) {
                const auto* record = reinterpret_cast<const DirectoryRecord*>(buffer + at);
                at += record->length;
                if (std::strcmp(record->name, ".") == 0 || std::strcmp(record->name, "..") == 0)
                    continue;
                remove_tree_at(fd, record->name, depth + 1);
                removed_any = true;
            }
        }
        if (!removed_any) break;
    }
    ::close(fd);
    ::unlinkat(folder_fd, name, AT_REMOVEDIR);
}

}  // namespace

void remove_tree(const char* path) { remove_tree_at(AT_FDCWD, path, 0); }

std::string find_entry_not_from_a_run(const std::string& folder) {
    const fs::path wanted = normal_absolute(folder);
    std::error_code ec;
    if (!fs::is_directory(wanted, ec)) return "";  // missing: nothing in it to keep
    const fs::path real = fs::canonical(wanted, ec);
    const fs::path here = fs::canonical(fs::current_path(ec), ec);
    if (!ec && real == here) return ".";
    if (!ec && !relative_below(here, real).empty()) return here.lexically_relative(real).string();
    return find_foreign_entry(real, real, read_output_list(real));
}

void remove_stale_outputs_in(const std::string& folder) {
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
        const long pid = pid_in_output_name(entry.path().filename().string());
        if (process_is_gone(pid)) remove_tree(entry.path().c_str());
    }
}

void stage_output(const std::string& final_path, OutputKind kind, const std::string& what) {
    if (staged_path(final_path) != final_path) return;  // inside an entry already
    StagedEntry entry;
    entry.final_path = normal_absolute(final_path);
    entry.kind = kind;
    entry.target = entry.final_path;
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(entry.final_path, ec)))
        entry.target =
            fs::weakly_canonical(entry.final_path, ec);  // the swap replaces what it names
    const fs::path parent = entry.target.parent_path();
    fs::create_directories(parent, ec);
    if (ec || !fs::is_directory(parent))
        throw InputError(what + ": cannot create the folder '" + parent.string() + "'" +
                         (ec ? ": " + ec.message() : std::string()));
    if (kind == OutputKind::Folder && fs::exists(entry.target, ec) &&
        !fs::is_directory(entry.target, ec))
        throw InputError(what + ": '" + final_path + "' is not a folder");
    entry.staged = make_staging_folder_in(parent) / entry.target.filename();
    if (kind == OutputKind::Folder && ::mkdir(entry.staged.c_str(), 0777) != 0) {
        const std::string why = std::strerror(errno);
        throw InputError(what + ": cannot create '" + entry.staged.string() + "': " + why);
    }
    entries.push_back(entry);
}

void stage_output_in(const std::string& final_path, OutputKind kind,
                     const std::string& staging_folder) {
    if (staged_path(final_path) != final_path) return;
    StagedEntry entry;
    entry.final_path = normal_absolute(final_path);
    entry.target = entry.final_path;
    entry.kind = kind;
    entry.ours = false;
    entry.staged = normal_absolute(staging_folder) / entry.final_path.filename();
    // Never create the staging folder itself: once the caller is gone it must stay gone.
    if (kind == OutputKind::Folder && ::mkdir(entry.staged.c_str(), 0777) != 0 && errno != EEXIST) {
        const std::string why = std::strerror(errno);
        throw InputError("cannot create '" + entry.staged.string() + "' in the staging folder '" +
                         staging_folder + "': " + why);
    }
    entries.push_back(entry);
}

std::string staging_folder_for(const std::string& parent_folder) {
    const fs::path parent = normal_absolute(parent_folder);
    for (const StagingFolder& staging : staging_folders)
        if (staging.parent == parent) return staging.path.string();
    throw std::logic_error("no staging folder in " + parent_folder);
}

std::string staged_path(const std::string& path) {
    if (entries.empty() || path.empty()) return path;
    const fs::path wanted = normal_absolute(path);
    for (const StagedEntry& entry : entries) {
        const fs::path rel = relative_below(wanted, entry.final_path);
        if (rel.empty()) continue;
        return rel == "." ? entry.staged.string() : (entry.staged / rel).string();
    }
    return path;
}

void commit_output_set() {
    const SignalsHeld held;  // a Ctrl-C now waits until the set is swapped in whole
    try {
        std::vector<fs::path> folders;
        for (const StagedEntry& entry : entries) {
            if (!entry.ours) continue;
            if (entry.kind == OutputKind::Folder && is_real_folder(entry.staged) &&
                !is_empty_folder(entry.staged))
                write_output_list(entry.staged);
            folders.push_back(entry.target.parent_path());
        }
        std::sort(folders.begin(), folders.end());
        folders.erase(std::unique(folders.begin(), folders.end()), folders.end());
        const FolderLocks locks(folders);
        for (const StagedEntry& entry : entries)
            if (entry.ours) swap_in(entry);
    } catch (...) {
        remove_staging_folders();
        throw;
    }
    committed = 1;
    remove_staging_folders();  // the previous set, now in the staging folders
}

void discard_output_set() { remove_staging_folders(); }

void remove_output_staging_for_signal() {
    for (const char* slot : staging_slots)
        if (slot[0] != '\0') remove_tree(slot);
}

bool output_set_was_committed() { return committed != 0; }

}  // namespace robomech
