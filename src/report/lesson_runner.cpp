// SPDX-License-Identifier: MIT
// Lessons started with fork/exec, their output files collected (report/lesson_runner).
#include "report/lesson_runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/output_staging.hpp"

namespace robomech {
namespace {

namespace fs = std::filesystem;

// The process group of the lesson running now (0: none), for the interrupt handler: a lesson
// runs in a group of its own, so a Ctrl-C at the terminal does not reach it by itself.
volatile sig_atomic_t running_group = 0;

// Waits up to about two seconds for the lesson (the group's leader) to end, then kills the group.
void wait_for_lesson_to_end(pid_t group) {
    const timespec pause{0, 20 * 1000 * 1000};
    for (int k = 0; k < 100; ++k) {
        int status = 0;
        const pid_t ended = ::waitpid(group, &status, WNOHANG);
        if (ended == group || (ended < 0 && errno != EINTR)) return;
        ::nanosleep(&pause, nullptr);
    }
    ::kill(-group, SIGKILL);
    int status = 0;
    ::waitpid(group, &status, 0);
}

void on_report_interrupt(int signal_number) {
    const pid_t group = running_group;
    if (group > 0) {
        ::kill(-group, signal_number);  // the lesson cleans up its own temporaries
        wait_for_lesson_to_end(group);  // before its staging folder goes, it must stop writing
    }
    remove_output_staging_for_signal();
    remove_temporaries_of_this_process();
    const char* message =
        output_set_was_committed()
            ? (signal_number == SIGINT ? "robomech_report: stopped by SIGINT after the report was "
                                         "complete and in place\n"
                                       : "robomech_report: stopped by SIGTERM after the report was "
                                         "complete and in place\n")
            : (signal_number == SIGINT
                   ? "robomech_report: stopped by SIGINT; the running lesson was stopped too, the "
                     "previous report and lesson outputs are unchanged, no staging folder or "
                     "temporary file is left\n"
                   : "robomech_report: stopped by SIGTERM; the running lesson was stopped too, the "
                     "previous report and lesson outputs are unchanged, no staging folder or "
                     "temporary file is left\n");
    ssize_t ignored = ::write(STDERR_FILENO, message, std::strlen(message));
    (void)ignored;
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
}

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

void stop_lessons_on_interrupt() {
    struct sigaction action {};
    action.sa_handler = on_report_interrupt;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
}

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

namespace {

// The child's side of the fork: the program in a process group of its own, standard input from
// /dev/null, standard output and error into the pipes.
[[noreturn]] void exec_in_own_group(const std::string& path, std::vector<char*>& argv,
                                    const int out_pipe[2], const int err_pipe[2]) {
    // A process group of its own, so that a timeout stops the lesson and everything it
    // started (gnuplot, ffmpeg), which may hold the pipes open after the lesson is gone.
    ::setpgid(0, 0);
    // A report killed outright (SIGKILL) takes its lesson with it: nothing goes on writing
    // into the staging folder that the next run removes.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(in, 0);
    ::dup2(out_pipe[1], 1);
    ::dup2(err_pipe[1], 2);
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1], in}) ::close(fd);
    ::execv(path.c_str(), argv.data());
    ::_exit(127);
}

struct CollectedOutput {
    std::string out, err;
    bool killed = false;  // by the timeout
};

// Reads both pipes while the program (group `pid`) runs, so a long narration never blocks it,
// and kills the group once `timeout_seconds` have passed. Closes both descriptors.
CollectedOutput collect_output(pid_t pid, int out_fd, int err_fd, double timeout_seconds) {
    ::fcntl(out_fd, F_SETFL, O_NONBLOCK);
    ::fcntl(err_fd, F_SETFL, O_NONBLOCK);
    CollectedOutput collected;
    bool out_open = true, err_open = true;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
    // After the kill, the pipes are read for at most this long: a process that left the group
    // (setsid) may hold them open for ever, and the report must go on.
    constexpr auto kDrainAfterKill = std::chrono::seconds(2);
    while (out_open || err_open) {
        if (collected.killed && std::chrono::steady_clock::now() > deadline + kDrainAfterKill)
            break;
        pollfd fds[2] = {{out_fd, POLLIN, 0}, {err_fd, POLLIN, 0}};
        const int ready = ::poll(fds, 2, 100);
        if (ready < 0 && errno != EINTR) break;
        if (out_open && (fds[0].revents & (POLLIN | POLLHUP | POLLERR)))
            out_open = drain(out_fd, &collected.out);
        if (err_open && (fds[1].revents & (POLLIN | POLLHUP | POLLERR)))
            err_open = drain(err_fd, &collected.err);
        if (!collected.killed && std::chrono::steady_clock::now() > deadline) {
            ::kill(-pid, SIGKILL);
            ::kill(pid, SIGKILL);
            collected.killed = true;
        }
    }
    ::close(out_fd);
    ::close(err_fd);
    return collected;
}

}  // namespace

int run_program(const std::string& path, const std::vector<std::string>& arguments,
                const std::string& stdout_path, std::string* error_output, double timeout_seconds,
                bool* timed_out) {
    if (timed_out) *timed_out = false;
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
    if (pid == 0) exec_in_own_group(path, argv, out_pipe, err_pipe);
    ::setpgid(pid, pid);  // also here: whichever of the two runs first makes the group
    running_group = pid;
    ::close(out_pipe[1]);
    ::close(err_pipe[1]);
    CollectedOutput collected = collect_output(pid, out_pipe[0], err_pipe[0], timeout_seconds);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    running_group = 0;
    if (collected.killed) {
        collected.err += fmt::format(
            "\nrobomech_report: timed out after {:g} s (--timeout); the "
            "lesson and every program it started were stopped\n",
            timeout_seconds);
        if (timed_out) *timed_out = true;
    }
    if (error_output) *error_output = collected.err;
    if (!stdout_path.empty()) write_file_atomically(stdout_path, collected.out, "lesson narration");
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
    run.arguments = {"--json", run.json_path, "--output", run.figures_folder};
    run.arguments.insert(run.arguments.end(), extra_arguments.begin(), extra_arguments.end());
    const auto start = std::chrono::steady_clock::now();
    run.exit_code = run_program(program.path, run.arguments, run.narration_path, &run.error_output,
                                timeout_seconds, &run.timed_out);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Read where the lesson wrote it: in the report's staged set, when it is staged.
    const std::string json_written = staged_path(run.json_path);
    if (fs::exists(json_written, error)) {
        try {
            run.json = nlohmann::json::parse(read_text(json_written));
        } catch (const nlohmann::json::exception& e) {
            run.error_output += std::string("\nrobomech_report: unreadable JSON: ") + e.what();
        }
    }
    return run;
}

}  // namespace robomech
