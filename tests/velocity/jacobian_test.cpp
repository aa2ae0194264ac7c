// SPDX-License-Identifier: MIT
#include "velocity/jacobian.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>

#include "io/robot_file.hpp"
#include "math/tolerances.hpp"
#include "math/units.hpp"
#include "support/random_states.hpp"
#include "velocity/acceleration.hpp"
#include "velocity/motion_fixtures.hpp"
#include "velocity/tcp_motion.hpp"

using namespace robomech;
using robomech::kFiniteDifferenceTol;
using robomech::kKinematicsTol;
using robomech::kMotionTol;
using robomech::test::max_abs;

namespace {

// The chain's motion with the tool Jacobian and its derivative.
struct Kinematics : test::ChainMotion {
    Eigen::MatrixXd J, J_dot;
};

Kinematics kinematics_at(const Robot& robot, const test::MotionState& s) {
    Kinematics k;
    static_cast<test::ChainMotion&>(k) = test::compute_chain_motion(robot, s);
    k.J = compute_tool_jacobian(k.poses, k.screws);
    k.J_dot = compute_tool_jacobian_derivative(k.poses, k.screws, k.velocities);
    return k;
}

// Every check of one state against the twin: J, a frame Jacobian of a random link and station,
// J q̇ against the twin's tool velocity and J q̈ + J̇ q̇ against its acceleration.
void check_against_twin(const Robot& robot, const SimbodyTwin& twin, test::RandomStates& random,
                        const test::MotionState& s) {
    const Kinematics k = kinematics_at(robot, s);
    const int n = robot.dof();
    REQUIRE(max_abs(k.J - twin.calc_tool_jacobian(s.q)) <= kKinematicsTol);
    const int body = 1 + static_cast<int>(random.uniform(0, n - 1e-9));
    const Eigen::Vector3d p_BS = random.uniform_vector(3, -0.3, 0.3);
    const Eigen::Vector3d P_0 = (k.poses.M_0[body].to_matrix() * p_BS.homogeneous()).head<3>();
    CAPTURE(body, p_BS);
    REQUIRE(max_abs(compute_frame_jacobian(k.screws, body, P_0) -
                    twin.calc_frame_jacobian(s.q, body, p_BS)) <= kKinematicsTol);
    const TwinMotion motion = twin.calc_motion(s.q, s.qd, s.qdd);
    Eigen::Matrix<double, 6, 1> twist, twist_rate;
    twist << motion.bodies[n].w_GB, motion.v_GT;
    twist_rate << motion.bodies[n].b_GB, motion.a_GT;
    REQUIRE(max_abs(k.J * s.qd - twist) <= kMotionTol);
    REQUIRE(max_abs(k.J * s.qdd + k.J_dot * s.qd - twist_rate) <= kMotionTol);
}

// J̇ q̇ by differences of the twin's own tool Jacobian along q + q̇ t: independent of our J.
double compare_J_dot_with_differences(const Robot& robot, const SimbodyTwin& twin,
                                      const test::MotionState& s) {
    const Kinematics k = kinematics_at(robot, s);
    const auto J_along = [&](double t) -> Eigen::MatrixXd {
        return twin.calc_tool_jacobian(s.q + s.qd * t);
    };
    const Eigen::MatrixXd J_dot_fd = test::differentiate(J_along);
    return std::max(max_abs(k.J_dot - J_dot_fd), max_abs(k.J_dot * s.qd - J_dot_fd * s.qd));
}

}  // namespace

TEST_CASE("Planar 2R Jacobian by hand: columns (z, z × (P - O_i))", "[jacobian]") {
    const double l1 = 0.5, l2 = 0.3;
    const Robot robot = test::planar_2r(l1, l2);
    Eigen::VectorXd q(2);
    q << 0.4, 1.2;
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    const Eigen::MatrixXd J = compute_tool_jacobian(poses, compute_screws(robot, poses));
    const double s1 = std::sin(0.4), c1 = std::cos(0.4), s12 = std::sin(1.6), c12 = std::cos(1.6);
    Eigen::MatrixXd expected(6, 2);
    // clang-format off
    expected << 0, 0,
                0, 0,
                1, 1,
                -l1 * s1 - l2 * s12, -l2 * s12,
                l1 * c1 + l2 * c12, l2 * c12,
                0, 0;
    // clang-format on
    CHECK(max_abs(J - expected) < 1e-15);
}

TEST_CASE("One prismatic joint: J = (0, 0, 0, 0, 0, 1), manipulability 1", "[jacobian]") {
    const Robot robot = test::one_joint(JointType::Prismatic, 0.3);
    const ChainPoses poses = compute_forward_kinematics(robot, Eigen::VectorXd::Constant(1, 0.2));
    const Eigen::MatrixXd J = compute_tool_jacobian(poses, compute_screws(robot, poses));
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 1);
    expected(5, 0) = 1;
    CHECK(J == expected);
    const JacobianProperties properties = compute_jacobian_properties(J);
    CHECK_FALSE(properties.determinant.has_value());
    CHECK(properties.manipulability == Approx(1.0).epsilon(1e-15));
    CHECK(properties.condition_number == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("The Jacobian agrees with Simbody's on 1000 states of the course robot",
          "[jacobian][simbody][course]") {
    const Robot robot = load_default_robot();
    const SimbodyTwin twin(robot);
    test::RandomStates random(451);
    for (int k = 0; k < 1000; ++k) {
        const test::MotionState s = test::draw_state(random, robot);
        CAPTURE(k, s.q, s.qd, s.qdd);
        check_against_twin(robot, twin, random, s);
    }
}

TEST_CASE("The Jacobian agrees with Simbody's on random 1..12-joint chains, both conventions",
          "[jacobian][simbody]") {
    test::RandomStates random(452);
    int states = 0;
    for (int n = 1; n <= 12; ++n)
        for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified})
            for (int chain = 0; chain < 3; ++chain) {
                const Robot robot = random.chain(n, convention);
                const SimbodyTwin twin(robot);
                for (int k = 0; k < 14; ++k, ++states) {
                    const test::MotionState s = test::draw_state(random, robot);
                    CAPTURE(n, convention == DhConvention::Standard, chain, s.q, s.qd, s.qdd);
                    check_against_twin(robot, twin, random, s);
                }
            }
    CHECK(states >= 1000);
}

TEST_CASE("The Jacobian against differences of the forward kinematics", "[jacobian][differences]") {
    test::RandomStates random(453);
    const Robot course = load_default_robot();
    for (int k = 0; k < 300; ++k) {
        const Eigen::VectorXd q = random.configuration(course);
        const ChainPoses poses = compute_forward_kinematics(course, q);
        CAPTURE(q);
        REQUIRE(max_abs(compute_tool_jacobian(poses, compute_screws(course, poses)) -
                        test::difference_tool_jacobian(course, q)) <= kFiniteDifferenceTol);
    }
    for (int n = 1; n <= 12; ++n)
        for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
            const Robot robot = random.chain(n, convention);
            for (int k = 0; k < 10; ++k) {
                const Eigen::VectorXd q = random.configuration(robot);
                const ChainPoses poses = compute_forward_kinematics(robot, q);
                CAPTURE(n, convention == DhConvention::Standard, q);
                REQUIRE(max_abs(compute_tool_jacobian(poses, compute_screws(robot, poses)) -
                                test::difference_tool_jacobian(robot, q)) <= kFiniteDifferenceTol);
            }
        }
}

TEST_CASE("J̇ and J̇ q̇ against differences of the twin's Jacobian along q + q̇ t",
          "[jacobian][differences][simbody]") {
    test::RandomStates random(454);
    const Robot course = load_default_robot();
    const SimbodyTwin course_twin(course);
    for (int k = 0; k < 300; ++k) {
        const test::MotionState s = test::draw_state(random, course);
        CAPTURE(k, s.q, s.qd);
        REQUIRE(compare_J_dot_with_differences(course, course_twin, s) <= kFiniteDifferenceTol);
    }
    for (int n = 1; n <= 12; ++n)
        for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
            const Robot robot = random.chain(n, convention);
            const SimbodyTwin twin(robot);
            for (int k = 0; k < 10; ++k) {
                const test::MotionState s = test::draw_state(random, robot);
                CAPTURE(n, convention == DhConvention::Standard, s.q, s.qd);
                REQUIRE(compare_J_dot_with_differences(robot, twin, s) <= kFiniteDifferenceTol);
            }
        }
}

TEST_CASE("J̇ q̇ is the twist rate at q̈ = 0 from the acceleration matrices", "[jacobian]") {
    test::RandomStates random(455);
    for (int n = 1; n <= 12; ++n) {
        const Robot robot =
            random.chain(n, n % 2 ? DhConvention::Standard : DhConvention::Modified);
        for (int k = 0; k < 20; ++k) {
            test::MotionState s = test::draw_state(random, robot);
            s.qdd.setZero();
            const Kinematics m = kinematics_at(robot, s);
            const Eigen::Matrix<double, 6, 1> rate =
                to_twist_rate(make_tcp_acceleration(m.poses, m.accelerations));
            CAPTURE(n, s.q, s.qd);
            CHECK(max_abs(m.J_dot * s.qd - rate) <= kMotionTol);
        }
    }
}

TEST_CASE("Determinant, singular values, condition number and manipulability agree",
          "[jacobian][properties]") {
    test::RandomStates random(456);
    for (int n = 1; n <= 12; ++n) {
        const Robot robot = random.chain(n);
        const Eigen::VectorXd q = random.configuration(robot);
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        const Eigen::MatrixXd J = compute_tool_jacobian(poses, compute_screws(robot, poses));
        const JacobianProperties p = compute_jacobian_properties(J);
        CAPTURE(n, q);
        REQUIRE(p.singular_values.size() == std::min(6, n));
        const double gram =
            n >= 6 ? (J * J.transpose()).determinant() : (J.transpose() * J).determinant();
        CHECK(p.manipulability * p.manipulability == Approx(gram).epsilon(1e-9).margin(1e-14));
        CHECK(p.condition_number ==
              Approx(p.singular_values[0] / p.singular_values[p.singular_values.size() - 1])
                  .epsilon(kRoundingTol));
        CHECK(p.determinant.has_value() == (n == 6));
        if (n == 6) CHECK(std::abs(*p.determinant) == Approx(p.manipulability).epsilon(1e-10));
        // The weakest joint motion moves the tool by σr along the weakest twist.
        const double sigma_r = p.singular_values[p.singular_values.size() - 1];
        CHECK(max_abs(J * p.weakest_joint_motion - sigma_r * p.weakest_twist) < 1e-12);
        CHECK(p.weakest_joint_motion.norm() == Approx(1.0).margin(kKinematicsTol));
    }
}

TEST_CASE("A Jacobian with a zero column has an infinite condition number",
          "[jacobian][properties]") {
    Eigen::MatrixXd J = Eigen::MatrixXd::Identity(6, 6);
    J.col(3).setZero();
    const JacobianProperties p = compute_jacobian_properties(J);
    CHECK(*p.determinant == 0.0);
    CHECK(std::isinf(p.condition_number));
    CHECK(p.manipulability == 0.0);
    CHECK(std::abs(p.weakest_joint_motion[3]) == Approx(1.0).margin(kKinematicsTol));
}

TEST_CASE("The Euler rate matrix E: ω of R(φ(t), θ(t), ψ(t)) by differences is E times the rates",
          "[jacobian][euler]") {
    test::RandomStates random(457);
    for (const EulerConvention convention : kEulerConventions)
        for (int k = 0; k < 100; ++k) {
            const Eigen::Vector3d angles = random.uniform_vector(3, -kPi, kPi);
            const Eigen::Vector3d rates = random.uniform_vector(3, -2, 2);
            const auto R = [&](double t) -> Eigen::MatrixXd {
                return make_rotation_from_euler(convention, angles + rates * t);
            };
            const Eigen::Matrix3d Omega = test::differentiate(R) * R(0).transpose();
            const Eigen::Matrix3d E = make_euler_rate_matrix(convention, angles);
            CAPTURE(to_string(convention), angles, rates);
            CHECK(max_abs(make_axial_vector(Omega) - E * rates) < kFiniteDifferenceTol);
            const double expected_det =
                convention == EulerConvention::XYZ ? std::cos(angles[1]) : -std::sin(angles[1]);
            CHECK(E.determinant() == Approx(expected_det).margin(1e-14));
        }
}

TEST_CASE("The analytic Jacobian gives the rates of the tool's Euler angles", "[jacobian][euler]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(458);
    int checked = 0;
    for (int k = 0; k < 600; ++k) {
        const test::MotionState s = test::draw_state(random, robot);
        const ChainPoses poses = compute_forward_kinematics(robot, s.q);
        const Eigen::MatrixXd J = compute_tool_jacobian(poses, compute_screws(robot, poses));
        const Eigen::Matrix3d R_0_t = poses.M_0_t.R;
        for (const EulerConvention convention : kEulerConventions) {
            const AnalyticJacobian analytic = compute_analytic_jacobian(J, R_0_t, convention);
            if (std::abs(analytic.E_determinant) < 0.05) continue;  // rates ill-conditioned there
            // The angles along q + q̇ t, unwrapped against the angles at t = 0.
            const auto angles = [&](double t) -> Eigen::MatrixXd {
                const Eigen::Matrix3d R = compute_forward_kinematics(robot, s.q + s.qd * t).M_0_t.R;
                Eigen::Vector3d a = to_euler_angles(convention, R).branch_1;
                for (int j = 0; j < 3; ++j)
                    a[j] = analytic.angles[j] + std::remainder(a[j] - analytic.angles[j], 2 * kPi);
                return a;
            };
            CAPTURE(k, to_string(convention), s.q, s.qd);
            CHECK_FALSE(analytic.singular);
            // Euler rates grow like 1/det E, and their higher derivatives faster: a shorter step.
            CHECK(max_abs(analytic.J_A.topRows<3>() * s.qd - test::differentiate(angles, 1e-4)) <
                  kFiniteDifferenceTol);
            CHECK(max_abs(analytic.J_A.bottomRows<3>() - J.bottomRows<3>()) == 0.0);
            CHECK(max_abs(analytic.E * analytic.J_A.topRows<3>() - J.topRows<3>()) < 1e-12);
            ++checked;
        }
    }
    CHECK(checked > 1000);
}

TEST_CASE("At the Euler singularity the analytic Jacobian is flagged and stays finite",
          "[jacobian][euler]") {
    // R = Ry(90°): XYZ is singular (θ = 90°); R = I: ZXZ and ZYZ are singular (θ = 0).
    test::RandomStates random(459);
    Eigen::MatrixXd J(6, 6);
    for (int c = 0; c < 6; ++c) J.col(c) = random.uniform_vector(6, -1, 1);
    const Eigen::Matrix3d Ry90 =
        make_rotation_from_euler(EulerConvention::XYZ, Eigen::Vector3d(0.3, kPi / 2, 0));
    for (const auto& [convention, R] :
         {std::pair{EulerConvention::XYZ, Ry90},
          std::pair{EulerConvention::ZXZ, Eigen::Matrix3d::Identity().eval()},
          std::pair{EulerConvention::ZYZ, Eigen::Matrix3d::Identity().eval()}}) {
        const AnalyticJacobian analytic = compute_analytic_jacobian(J, R, convention);
        CAPTURE(to_string(convention));
        CHECK(analytic.singular);
        CHECK(analytic.J_A.allFinite());
        CHECK(max_abs(analytic.J_A.topRows<3>()) < 10 * max_abs(J));
    }
}

TEST_CASE("A frame outside 1..n is refused", "[jacobian]") {
    const Robot robot = test::planar_2r(1, 1);
    const ChainPoses poses = compute_forward_kinematics(robot, Eigen::VectorXd::Zero(2));
    const ChainScrews screws = compute_screws(robot, poses);
    CHECK_THROWS_AS(compute_frame_jacobian(screws, 0, Eigen::Vector3d::Zero()), std::out_of_range);
    CHECK_THROWS_AS(compute_frame_jacobian(screws, 3, Eigen::Vector3d::Zero()), std::out_of_range);
}
