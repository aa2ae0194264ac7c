// SPDX-License-Identifier: MIT
#include "kinematics/ik_solution.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "kinematics/forward_kinematics.hpp"
#include "math/homogeneous.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"

namespace robomech {
namespace {

constexpr double kRangeMargin = 1e-12;
constexpr double kRigidityLimit = 1e-9;

std::string format_value(JointType type, double value) {
    std::ostringstream text;
    text.setf(std::ios::fixed);
    text.precision(4);
    if (type == JointType::Revolute)
        text << value * kDegreesPerRadian << "°";
    else
        text << value << " m";
    return text.str();
}

}  // namespace

VectorX wrap_into_ranges(const Robot& robot, const VectorX& q) {
    VectorX wrapped = q;
    for (int i = 0; i < robot.dof(); ++i) {
        if (robot.joints[i].dh.type != JointType::Revolute) continue;
        const JointLimits& limits = robot.joints[i].limits;
        for (const double shift : {0.0, 2 * kPi, -2 * kPi, 4 * kPi, -4 * kPi}) {
            const Real candidate = q[i] + shift;
            if (candidate >= limits.q_min - kRangeMargin &&
                candidate <= limits.q_max + kRangeMargin) {
                wrapped[i] = candidate;
                break;
            }
        }
    }
    return wrapped;
}

IkSolution make_ik_solution(const Robot& robot, const VectorX& q, const Matrix4& M_0_t_goal,
                            bool singular) {
    IkSolution solution;
    solution.q = q;
    solution.singular = singular;
    for (int i = 0; i < robot.dof(); ++i) {
        const JointLimits& limits = robot.joints[i].limits;
        const Real below = limits.q_min - q[i], above = q[i] - limits.q_max;
        if (below > kRangeMargin) solution.violations.push_back({i + 1, q[i], below});
        if (above > kRangeMargin) solution.violations.push_back({i + 1, q[i], above});
    }
    solution.admissible = solution.violations.empty() && q.allFinite();
    solution.pose_error =
        (compute_forward_kinematics(robot, q).M_0_t.to_matrix() - M_0_t_goal).cwiseAbs().maxCoeff();
    return solution;
}

int choose_nearest_admissible(const Robot& robot, const std::vector<IkSolution>& solutions,
                              const VectorX& q_from) {
    int best = -1;
    Real best_time = std::numeric_limits<double>::infinity();
    Real best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < solutions.size(); ++k) {
        if (!solutions[k].admissible) continue;
        const VectorX delta = solutions[k].q - q_from;
        Real time = 0.0;
        for (int i = 0; i < robot.dof(); ++i)
            time = std::max(time, abs(delta[i]) / robot.joints[i].limits.v_max);
        const Real distance = delta.norm();
        if (time < best_time - 1e-12 ||
            (abs(time - best_time) <= 1e-12 && distance < best_distance)) {
            best = static_cast<int>(k);
            best_time = time;
            best_distance = distance;
        }
    }
    return best;
}

std::string describe_violation(const Robot& robot, const JointViolation& violation) {
    const Joint& joint = robot.joints[violation.joint - 1];
    const JointType type = joint.dh.type;
    return "joint " + std::to_string(violation.joint) + " (" +
           (type == JointType::Revolute ? "revolute" : "prismatic") + ") would need q" +
           std::to_string(violation.joint) + " = " +
           format_value(type, static_cast<double>(violation.value)) + ", " +
           format_value(type, static_cast<double>(violation.excess)) + " beyond its range [" +
           format_value(type, static_cast<double>(joint.limits.q_min)) + ", " +
           format_value(type, static_cast<double>(joint.limits.q_max)) + "]";
}

void check_goal_pose(const Matrix4& M, const std::string& what) {
    if (!M.allFinite()) throw InputError(what + ": the pose has a non-finite entry");
    const Real error = measure_rigidity_error(M);
    if (error > kRigidityLimit) {
        std::ostringstream text;
        text << what << ": the rotation is not orthonormal with det +1 (largest deviation "
             << static_cast<double>(error) << ", allowed " << kRigidityLimit << ")";
        throw InputError(text.str());
    }
}

}  // namespace robomech
