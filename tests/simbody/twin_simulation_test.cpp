// SPDX-License-Identifier: MIT
// SimbodyTwin::simulate: Simbody's own integrator driven by our action law.
#include <catch2/catch.hpp>

#include "simbody/simbody_twin.hpp"
#include "support/random_states.hpp"

using namespace robomech;

TEST_CASE("simulate: a slider falls as q0 + v0 t + (g + F/m) t²/2", "[simbody][simulate]") {
    const Robot robot = test::make_single_joint_robot(JointType::Prismatic, 2.0);
    const SimbodyTwin twin(robot);
    const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
    const SimbodyTwin::ActionLaw push = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {
        return Eigen::VectorXd::Constant(1, 4.0).eval();  // 4 N up: a = -9.81 + 2
    };
    const Eigen::MatrixXd Q = twin.simulate(Eigen::VectorXd::Constant(1, 0.5),
                                            Eigen::VectorXd::Constant(1, 1.0), push, times);
    for (int k = 0; k < times.size(); ++k) {
        const double t = times[k];
        CHECK(Q(0, k) == Approx(0.5 + t + 0.5 * (-9.81 + 2.0) * t * t).margin(1e-9));
    }
}

TEST_CASE("simulate leaves the twin's other queries untouched", "[simbody][simulate]") {
    test::RandomStates random(171);
    const Robot robot = random.chain(4);
    const SimbodyTwin twin(robot);
    const Eigen::VectorXd q = random.configuration(robot), qd = random.velocities(robot);
    const Eigen::VectorXd qdd = random.accelerations(robot);
    const Eigen::VectorXd before = twin.calc_inverse_dynamics(q, qd, qdd);
    const SimbodyTwin::ActionLaw strong = [](double, const Eigen::VectorXd&,
                                             const Eigen::VectorXd&) {
        return Eigen::VectorXd::Constant(4, 50.0).eval();
    };
    const Eigen::MatrixXd Q = twin.simulate(q, qd, strong, Eigen::VectorXd::LinSpaced(3, 0.0, 0.1));
    CHECK(Q.allFinite());
    CHECK((twin.calc_inverse_dynamics(q, qd, qdd) - before).cwiseAbs().maxCoeff() == 0.0);
    CHECK((twin.calc_forward_dynamics(q, qd, before) - qdd).cwiseAbs().maxCoeff() < 1e-9);
}
