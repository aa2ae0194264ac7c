// SPDX-License-Identifier: MIT
#include "io/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <memory>

namespace robomech {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), active_(enabled && ::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double fraction) {
    if (!active_) return;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(50) && fraction < 1.0) return;
    last_draw_ = now;
    drawn_ = true;
    fraction = std::clamp(fraction, 0.0, 1.0);
    constexpr int kWidth = 40;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label_.c_str(), filled,
                 "########################################", kWidth - filled, "",
                 static_cast<int>(fraction * 100.0));
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (active_ && drawn_) {
        update(1.0);
        std::fprintf(stderr, "\n");
    }
    drawn_ = false;
    active_ = false;
}

std::function<void(double fraction)> make_progress_callback(std::string label) {
    // The bar and the last fraction belong to the callback the caller holds: nothing global.
    auto bar = std::make_shared<std::unique_ptr<ProgressBar>>();
    auto last = std::make_shared<double>(0.0);
    return [label = std::move(label), bar, last](double fraction) {
        if (!*bar || fraction < *last) *bar = std::make_unique<ProgressBar>(label);
        *last = fraction;
        (*bar)->update(fraction);
    };
}

}  // namespace robomech
