// SPDX-License-Identifier: MIT
// The benchmark's counted floating-point operations (bench/operation_counts.hpp, the counting
// build in src/bench/counting/): the counting build computes what the library computes, and its
// counts are the ones the source implies: forward kinematics costs the same per joint, so its
// count is affine in n, and one joint costs what model/dh.hpp's compose step spells out; the
// mass matrix's only quadratic term is one pseudo-scalar product per entry above the diagonal.
#ifdef ROBOMECH_BENCH_HAVE_COUNTING
#include "bench/operation_counts.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "dynamics/articulated_body.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/paul_inverse_kinematics.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"
#include "trajectory/synchronise.hpp"
#include "velocity/jacobian.hpp"
#include "velocity/screw.hpp"

namespace {

using namespace robomech;
using robomech_count::OperationCount;

robomech_count::StateDescription draw_counting_state(test::RandomStates& random,
                                                     const Robot& robot) {
    const Eigen::VectorXd q = random.configuration(robot);
    return {q,
            random.velocities(robot),
            random.accelerations(robot),
            random.uniform_vector(robot.dof(), -5.0, 5.0),
            random.uniform(0.0, 1.0),
            compute_forward_kinematics(robot, q).M_0_t.to_matrix()};
}

// A random chain of revolute joints only, in one convention.
Robot make_counting_revolute_chain(test::RandomStates& random, int n, DhConvention convention) {
    Robot robot = random.chain(n, convention);
    for (Joint& joint : robot.joints) {
        joint.dh.type = JointType::Revolute;
        joint.limits = {-kPi, kPi, 2.0, 4.0, 4.0};
    }
    return robot;
}

const OperationCount& find_counted(const robomech_count::CountedRun& run,
                                   const std::string& operation) {
    const auto found =
        std::find_if(run.counts.begin(), run.counts.end(),
                     [&](const OperationCount& c) { return c.operation == operation; });
    REQUIRE(found != run.counts.end());
    return *found;
}

OperationCount count_of(const Robot& robot, const robomech_count::StateDescription& state,
                        const std::string& operation) {
    return find_counted(robomech_count::count_operations(bench::describe_chain(robot), state),
                        operation);
}

// |counted - expected| relative to the size of `expected` (at least 1).
bool agrees_relatively(const Eigen::MatrixXd& counted, const Eigen::MatrixXd& expected,
                       double tolerance) {
    if (counted.rows() != expected.rows() || counted.cols() != expected.cols()) return false;
    const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    return (counted - expected).cwiseAbs().maxCoeff() <= tolerance * scale;
}

// robomech_engine.cpp's synchronised plan and its point at the fraction t of the plan's T.
Eigen::MatrixXd evaluate_bench_trajectory_point(const Robot& robot, double t) {
    Eigen::VectorXd q_a(robot.dof()), q_b(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
        const JointLimits& limits = robot.joints[i].limits;
        q_a[i] = 0.75 * limits.q_min + 0.25 * limits.q_max;
        q_b[i] = 0.25 * limits.q_min + 0.75 * limits.q_max;
    }
    const SynchronisedPlan plan = plan_synchronised(robot, ProfileKind::Quintic, q_a, q_b);
    Eigen::MatrixXd point(robot.dof(), 3);
    for (int i = 0; i < robot.dof(); ++i) {
        const ProfileState state = evaluate_profile(plan.joints[i].profile, t * plan.T);
        point.row(i) << state.q, state.qd, state.qdd;
    }
    return point;
}

void check_counted_results_match(const Robot& robot, const robomech_count::StateDescription& s) {
    const robomech_count::CountedResults r =
        robomech_count::count_operations(bench::describe_chain(robot), s).results;
    const ChainPoses poses = compute_forward_kinematics(robot, s.q);
    CHECK(agrees_relatively(r.M_0_t, poses.M_0_t.to_matrix(), kKinematicsTol));
    CHECK(agrees_relatively(r.tool_jacobian,
                            compute_tool_jacobian(poses, compute_screws(robot, poses)),
                            kKinematicsTol));
    CHECK(agrees_relatively(r.phi, compute_joint_actions(robot, s.q, s.qd, s.qdd), kDynamicsTol));
    CHECK(agrees_relatively(r.M, compute_mass_matrix(robot, s.q), kDynamicsTol));
    CHECK(agrees_relatively(r.qdd_composite, compute_forward_dynamics(robot, s.q, s.qd, s.phi),
                            kDynamicsTol));
    CHECK(agrees_relatively(r.qdd_articulated,
                            compute_forward_dynamics_articulated(robot, s.q, s.qd, s.phi),
                            kDynamicsTol));
    const double energy = compute_kinetic_energy(robot, s.q, s.qd);
    CHECK(std::abs(r.kinetic_energy - energy) <= kDynamicsTol * std::max(1.0, std::abs(energy)));
    CHECK(agrees_relatively(r.trajectory_point, evaluate_bench_trajectory_point(robot, s.t),
                            kKinematicsTol));
    // Paul's solutions, for a robot of the course robot's family only.
    if (!describe_paul_family_mismatch(robot).empty()) {
        CHECK(r.ik_solutions.size() == 0);
        return;
    }
    const PaulIkResult ik = solve_paul_inverse_kinematics(robot, s.M_0_t, s.q);
    REQUIRE(r.ik_solutions.cols() == static_cast<int>(ik.solutions.size()));
    for (std::size_t k = 0; k < ik.solutions.size(); ++k)
        CHECK(agrees_relatively(r.ik_solutions.col(static_cast<int>(k)), ik.solutions[k].q,
                                kKinematicsTol));
}

}  // namespace

TEST_CASE("The counting build computes what the library computes", "[bench][counting]") {
    test::RandomStates random(20261224);
    const Robot course = load_default_robot();
    const std::vector<Robot> robots = {course, random.chain(7, DhConvention::Standard),
                                       random.chain(5, DhConvention::Modified)};
    for (const Robot& robot : robots)
        for (int k = 0; k < 3; ++k) {
            const robomech_count::StateDescription state = draw_counting_state(random, robot);
            CAPTURE(robot.name, k, state.q.transpose());
            check_counted_results_match(robot, state);
        }
}

TEST_CASE("One standard revolute joint's forward kinematics costs what dh.hpp spells out",
          "[bench][counting]") {
    test::RandomStates random(11);
    const Robot robot = make_counting_revolute_chain(random, 1, DhConvention::Standard);
    const OperationCount fk = count_of(robot, draw_counting_state(random, robot), "fk");
    // θ = q + θ0: 1 sum, then cos θ and sin θ: 2 calls. make_dh_transform: st·cα, st·sα, ct·cα,
    // ct·sα, a·ct, a·st: 6 products. compose_with_dh_transform, per row of R (3 rows): x1 and
    // y1 (4 products, 2 sums), the two α columns (4, 2), p + a x1 + d z (2, 2): 10 and 6.
    // The tool frame M0n M(n,t): R R (27 products, 18 sums), R p + p (9, 9).
    CHECK(fk.multiplications == 6 + 3 * 10 + 27 + 9);
    CHECK(fk.additions == 1 + 3 * 6 + 18 + 9);
    CHECK(fk.divisions == 0);
    CHECK(fk.calls == 2);
}

TEST_CASE("Forward kinematics' count grows by one joint's work per joint", "[bench][counting]") {
    test::RandomStates random(12);
    for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
        std::vector<OperationCount> counts;
        for (int n = 1; n <= 8; ++n) {
            const Robot robot = make_counting_revolute_chain(random, n, convention);
            counts.push_back(count_of(robot, draw_counting_state(random, robot), "fk"));
        }
        for (std::size_t k = 1; k < counts.size(); ++k) {
            CAPTURE(to_string(convention), k);
            // The one-joint case's work without the tool frame: 36 products, 19 sums, 2 calls.
            CHECK(counts[k].multiplications - counts[k - 1].multiplications == 36);
            CHECK(counts[k].additions - counts[k - 1].additions == 19);
            CHECK(counts[k].calls - counts[k - 1].calls == 2);
            CHECK(counts[k].divisions == 0);
        }
    }
}

TEST_CASE("The mass matrix's count grows quadratically, one pseudo-scalar product per entry",
          "[bench][counting]") {
    test::RandomStates random(13);
    for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
        std::vector<OperationCount> counts;
        for (int n = 1; n <= 8; ++n) {
            const Robot robot = make_counting_revolute_chain(random, n, convention);
            counts.push_back(count_of(robot, draw_counting_state(random, robot), "mass_matrix"));
        }
        for (std::size_t k = 2; k < counts.size(); ++k) {
            CAPTURE(to_string(convention), k);
            const auto second_difference = [&](long long OperationCount::*field) {
                return counts[k].*field - 2 * (counts[k - 1].*field) + counts[k - 2].*field;
            };
            // n (n - 1) / 2 entries above the diagonal, each Φ•L = C·ω + F·v: 6 products, 5 sums.
            CHECK(second_difference(&OperationCount::multiplications) == 6);
            CHECK(second_difference(&OperationCount::additions) == 5);
            CHECK(second_difference(&OperationCount::divisions) == 0);
            CHECK(second_difference(&OperationCount::calls) == 0);
        }
    }
}

TEST_CASE("The counts are the same on every run and at every state", "[bench][counting]") {
    test::RandomStates random(14);
    const Robot course = load_default_robot();
    const robomech_count::ChainDescription chain = bench::describe_chain(course);
    const robomech_count::StateDescription state = draw_counting_state(random, course);
    const robomech_count::CountedRun first = robomech_count::count_operations(chain, state);
    const robomech_count::CountedRun again = robomech_count::count_operations(chain, state);
    const robomech_count::CountedRun elsewhere =
        robomech_count::count_operations(chain, draw_counting_state(random, course));
    REQUIRE(first.counts.size() == 9);  // with inverse_kinematics: the course robot is Paul's
    for (std::size_t k = 0; k < first.counts.size(); ++k)
        for (const robomech_count::CountedRun* other : {&again, &elsewhere}) {
            const OperationCount& a = first.counts[k];
            const OperationCount& b = other->counts[k];
            CAPTURE(a.operation);
            CHECK(a.operation == b.operation);
            CHECK(a.multiplications == b.multiplications);
            CHECK(a.additions == b.additions);
            CHECK(a.divisions == b.divisions);
            CHECK(a.calls == b.calls);
            CHECK(a.multiplications > 0);
        }
}
#endif
