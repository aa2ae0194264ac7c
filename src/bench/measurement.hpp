// SPDX-License-Identifier: MIT
// How a time is taken: each engine's `run` is first calibrated to a number of calls that lasts
// about `repetition_seconds`, then every repetition times each engine once, engines in turn (the
// order rotating), so a drift of the machine's speed touches all of them alike. The result per
// engine is the median, minimum and maximum over the repetitions of the time per call.
#pragma once

#include <string>
#include <vector>

#include "bench/engine.hpp"

namespace robomech::bench {

struct TimingSettings {
    int repetitions = 15;
    int fixed_calls = 0;  // > 0: this many calls per repetition, no calibration (ctest)
    double repetition_seconds = 0.012;
};

struct Timing {
    std::string engine;
    int calls = 0;                    // calls per repetition
    std::vector<double> ns_per_call;  // one per repetition
    double checksum = 0.0;            // every result of every call, folded
    double median() const;
    double min() const;
    double max() const;
};

// Times `operation` on every engine in `engines` (all of which support it), interleaved.
std::vector<Timing> time_interleaved(const std::vector<Engine*>& engines, Operation operation,
                                     const std::vector<BenchState>& pool,
                                     const TimingSettings& settings);

}  // namespace robomech::bench
