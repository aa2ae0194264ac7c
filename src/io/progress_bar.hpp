// SPDX-License-Identifier: MIT
// A progress bar on the terminal for long runs (integration, rendering an animation). It draws
// only when standard error is a terminal, so logs and tests stay clean, and at most ~20 times a
// second.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace robomech {

class ProgressBar {
public:
    // `label` is printed before the bar; `enabled` false silences it (e.g. --quiet).
    explicit ProgressBar(std::string label, bool enabled = true);
    ~ProgressBar();  // finishes the line if anything was drawn

    // fraction in [0, 1].
    void update(double fraction);
    void finish();

private:
    std::string label_;
    bool active_ = false;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point last_draw_;
};

// A progress callback for a computation that reports the fraction done (0..1): it draws a bar
// labelled `label`, and starts a new one whenever the fraction goes back (a new run).
std::function<void(double fraction)> make_progress_callback(std::string label);

}  // namespace robomech
