// SPDX-License-Identifier: MIT
// Lessons started with fork/exec, their output files collected (report/lesson_runner).
#include "report/lesson_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "io/atomic_file.hpp"

namespace robomech {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Reads what is available from a non-blocking descriptor; false at end of file.
bool drain(int fd, std::string* into) {
    char buffer[65536];
    for (;;) {
        const ssize_t got = ::read(fd, buffer, sizeof buffer);
        if (got > 0) {
            into->append(buffer, static_cast<std::size_t>(got));
            continue;
        }
        if (got == 0) return false;
        if (errno == EINTR) continue;
        return errno == EAGAIN || errno == EWOULDBLOCK;
    }
}

}  // namespace

std::vector<LessonProgram> find_lesson_programs(const std::string& folder) {
    static const std::regex kLessonName("lesson[0-9][0-9]_[A-Za-z0-9_]+");
    std::vector<LessonProgram> programs;
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
        const std::string name = entry.path().filename().string();
        if (!std::regex_match(name, kLessonName) || !entry.is_regular_file(error)) continue;
        if (::access(entry.path().c_str(), X_OK) != 0) continue;
        programs.push_back({name, fs::absolute(entry.path()).string()});
    }
    std::sort(programs.begin(), programs.end(),
              [](const LessonProgram& a, const LessonProgram& b) { return a.name < b.name; });
    return programs;
}

std::string running_executable_folder() {
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    return error ? fs::current_path().string() : self.parent_path().string();
}

int run_program(const std::string& path, const std::vector<std::string>& arguments,
                const std::string& stdout_path, std::string* error_output,
                double timeout_seconds) {
    int out_pipe[2], err_pipe[2];
    if (::pipe(out_pipe) != 0) return 127;
    if (::pipe(err_pipe) != 0) {
        ::close(out_pipe[0]), ::close(out_pipe[1]);
        return 127;
    }
    std::vector<std::string> argv_text = {path};
    argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& text : argv_text) argv.push_back(text.data());
    argv.push_back(nullptr);

    const pid_t pid = ::fork();
    if (pid < 0) {
        for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) ::close(fd);
        return 127;
    }
    if (pid == 0) {
        const int in = ::open("/dev/null", O_RDONLY);
        ::dup2(in, 0);
        ::dup2(out_pipe[1], 1);
        ::dup2(err_pipe[1], 2);
        for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1], in}) ::close(fd);
        ::execv(path.c_str(), argv.data());
        ::_exit(127);
    }
    ::close(out_pipe[1]);
    ::close(err_pipe[1]);
    ::fcntl(out_pipe[0], F_SETFL, O_NONBLOCK);
    ::fcntl(err_pipe[0], F_SETFL, O_NONBLOCK);

    // Both pipes are read while the program runs, so a long narration never blocks it.
    std::string out_text, err_text;
    bool out_open = true, err_open = true, killed = false;
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration<double>(timeout_seconds);
    while (out_open || err_open) {
        pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
        const int ready = ::poll(fds, 2, 100);
        if (ready < 0 && errno != EINTR) break;
        if (out_open && (fds[0].revents & (POLLIN | POLLHUP | POLLERR)))
            out_open = drain(out_pipe[0], &out_text);
        if (err_open && (fds[1].revents & (POLLIN | POLLHUP | POLLERR)))
            err_open = drain(err_pipe[0], &err_text);
        if (!killed && std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            killed = true;
        }
    }
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (killed)
        err_text += "\nrobomech_report: stopped after " + std::to_string(timeout_seconds) + " s\n";
    if (error_output) *error_output = err_text;
    if (!stdout_path.empty()) write_file_atomically(stdout_path, out_text, "lesson narration");
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 127;
}

bool program_accepts_option(const std::string& path, const std::string& option) {
    static const std::vector<std::string> kHelp = {"--help"};
    const std::string folder = fs::temp_directory_path().string();
    std::string ignored;
    const std::string help_path = folder + "/robomech-report-help-" + std::to_string(::getpid());
    const int code = run_program(path, kHelp, help_path, &ignored, 30.0);
    const std::string help = read_text(help_path);
    std::error_code error;
    fs::remove(help_path, error);
    if (code != 0) return false;
    // An option is listed as "--name" followed by a space, a comma or the end of the line.
    const std::regex listed("(^|[ ,])" + option + "([ ,=\\n]|$)");
    return std::regex_search(help, listed);
}

LessonRun run_lesson(const LessonProgram& program, const std::string& output_folder,
                     const std::vector<std::string>& extra_arguments, double timeout_seconds) {
    LessonRun run;
    run.program = program;
    run.narration_path = (fs::path(output_folder) / (program.name + ".txt")).string();
    run.json_path = (fs::path(output_folder) / (program.name + ".json")).string();
    run.figures_folder = (fs::path(output_folder) / program.name).string();
    std::error_code error;
    fs::remove(run.json_path, error);
    run.arguments = {"--json", run.json_path, "--output", run.figures_folder};
    run.arguments.insert(run.arguments.end(), extra_arguments.begin(), extra_arguments.end());
    const auto start = std::chrono::steady_clock::now();
    run.exit_code = run_program(program.path, run.arguments, run.narration_path,
                                &run.error_output, timeout_seconds);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (fs::exists(run.json_path, error)) {
        try {
            run.json = nlohmann::json::parse(read_text(run.json_path));
        } catch (const nlohmann::json::exception& e) {
            run.error_output += std::string("\nrobomech_report: unreadable JSON: ") + e.what();
        }
    }
    return run;
}

}  // namespace robomech
