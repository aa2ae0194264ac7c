// SPDX-License-Identifier: MIT
#include "bench/kdl_chain.hpp"

#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include "model/dh.hpp"

namespace robomech::bench {
namespace {

KDL::Frame to_kdl(const Eigen::Matrix4d& M) {
    return KDL::Frame(KDL::Rotation(M(0, 0), M(0, 1), M(0, 2), M(1, 0), M(1, 1), M(1, 2), M(2, 0),
                                    M(2, 1), M(2, 2)),
                      KDL::Vector(M(0, 3), M(1, 3), M(2, 3)));
}

KDL::RigidBodyInertia to_kdl(const LinkInertia& inertia) {
    const Eigen::Matrix3d& I = inertia.inertia_about_com;
    const Eigen::Vector3d& c = inertia.com_in_link;
    // KDL takes the tensor about the centre of mass, its off-diagonal entries as they stand.
    return KDL::RigidBodyInertia(
        inertia.mass, KDL::Vector(c.x(), c.y(), c.z()),
        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

KDL::Joint make_joint(const Robot& robot, int i, const Eigen::Matrix4d& M_prev_at_zero) {
    const bool revolute = robot.joints[i - 1].dh.type == JointType::Revolute;
    if (robot.convention == DhConvention::Standard)
        return KDL::Joint(revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ);
    const Eigen::Vector3d origin = M_prev_at_zero.topRightCorner<3, 1>();
    const Eigen::Vector3d axis = M_prev_at_zero.block<3, 1>(0, 2);
    return KDL::Joint(KDL::Vector(origin.x(), origin.y(), origin.z()),
                      KDL::Vector(axis.x(), axis.y(), axis.z()),
                      revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
}

}  // namespace

KDL::Chain make_kdl_chain(const Robot& robot) {
    KDL::Chain chain;
    for (int i = 1; i <= robot.dof(); ++i) {
        // At q = 0 both conventions give M(i-1,i) = (joint motion) · M(i-1,i)(0).
        const Eigen::Matrix4d M_prev_at_zero =
            make_dh_transform(robot.convention, robot.joints[i - 1].dh, 0.0).to_matrix();
        chain.addSegment(KDL::Segment(robot.joints[i - 1].name,
                                      make_joint(robot, i, M_prev_at_zero), to_kdl(M_prev_at_zero),
                                      to_kdl(make_link_inertia(robot, i))));
    }
    chain.addSegment(
        KDL::Segment("tool", KDL::Joint(KDL::Joint::Fixed), to_kdl(robot.M_n_t.to_matrix())));
    return chain;
}

}  // namespace robomech::bench
