// SPDX-License-Identifier: MIT
// The benchmark's peers are the same robot as robomech's: the KDL chain and the MJCF model
// reproduce the tool pose, the Jacobian, M, φ, q̈ and the kinetic energy on the course robot and
// on random chains of both DH conventions with prismatic joints and payloads.
#include <catch2/catch.hpp>

#include "bench/agreement.hpp"
#include "bench/engine.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "model/dh.hpp"
#include "support/random_states.hpp"

using namespace robomech;
using namespace robomech::bench;

namespace {

void check_engine_against_robomech(const char* peer) {
    test::RandomStates random;
    for (const Robot& robot : random.robots_under_test(load_default_robot())) {
        std::unique_ptr<Engine> engine;
#ifdef ROBOMECH_BENCH_HAVE_KDL
        if (std::string(peer) == "kdl") engine = make_kdl_engine(robot);
#endif
#ifdef ROBOMECH_BENCH_HAVE_MUJOCO
        if (std::string(peer) == "mujoco") engine = make_mujoco_engine(robot);
#endif
        if (!engine) {
            WARN(peer << " not built: nothing to check");
            return;
        }
        const std::unique_ptr<Engine> reference = make_robomech_engine(robot);
        for (int k = 0; k < 3; ++k) {
            BenchState state;
            state.q = random.configuration(robot);
            state.qd = random.velocities(robot);
            state.qdd = random.accelerations(robot);
            state.phi = compute_joint_actions(robot, state.q, state.qd, state.qdd);
            CAPTURE(robot.name, to_string(robot.convention), state.q.transpose(),
                    state.qd.transpose(), state.qdd.transpose());
            const EngineResults ours = reference->evaluate(state);
            const EngineResults theirs = engine->evaluate(state);
            CHECK(relative_difference(theirs.M_0_t, ours.M_0_t, true) <= robomech::kKinematicsTol);
            CHECK(relative_difference(theirs.tool_jacobian, ours.tool_jacobian, true) <=
                  robomech::kKinematicsTol);
            CHECK(relative_difference(theirs.M, ours.M, false) <= robomech::kDynamicsTol);
            CHECK(relative_difference(theirs.phi, ours.phi, false) <= robomech::kDynamicsTol);
            CHECK(relative_difference(theirs.qdd, ours.qdd, false) <= robomech::kDynamicsTol);
            CHECK(theirs.kinetic_energy ==
                  Approx(ours.kinetic_energy).epsilon(robomech::kDynamicsTol));
        }
    }
}

}  // namespace

TEST_CASE("The KDL chain reproduces robomech's pose, Jacobian, M, actions and accelerations",
          "[bench][kdl]") {
    check_engine_against_robomech("kdl");
}

TEST_CASE("The MJCF model reproduces robomech's pose, Jacobian, M, actions and accelerations",
          "[bench][mujoco]") {
    check_engine_against_robomech("mujoco");
}

TEST_CASE("The agreement check flags a mass matrix off by more than the tolerance",
          "[bench][agreement]") {
    const Robot robot = load_default_robot();
    test::RandomStates random;
    BenchState state;
    state.q = random.configuration(robot);
    state.qd = random.velocities(robot);
    state.qdd = random.accelerations(robot);
    state.phi = compute_joint_actions(robot, state.q, state.qd, state.qdd);
    const EngineResults ours = make_robomech_engine(robot)->evaluate(state);
    CHECK(compare_results("same", {ours}, {ours}).passed());
    EngineResults off = ours;
    off.M(2, 4) += 1e-8 * ours.M.cwiseAbs().maxCoeff();
    off.M(4, 2) = off.M(2, 4);
    const Agreement agreement = compare_results("off", {ours}, {off});
    CHECK_FALSE(agreement.passed());
    for (const Comparison& c : agreement.comparisons) CHECK(c.passed() == (c.quantity != "M"));
}
