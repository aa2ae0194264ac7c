// SPDX-License-Identifier: MIT
#include "simulation/forward_dynamics_integration.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "dynamics/joint_space_dynamics.hpp"
#include "math/input_error.hpp"

namespace robomech {
namespace odeint = boost::numeric::odeint;

namespace {

using State = std::vector<double>;

struct NonFiniteState : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The run used up IntegrationOptions::max_evaluations: the step collapsed or is far too small.
struct EvaluationBudgetExhausted : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct SolverName {
    const char* name;
    OdeSolver solver;
};
constexpr SolverName kSolverNames[] = {{"dopri5", OdeSolver::DormandPrince45},
                                       {"ode45", OdeSolver::DormandPrince45},
                                       {"rkck54", OdeSolver::CashKarp54},
                                       {"ode23", OdeSolver::CashKarp54},
                                       {"rkf78", OdeSolver::Fehlberg78},
                                       {"abm", OdeSolver::AdamsBashforthMoulton},
                                       {"ode113", OdeSolver::AdamsBashforthMoulton},
                                       {"rk4", OdeSolver::RungeKutta4},
                                       {"euler", OdeSolver::Euler}};

std::string describe_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    std::ostringstream text;
    text << "q = [" << q.transpose() << "], q̇ = [" << qd.transpose() << "]";
    return text.str();
}

// "at t = 0.52 s: q = [...], q̇ = [...]" (SI), where a failed run was last evaluated.
std::string describe_where(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    std::ostringstream text;
    text << "at t = " << t << " s: " << describe_state(q, qd);
    return text.str();
}

}  // namespace

OdeSolver parse_ode_solver(const std::string& name) {
    for (const auto& entry : kSolverNames)
        if (name == entry.name) return entry.solver;
    throw InputError(
        "unknown ODE solver '" + name +
        "': expected dopri5 (ode45), rkck54 (ode23), rkf78, abm (ode113), rk4 or euler");
}

std::string to_string(OdeSolver solver) {
    switch (solver) {
        case OdeSolver::DormandPrince45:
            return "dopri5";
        case OdeSolver::CashKarp54:
            return "rkck54";
        case OdeSolver::Fehlberg78:
            return "rkf78";
        case OdeSolver::AdamsBashforthMoulton:
            return "abm";
        case OdeSolver::RungeKutta4:
            return "rk4";
        default:
            return "euler";
    }
}

bool is_adaptive(OdeSolver solver) {
    return solver == OdeSolver::DormandPrince45 || solver == OdeSolver::CashKarp54 ||
           solver == OdeSolver::Fehlberg78;
}

namespace {

void check_integration_input(int n, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
                             double t_end, const IntegrationOptions& options) {
    if (q0.size() != n || qd0.size() != n)
        throw std::invalid_argument("integrate_forward_dynamics: q0, qd0 sized for another robot");
    if (!(t_end > 0.0) || !std::isfinite(t_end))
        throw InputError("integration: the time span must be a finite number > 0");
    if (!(options.step_ratio >= kMinStepRatio && options.step_ratio <= 1.0))
        throw InputError(
            "integration: the step ratio (max step / time span) must lie in [1e-4, 1], "
            "got " +
            std::to_string(options.step_ratio));
    if (options.frames < 2) throw InputError("integration: at least 2 frames are needed");
    if (options.max_evaluations <= 0)
        throw std::invalid_argument("integrate_forward_dynamics: max_evaluations must be > 0");
}

// x = (q, q̇), the integrator's state.
State make_integrator_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const Eigen::Index n = q.size();
    State x(static_cast<std::size_t>(2 * n));
    for (Eigen::Index i = 0; i < n; ++i) {
        x[static_cast<std::size_t>(i)] = q[i];
        x[static_cast<std::size_t>(n + i)] = qd[i];
    }
    return x;
}

// Integrates dx/dt = right_hand_side(x, t) from times.front() with `options.solver`, calling
// `observer` at every one of `times`; returns the solver's step count.
template <typename RightHandSide, typename Observer>
long integrate_with_solver(const IntegrationOptions& options, double t_end,
                           RightHandSide right_hand_side, State& x,
                           const std::vector<double>& times, Observer observer) {
    const double step = options.step_ratio * t_end;
    const double abs_tol = options.absolute_tolerance, rel_tol = options.relative_tolerance;
    // A fixed-step solver also steps onto every frame's time.
    const double fixed_step = std::min(step, t_end / (options.frames - 1));
    // Odeint's own guard counts steps between two samples; the evaluation budget bounds the run.
    odeint::max_step_checker checker(
        static_cast<int>(std::min<long>(options.max_evaluations, 2'000'000'000)));
    switch (options.solver) {
        case OdeSolver::DormandPrince45:
            return static_cast<long>(odeint::integrate_times(
                odeint::make_dense_output(abs_tol, rel_tol, step,
                                          odeint::runge_kutta_dopri5<State>()),
                right_hand_side, x, times.begin(), times.end(), step / 10, observer, checker));
        case OdeSolver::CashKarp54:
            return static_cast<long>(odeint::integrate_times(
                odeint::make_controlled(abs_tol, rel_tol, step,
                                        odeint::runge_kutta_cash_karp54<State>()),
                right_hand_side, x, times.begin(), times.end(), step / 10, observer, checker));
        case OdeSolver::Fehlberg78:
            return static_cast<long>(odeint::integrate_times(
                odeint::make_controlled(abs_tol, rel_tol, step,
                                        odeint::runge_kutta_fehlberg78<State>()),
                right_hand_side, x, times.begin(), times.end(), step / 10, observer, checker));
        case OdeSolver::AdamsBashforthMoulton: {
            odeint::adams_bashforth_moulton<5, State> stepper;
            return static_cast<long>(odeint::integrate_times(stepper, right_hand_side, x,
                                                             times.begin(), times.end(), fixed_step,
                                                             observer, checker));
        }
        case OdeSolver::RungeKutta4:
            return static_cast<long>(
                odeint::integrate_times(odeint::runge_kutta4<State>(), right_hand_side, x,
                                        times.begin(), times.end(), fixed_step, observer, checker));
        case OdeSolver::Euler:
            return static_cast<long>(
                odeint::integrate_times(odeint::euler<State>(), right_hand_side, x, times.begin(),
                                        times.end(), fixed_step, observer, checker));
    }
    return 0;
}

// A run that stopped early keeps only the frames it recorded.
void keep_recorded_frames(IntegratedMotion& motion, int recorded) {
    const Eigen::Index n = motion.Q.rows();
    motion.t.conservativeResize(recorded);
    motion.Q.conservativeResize(n, recorded);
    motion.Qd.conservativeResize(n, recorded);
}

}  // namespace

IntegratedMotion integrate_forward_dynamics(const Robot& robot, const Eigen::VectorXd& q0,
                                            const Eigen::VectorXd& qd0, const ActionLaw& actions,
                                            double t_end, const IntegrationOptions& options,
                                            const InverseDynamicsOptions& dynamics) {
    const int n = robot.dof();
    check_integration_input(n, q0, qd0, t_end, options);

    IntegratedMotion motion;
    motion.t = Eigen::VectorXd::LinSpaced(options.frames, 0.0, t_end);
    motion.Q = Eigen::MatrixXd::Zero(n, options.frames);
    motion.Qd = Eigen::MatrixXd::Zero(n, options.frames);

    long evaluations = 0;
    ChainDynamicsData data;  // the chain's storage, reused by every evaluation
    // Where the right-hand side was last evaluated: what a failure message reports.
    double last_t = 0.0;
    Eigen::VectorXd last_q = q0, last_qd = qd0;
    const auto right_hand_side = [&](const State& x, State& dxdt, double t) {
        const Eigen::Map<const Eigen::VectorXd> q(x.data(), n), qd(x.data() + n, n);
        if (evaluations >= options.max_evaluations) {
            throw EvaluationBudgetExhausted(
                "the step size collapsed: " + std::to_string(options.max_evaluations) +
                " evaluations of M(q) q̈ = F + φ did not reach the end, stopped " +
                describe_where(t, q, qd));
        }
        last_t = t;
        last_q = q;
        last_qd = qd;
        const Eigen::VectorXd phi = actions(t, q, qd);
        const Eigen::VectorXd qdd = compute_forward_dynamics(robot, q, qd, phi, dynamics, data);
        if (!qdd.allFinite() || !phi.allFinite() || !q.allFinite() || !qd.allFinite()) {
            std::ostringstream text;
            text << "the state became non-finite at t = " << t << " s: " << describe_state(q, qd);
            throw NonFiniteState(text.str());
        }
        for (int i = 0; i < n; ++i) {
            dxdt[i] = qd[i];
            dxdt[n + i] = qdd[i];
        }
        ++evaluations;
    };

    int recorded = 0;
    const auto observer = [&](const State& x, double t) {
        if (recorded >= options.frames) return;
        for (int i = 0; i < n; ++i) {
            motion.Q(i, recorded) = x[i];
            motion.Qd(i, recorded) = x[n + i];
        }
        ++recorded;
        if (options.on_progress) options.on_progress(t / t_end);
    };

    State x = make_integrator_state(q0, qd0);
    const std::vector<double> times(motion.t.data(), motion.t.data() + motion.t.size());
    try {
        motion.steps = integrate_with_solver(options, t_end, right_hand_side, x, times, observer);
        motion.completed = recorded == options.frames;
        if (!motion.completed) {
            motion.failure =
                "the integrator stopped before the end, " + describe_where(last_t, last_q, last_qd);
        }
    } catch (const NonFiniteState& e) {
        motion.failure = e.what();
    } catch (const EvaluationBudgetExhausted& e) {
        motion.failure = e.what();
    } catch (const odeint::no_progress_error& e) {
        motion.failure = std::string("the step size collapsed (") + e.what() + "), " +
                         describe_where(last_t, last_q, last_qd);
    } catch (const odeint::step_adjustment_error& e) {
        motion.failure = std::string("the step size collapsed (") + e.what() + "), " +
                         describe_where(last_t, last_q, last_qd);
    } catch (const std::runtime_error& e) {
        // e.g. a mass matrix that stopped being positive definite
        motion.failure = std::string(e.what()) + ", " + describe_where(last_t, last_q, last_qd);
    }
    if (!motion.completed && recorded < options.frames) keep_recorded_frames(motion, recorded);
    if (motion.steps == 0) motion.steps = evaluations;
    return motion;
}

}  // namespace robomech
