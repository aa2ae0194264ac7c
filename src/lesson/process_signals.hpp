// SPDX-License-Identifier: MIT
// How a lesson process treats signals that concern its outputs. Kept apart from the lesson code
// because <signal.h> defines names (si_value) that other headers use as parameter names.
#pragma once

#include <string>

namespace robomech {

// Past a file-size limit (ulimit -f) a write then fails with EFBIG, which is reported naming the
// file, instead of the process dying of SIGXFSZ without a word. Programs it starts inherit it.
void report_file_size_limit_as_error();

// On SIGINT or SIGTERM: stops the gnuplot or ffmpeg it is waiting for, removes its staging
// folders (io/output_staging.hpp) and every temporary file it has named, says so on standard
// error ("PROGRAM: stopped by SIGINT; the previous outputs are unchanged ..."), and ends with
// the signal (exit status 128 + signal for the caller). The previous set of outputs is intact.
void clean_up_on_interrupt(const std::string& program);

}  // namespace robomech
