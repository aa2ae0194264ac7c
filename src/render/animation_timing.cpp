// SPDX-License-Identifier: MIT
#include "render/animation_timing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace robomech {

std::vector<double> make_frame_times(double duration, double fps) {
    if (!(std::isfinite(duration) && duration >= 0.0))
        throw std::invalid_argument("animation duration must be a finite number >= 0 s");
    if (!(std::isfinite(fps) && fps > 0.0))
        throw std::invalid_argument("animation frame rate must be a finite number > 0");
    // A frame within a microsecond of the end is the end frame (no near-duplicate at T - ε).
    constexpr double kSameInstant = 1e-6;  // s
    std::vector<double> times;
    for (long k = 0;; ++k) {
        const double t = static_cast<double>(k) / fps;
        if (t >= duration - kSameInstant) break;
        times.push_back(t);
    }
    times.push_back(duration);
    return times;
}

Eigen::VectorXd interpolate_motion(const Eigen::VectorXd& t, const Eigen::MatrixXd& Q,
                                   const Eigen::MatrixXd& Qd, double time) {
    if (t.size() == 0 || Q.cols() != t.size() || Qd.cols() != t.size() || Qd.rows() != Q.rows())
        throw std::invalid_argument(
            "interpolate_motion: t, Q and Qd must have one column per sample");
    if (!(time > t[0])) return Q.col(0);
    if (!(time < t[t.size() - 1])) return Q.col(t.size() - 1);
    // The sample interval [t_a, t_b] holding `time`.
    const double* begin = t.data();
    const Eigen::Index b = std::upper_bound(begin, begin + t.size(), time) - begin;
    const Eigen::Index a = b - 1;
    const double h = t[b] - t[a];
    if (!(h > 0.0)) return Q.col(b);
    const double s = (time - t[a]) / h, s2 = s * s, s3 = s2 * s;
    // The cubic Hermite basis on [0, 1].
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
    const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    return h00 * Q.col(a) + h10 * h * Qd.col(a) + h01 * Q.col(b) + h11 * h * Qd.col(b);
}

}  // namespace robomech
