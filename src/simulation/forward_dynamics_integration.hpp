// SPDX-License-Identifier: MIT
// Forward dynamics integrated in time (course notes Part 5, "Forward Dynamics"): the state
// x = (q, q̇) obeys ẋ = (q̇, M(q)⁻¹ (F(q, q̇) + φ(t, q, q̇))), integrated with Boost.Odeint.
// The course's MATLAB solvers map to: ode45 → Dormand-Prince 4(5); ode23 (a cheaper adaptive
// step) → Cash-Karp 5(4) stands in for it (Odeint has no Bogacki-Shampine 2(3)); ode113 →
// Adams-Bashforth-Moulton; plus Fehlberg 7(8), classical Runge-Kutta 4 and explicit Euler (not
// reliable, as the course says). The maximum step is a ratio of the time span (the course's stepX).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "model/robot.hpp"

namespace robomech {

enum class OdeSolver {
    DormandPrince45,
    CashKarp54,
    Fehlberg78,
    AdamsBashforthMoulton,
    RungeKutta4,
    Euler
};

// "dopri5" (or "ode45"), "rkck54" ("ode23"), "rkf78", "abm" ("ode113"), "rk4", "euler".
// Throws InputError naming the allowed names.
OdeSolver parse_ode_solver(const std::string& name);
std::string to_string(OdeSolver solver);
bool is_adaptive(OdeSolver solver);

// The smallest step_ratio: 10⁴ steps of the slowest solver (rkf78, 13 evaluations each) stay well
// inside the default evaluation budget below.
constexpr double kMinStepRatio = 1e-4;

struct IntegrationOptions {
    OdeSolver solver = OdeSolver::DormandPrince45;
    double step_ratio = 0.01;  // max step (adaptive) or the step (fixed) = ratio × time span
    double absolute_tolerance = 1e-10;
    double relative_tolerance = 1e-10;
    int frames = 101;  // samples returned, t = 0 .. t_end evenly
    // Told the fraction of the time span done (0..1) after each sample: how a program shows
    // progress (io/progress_bar.hpp's make_progress_callback); empty by default.
    std::function<void(double fraction)> on_progress;
    // At most this many evaluations of M(q) q̈ = F + φ in the whole run (the course robot takes
    // ~1.4 µs each, so the default stops within seconds). A step size that collapses, or a step
    // so small that the run would take hours, ends the run instead of hanging it. Lesson 7 needs
    // about 2,300 with dopri5 and at most ~270,000 (rkf78 stopping at 20,000 frames).
    long max_evaluations = 1'000'000;
};

struct IntegratedMotion {
    Eigen::VectorXd t;   // frames
    Eigen::MatrixXd Q;   // n x frames
    Eigen::MatrixXd Qd;  // n x frames
    long steps = 0;      // integrator steps taken (right-hand-side evaluations for Euler/RK4/ABM)
    bool completed = false;
    std::string failure;  // why it stopped early, with the time and state where it did
};

// Integrates from (q0, qd0) at t = 0 to t_end > 0. A non-finite state, a step-size collapse or
// an exhausted evaluation budget ends the run with completed = false, the samples reached so far
// and a failure naming the time and the state where it stopped (never a hang).
IntegratedMotion integrate_forward_dynamics(const Robot& robot, const Eigen::VectorXd& q0,
                                            const Eigen::VectorXd& qd0, const ActionLaw& actions,
                                            double t_end, const IntegrationOptions& options,
                                            const InverseDynamicsOptions& dynamics = {});

}  // namespace robomech
