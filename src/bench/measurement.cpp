// SPDX-License-Identifier: MIT
#include "bench/measurement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace robomech::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_for(Engine& engine, Operation operation, const std::vector<BenchState>& pool,
                   int calls, double& checksum) {
    const Clock::time_point start = Clock::now();
    checksum += engine.run(operation, pool, calls);
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// The number of calls that lasts about `seconds`: doubled from 1 until a run lasts a tenth.
int calibrate(Engine& engine, Operation operation, const std::vector<BenchState>& pool,
              double seconds, double& checksum) {
    int calls = 1;
    for (;;) {
        const double elapsed = seconds_for(engine, operation, pool, calls, checksum);
        if (elapsed >= 0.1 * seconds || calls >= (1 << 26)) {
            const double per_call = elapsed / calls;
            return std::max(1, static_cast<int>(std::ceil(seconds / per_call)));
        }
        calls *= 2;
    }
}

std::vector<double> sorted(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values;
}

}  // namespace

double Timing::median() const {
    const std::vector<double> v = sorted(ns_per_call);
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
double Timing::min() const { return *std::min_element(ns_per_call.begin(), ns_per_call.end()); }
double Timing::max() const { return *std::max_element(ns_per_call.begin(), ns_per_call.end()); }

std::vector<Timing> time_interleaved(const std::vector<Engine*>& engines, Operation operation,
                                     const std::vector<BenchState>& pool,
                                     const TimingSettings& settings) {
    const int count = static_cast<int>(engines.size());
    std::vector<Timing> timings(count);
    for (int e = 0; e < count; ++e) {
        timings[e].engine = engines[e]->name();
        timings[e].calls = settings.fixed_calls > 0
                               ? settings.fixed_calls
                               : calibrate(*engines[e], operation, pool,
                                           settings.repetition_seconds, timings[e].checksum);
    }
    for (int r = 0; r < settings.repetitions; ++r)
        for (int k = 0; k < count; ++k) {
            const int e = (k + r) % count;
            Timing& timing = timings[e];
            const double seconds =
                seconds_for(*engines[e], operation, pool, timing.calls, timing.checksum);
            timing.ns_per_call.push_back(1e9 * seconds / timing.calls);
        }
    return timings;
}

}  // namespace robomech::bench
