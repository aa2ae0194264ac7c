// SPDX-License-Identifier: MIT
#include "io/external_program.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace robomech {
namespace {

// The program being waited for and its log's name, for a signal handler (plain values only).
volatile pid_t running_program = 0;
char running_log_name[64];

bool is_executable_file(const std::string& path) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::string find_program(const std::string& program) {
    if (program.empty()) return "";
    if (program.find('/') != std::string::npos) return is_executable_file(program) ? program : "";
    const char* path = std::getenv("PATH");
    std::stringstream folders(path ? path : "/usr/bin:/bin");
    std::string folder;
    while (std::getline(folders, folder, ':')) {
        const std::string candidate = (folder.empty() ? "." : folder) + "/" + program;
        if (is_executable_file(candidate)) return candidate;
    }
    return "";
}

ProgramRun run_external_program(const std::string& program,
                                const std::vector<std::string>& arguments) {
    ProgramRun result;
    // The output goes to a temporary file rather than a pipe, so a chatty program can never
    // block on a full pipe while we wait for it.
    char log_name[] = "/tmp/robomech-program-XXXXXX";
    const int log = ::mkstemp(log_name);
    if (log < 0) return result;
    std::memcpy(running_log_name, log_name, sizeof log_name);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, log, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    std::vector<char*> argv = {const_cast<char*>(program.c_str())};
    for (const std::string& argument : arguments)
        argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned == 0) {
        running_program = pid;
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        running_program = 0;
        if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    }
    ::close(log);
    std::ifstream in(log_name);
    std::stringstream text;
    text << in.rdbuf();
    result.output = text.str();
    std::remove(log_name);
    running_log_name[0] = '\0';
    return result;
}

void stop_external_program_for_signal() {
    const pid_t pid = running_program;
    if (pid > 0) {
        ::kill(pid, SIGKILL);
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
    }
    if (running_log_name[0] != '\0') ::unlink(running_log_name);
}

}  // namespace robomech
