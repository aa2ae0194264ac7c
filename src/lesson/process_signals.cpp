// SPDX-License-Identifier: MIT
#include "lesson/process_signals.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstring>

#include "io/atomic_file.hpp"
#include "io/external_program.hpp"
#include "io/output_staging.hpp"

namespace robomech {
namespace {

// The messages, made before any signal: the handler may only write bytes that already exist.
// [signal][0]: before the run's outputs were swapped in, [signal][1]: after.
char interrupt_message[2][2][512];

void on_interrupt(int signal_number) {
    // gnuplot or ffmpeg first, so that nothing writes into the staging folder being removed.
    stop_external_program_for_signal();
    remove_output_staging_for_signal();
    remove_temporaries_of_this_process();
    const char* message =
        interrupt_message[signal_number == SIGINT ? 0 : 1][output_set_was_committed() ? 1 : 0];
    ssize_t ignored = ::write(STDERR_FILENO, message, std::strlen(message));
    (void)ignored;
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
}

}  // namespace

void report_file_size_limit_as_error() { ::signal(SIGXFSZ, SIG_IGN); }

void clean_up_on_interrupt(const std::string& program) {
    const char* names[2] = {"SIGINT", "SIGTERM"};
    for (int k = 0; k < 2; ++k) {
        const std::string before = program + ": stopped by " + names[k] +
                                   "; the previous outputs are unchanged and nothing of this run "
                                   "is left (no staging folder, no temporary file)\n";
        const std::string after = program + ": stopped by " + names[k] +
                                  " after its outputs were complete and in place\n";
        std::strncpy(interrupt_message[k][0], before.c_str(), sizeof interrupt_message[k][0] - 1);
        std::strncpy(interrupt_message[k][1], after.c_str(), sizeof interrupt_message[k][1] - 1);
    }
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
}

}  // namespace robomech
