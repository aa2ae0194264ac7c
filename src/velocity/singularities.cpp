// SPDX-License-Identifier: MIT
#include "velocity/singularities.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "math/units.hpp"
#include "velocity/jacobian.hpp"

namespace robomech {
namespace {

constexpr double kAxesMeetTolerance = 1e-9;  // m
// det B(q5 + δ) = a cos δ + b sin δ with a, b of unit vectors: an amplitude below this is a wrist
// whose det B does not change with joint 5 (two wrist axes parallel to u5 for good).
constexpr double kWristAmplitudeTolerance = 1e-12;
// |u4 × u6| below this at the singular value: the first and last wrist axes are parallel.
constexpr double kAxesAlignedTolerance = 1e-9;
// A zero of det B this close above -π/2 is reported as the one at +π/2 (rounding of q5 + δ0).
constexpr double kHalfTurnEdge = 1e-12;  // rad
// Gauss-Newton towards W on axis 1: at most this many steps from one start, and a start whose
// step shrinks below kStalledStep (rad or m) with W still off the axis has found the nearest
// point of W's reach to the axis, not the axis.
constexpr int kMaxShoulderSteps = 50;
constexpr double kStalledStep = 1e-14;
// Below this singular value of ∂r/∂(q2, q3) relative to the largest, a direction is taken as one
// that does not move W across the axis (the minimum-norm step leaves it alone).
constexpr double kShoulderRankThreshold = 1e-10;
// The grid of starts over the limits of joints 2 and 3: kShoulderGrid x kShoulderGrid.
constexpr int kShoulderGrid = 5;

ChainScrews compute_screws_at(const Robot& robot, const Eigen::VectorXd& q) {
    return compute_screws(robot, compute_forward_kinematics(robot, q));
}

// The part of W - P1 across axis 1 and its derivatives by q2 and q3 (the columns of C, the
// velocities of W per unit rate, seen across the axis).
struct AcrossFirstAxis {
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 3, 2> dr_dq = Eigen::Matrix<double, 3, 2>::Zero();
};

AcrossFirstAxis compute_across_first_axis(const Robot& robot, const Eigen::VectorXd& q) {
    const ChainScrews screws = compute_screws_at(robot, q);
    const WristDecoupling w = compute_wrist_decoupling(screws);
    const ScrewAxis axis = to_screw_axis(screws.L_0[1]);
    const Eigen::Matrix3d across =
        Eigen::Matrix3d::Identity() - axis.direction * axis.direction.transpose();
    AcrossFirstAxis result;
    result.r = across * (w.wrist_centre_0 - axis.point);
    result.dr_dq = across * w.C.rightCols<2>();
    return result;
}

// Gauss-Newton from q on q2, q3 until W is on axis 1; false when it stalls or runs out of steps.
bool move_wrist_centre_onto_first_axis(const Robot& robot, Eigen::VectorXd& q) {
    for (int step = 0; step < kMaxShoulderSteps; ++step) {
        const AcrossFirstAxis now = compute_across_first_axis(robot, q);
        if (now.r.norm() < kOnAxisTolerance) return true;
        Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 3, 2>> solver;
        solver.setThreshold(kShoulderRankThreshold);
        solver.compute(now.dr_dq);
        const Eigen::Vector2d dq = solver.solve(-now.r);
        if (!dq.allFinite() || dq.norm() < kStalledStep) return false;
        q.segment<2>(1) += dq;
    }
    return compute_across_first_axis(robot, q).r.norm() < kOnAxisTolerance;
}

// The first start is q itself, then a grid over the limits of joints 2 and 3.
std::vector<Eigen::VectorXd> make_shoulder_starts(const Robot& robot, const Eigen::VectorXd& q) {
    std::vector<Eigen::VectorXd> starts = {q};
    const JointLimits& l2 = robot.joints[1].limits;
    const JointLimits& l3 = robot.joints[2].limits;
    for (int i = 0; i < kShoulderGrid; ++i)
        for (int k = 0; k < kShoulderGrid; ++k) {
            Eigen::VectorXd start = q;
            start[1] = l2.q_min + i * (l2.q_max - l2.q_min) / (kShoulderGrid - 1);
            start[2] = l3.q_min + k * (l3.q_max - l3.q_min) / (kShoulderGrid - 1);
            starts.push_back(start);
        }
    return starts;
}

}  // namespace

bool is_within_limits(JointType type, const JointLimits& limits, double value, double* within) {
    double moved = value;
    if (type == JointType::Revolute)
        moved = value + 2 * kPi * std::ceil((limits.q_min - value) / (2 * kPi));
    if (moved > limits.q_max || moved < limits.q_min) return false;
    if (within) *within = moved;
    return true;
}

WristSingularity find_wrist_singularity(const Robot& robot, const Eigen::VectorXd& q) {
    WristSingularity found;
    const WristDecoupling w = compute_wrist_decoupling(compute_screws_at(robot, q));
    if (!w.spherical_wrist) return found;
    const Eigen::Vector3d u4 = w.B.col(0), u5 = w.B.col(1), u6 = w.B.col(2);
    const Eigen::Vector3d u6_across = u6 - u5.dot(u6) * u5;  // the part of u6 that turns
    const double a = u4.dot(u5.cross(u6)), b = -u4.dot(u6_across);
    if (std::hypot(a, b) < kWristAmplitudeTolerance) return found;
    const double delta = std::atan2(-a, b);  // a cos δ + b sin δ = 0
    found.found = true;
    found.joint = 5;
    double first = std::remainder(q[4] + delta, kPi);  // in [-π/2, π/2]
    if (first < -kPi / 2 + kHalfTurnEdge) first += kPi;
    found.values = {first, first > 0 ? first - kPi : first + kPi};
    const Eigen::Vector3d u6_there =
        (u6 - u6_across) + std::cos(delta) * u6_across + std::sin(delta) * u5.cross(u6_across);
    found.axes_aligned = u4.cross(u6_there).norm() < kAxesAlignedTolerance;
    const Joint& wrist = robot.joints[4];
    double chosen = found.values[0];
    for (int k = 1; k >= 0; --k) {
        double within = 0.0;
        found.within_limits[k] =
            is_within_limits(wrist.dh.type, wrist.limits, found.values[k], &within);
        if (found.within_limits[k]) chosen = within;
    }
    found.q_singular = q;
    found.q_singular[4] = chosen;
    return found;
}

ShoulderSingularity find_shoulder_singularity(const Robot& robot, const Eigen::VectorXd& q) {
    ShoulderSingularity found;
    if (robot.dof() != 6 || robot.joints[0].dh.type != JointType::Revolute ||
        !compute_wrist_decoupling(compute_screws_at(robot, q)).spherical_wrist)
        return found;
    for (Eigen::VectorXd x : make_shoulder_starts(robot, q)) {
        if (!move_wrist_centre_onto_first_axis(robot, x)) continue;
        if (!found.found) found.q_singular = x;
        found.found = true;
        double q2 = 0.0, q3 = 0.0;
        if (is_within_limits(robot.joints[1].dh.type, robot.joints[1].limits, x[1], &q2) &&
            is_within_limits(robot.joints[2].dh.type, robot.joints[2].limits, x[2], &q3)) {
            found.within_limits = true;
            found.q_singular = x;
            found.q_singular[1] = q2;
            found.q_singular[2] = q3;
            return found;
        }
    }
    return found;
}

DeterminantRange compute_determinant_range(const Robot& robot, const Eigen::VectorXd& q, int joint,
                                           int samples) {
    if (joint < 1 || joint > robot.dof() || samples < 1)
        throw std::out_of_range("compute_determinant_range: joint " + std::to_string(joint) +
                                " outside 1.." + std::to_string(robot.dof()) + " or samples " +
                                std::to_string(samples) + " < 1");
    const JointLimits& limits = robot.joints[joint - 1].limits;
    std::vector<double> values;
    for (int k = 0; k <= samples; ++k)
        values.push_back(limits.q_min + k * (limits.q_max - limits.q_min) / samples);
    const std::vector<double> measures = compute_determinant_sweep(robot, q, joint, values);
    const auto [lo, hi] = std::minmax_element(measures.begin(), measures.end());
    DeterminantRange range;
    range.smallest = *lo;
    range.largest = *hi;
    range.depends_on_joint = *hi - *lo > kSweepChangeTolerance * std::max(1.0, std::abs(*hi));
    return range;
}

WristDecoupling compute_wrist_decoupling(const ChainScrews& screws) {
    WristDecoupling decoupling;
    if (screws.L_0.size() != 7) return decoupling;
    ScrewAxis axes[3];
    for (int k = 0; k < 3; ++k) {
        axes[k] = to_screw_axis(screws.L_0[4 + k]);
        if (screws.types[4 + k] != JointType::Revolute) return decoupling;
    }
    // The point nearest to the three axes, in least squares: Σ (I - u uᵀ)(W - P) = 0.
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d right = Eigen::Vector3d::Zero();
    for (const ScrewAxis& axis : axes) {
        const Eigen::Matrix3d projector =
            Eigen::Matrix3d::Identity() - axis.direction * axis.direction.transpose();
        normal += projector;
        right += projector * axis.point;
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
    if (!lu.isInvertible()) return decoupling;  // three parallel axes never meet in one point
    const Eigen::Vector3d W = lu.solve(right);
    for (const ScrewAxis& axis : axes) {
        const Eigen::Vector3d offset = W - axis.point;
        if ((offset - axis.direction * axis.direction.dot(offset)).norm() > kAxesMeetTolerance)
            return decoupling;
    }
    decoupling.spherical_wrist = true;
    decoupling.wrist_centre_0 = W;
    for (int k = 0; k < 3; ++k) {
        decoupling.C.col(k) = screws.L_0[1 + k].apply(W);
        decoupling.B.col(k) = axes[k].direction;
    }
    decoupling.arm_factor = decoupling.C.determinant();
    decoupling.wrist_factor = decoupling.B.determinant();
    return decoupling;
}

std::vector<double> compute_determinant_sweep(const Robot& robot, const Eigen::VectorXd& q,
                                              int joint, const std::vector<double>& values) {
    if (joint < 1 || joint > robot.dof())
        throw std::out_of_range("compute_determinant_sweep: joint " + std::to_string(joint) +
                                " outside 1.." + std::to_string(robot.dof()));
    std::vector<double> measures;
    Eigen::VectorXd q_swept = q;
    for (const double value : values) {
        q_swept[joint - 1] = value;
        const ChainPoses poses = compute_forward_kinematics(robot, q_swept);
        const JacobianProperties properties =
            compute_jacobian_properties(compute_tool_jacobian(poses, compute_screws(robot, poses)));
        measures.push_back(properties.determinant ? *properties.determinant
                                                  : properties.manipulability);
    }
    return measures;
}

}  // namespace robomech
