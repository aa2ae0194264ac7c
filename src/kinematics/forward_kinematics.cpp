// SPDX-License-Identifier: MIT
#include "kinematics/forward_kinematics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "math/homogeneous.hpp"

namespace robomech {
namespace {

void check_size(const Robot& robot, const Eigen::VectorXd& q) {
    if (q.size() != robot.dof())
        throw std::invalid_argument("compute_forward_kinematics: q has " +
                                    std::to_string(q.size()) + " values, the robot has " +
                                    std::to_string(robot.dof()) + " joints");
}

// cos αi and sin αi of joint i, remembered per joint index and thread: a robot's twists are
// constants, and their cosines would otherwise cost as much as the products. The remembered value
// is used only when αi is bit for bit the one it was computed from, so results never change.
struct TwistTrig {
    double alpha = 0.0, c = 1.0, s = 0.0;
};

// This thread's remembered twists, with room for joints 1..n (fetched once per call: a
// thread_local with a constructor is reached through a wrapper function).
TwistTrig* remembered_twists(int n) {
    thread_local std::vector<TwistTrig> remembered;
    if (static_cast<int>(remembered.size()) <= n) remembered.resize(n + 1);
    return remembered.data();
}

const TwistTrig& twist_trig(TwistTrig* remembered, int i, double alpha) {
    TwistTrig& t = remembered[i];
    if (t.alpha != alpha) t = {alpha, std::cos(alpha), std::sin(alpha)};
    return t;
}

// One joint's DH numbers at q: cos and sin of θi (computed once), of αi (remembered), ai, di
// (θi and di as model/dh.hpp's joint_theta and joint_d, which live in another translation unit).
struct DhJoint {
    double ct, st, ca, sa, a, d;
};

inline DhJoint make_dh_joint(const DhRow& row, double q, double ca, double sa) {
    const bool revolute = row.type == JointType::Revolute;
    const double theta = revolute ? q + row.theta : row.theta;
    return {std::cos(theta), std::sin(theta), ca, sa, row.a, revolute ? row.d : q + row.d};
}

// M(i-1,i): make_dh_rigid_transform's closed form.
inline RigidTransform make_dh_step(DhConvention convention, const DhJoint& j) {
    RigidTransform M;
    if (convention == DhConvention::Standard) {
        M.R << j.ct, -j.st * j.ca, j.st * j.sa,  //
            j.st, j.ct * j.ca, -j.ct * j.sa,     //
            0.0, j.sa, j.ca;
        M.p << j.a * j.ct, j.a * j.st, j.d;
    } else {
        M.R << j.ct, -j.st, 0.0,             //
            j.st * j.ca, j.ct * j.ca, -j.sa,  //
            j.st * j.sa, j.ct * j.sa, j.ca;
        M.p << j.a, -j.d * j.sa, j.d * j.ca;
    }
    return M;
}

// M0,i-1 · M(i-1,i) written column by column, the products by the elementary rotations only:
// standard R0,i-1 Rz(θ) Rx(α) and p + a x' + d z; modified R0,i-1 Rx(α) Rz(θ) and p + a x + d z''.
inline RigidTransform compose_with_dh(const RigidTransform& M, DhConvention convention,
                                      const DhJoint& j) {
    const auto x = M.R.col(0), y = M.R.col(1), z = M.R.col(2);
    RigidTransform out;
    if (convention == DhConvention::Standard) {
        const Eigen::Vector3d x1 = j.ct * x + j.st * y;  // R Rz(θ)
        const Eigen::Vector3d y1 = j.ct * y - j.st * x;
        out.R.col(0) = x1;
        out.R.col(1) = j.ca * y1 + j.sa * z;  // · Rx(α)
        out.R.col(2) = j.ca * z - j.sa * y1;
        out.p = M.p + j.a * x1 + j.d * z;
    } else {
        const Eigen::Vector3d y1 = j.ca * y + j.sa * z;  // R Rx(α)
        const Eigen::Vector3d z1 = j.ca * z - j.sa * y;
        out.R.col(0) = j.ct * x + j.st * y1;  // · Rz(θ)
        out.R.col(1) = j.ct * y1 - j.st * x;
        out.R.col(2) = z1;
        out.p = M.p + j.a * x + j.d * z1;
    }
    return out;
}

}  // namespace

RigidTransform make_dh_rigid_transform(DhConvention convention, const DhRow& row, double q,
                                       double ca, double sa) {
    return make_dh_step(convention, make_dh_joint(row, q, ca, sa));
}

RigidTransform compute_frames(const Robot& robot, const Eigen::VectorXd& q,
                              std::vector<RigidTransform>& M_0) {
    check_size(robot, q);
    const int n = robot.dof();
    M_0[0] = RigidTransform();
    TwistTrig* remembered = remembered_twists(n);
    for (int i = 1; i <= n; ++i) {
        const DhRow& row = robot.joints[i - 1].dh;
        const TwistTrig& twist = twist_trig(remembered, i, row.alpha);
        M_0[i] = compose_with_dh(M_0[i - 1], robot.convention,
                                 make_dh_joint(row, q[i - 1], twist.c, twist.s));
    }
    return M_0[n] * RigidTransform::from_matrix(robot.M_n_t);
}

void compute_forward_kinematics(const Robot& robot, const Eigen::VectorXd& q, ChainPoses& poses) {
    check_size(robot, q);
    const int n = robot.dof();
    poses.M_prev.resize(n + 1);
    poses.M_0.resize(n + 1);
    poses.M_prev[0].setIdentity();
    poses.M_0[0].setIdentity();
    RigidTransform M_0_i;
    TwistTrig* remembered = remembered_twists(n);
    for (int i = 1; i <= n; ++i) {
        const DhRow& row = robot.joints[i - 1].dh;
        const TwistTrig& twist = twist_trig(remembered, i, row.alpha);
        const DhJoint joint = make_dh_joint(row, q[i - 1], twist.c, twist.s);
        poses.M_prev[i] = make_dh_step(robot.convention, joint).to_matrix();
        M_0_i = compose_with_dh(M_0_i, robot.convention, joint);
        poses.M_0[i] = M_0_i.to_matrix();
    }
    poses.M_0_t = (M_0_i * RigidTransform::from_matrix(robot.M_n_t)).to_matrix();
}

ChainPoses compute_forward_kinematics(const Robot& robot, const Eigen::VectorXd& q) {
    ChainPoses poses;
    compute_forward_kinematics(robot, q, poses);
    return poses;
}

Eigen::Matrix4d compute_relative_pose(const ChainPoses& poses, int i, int j) {
    const int last = static_cast<int>(poses.M_0.size()) - 1;
    if (i < 0 || j < 0 || i > last || j > last)
        throw std::out_of_range("compute_relative_pose: frames must be in 0.." +
                                std::to_string(last));
    return invert_homogeneous(poses.M_0[i]) * poses.M_0[j];
}

}  // namespace robomech
