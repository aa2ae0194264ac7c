// SPDX-License-Identifier: MIT
#include "model/robot.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace robomech {

LinkInertia combine_link_inertias(const LinkInertia& a, const LinkInertia& b) {
    const Real mass = a.mass + b.mass;
    if (mass <= 0.0) return a;
    LinkInertia sum;
    sum.mass = mass;
    sum.com_in_link = (a.mass * a.com_in_link + b.mass * b.com_in_link) / mass;
    const auto shifted = [&](const LinkInertia& part) {
        const Vector3 r = part.com_in_link - sum.com_in_link;
        return Matrix3(part.inertia_about_com +
                       part.mass * (r.squaredNorm() * Matrix3::Identity() - r * r.transpose()));
    };
    sum.inertia_about_com = shifted(a) + shifted(b);
    return sum;
}

LinkInertia express_link_inertia(const LinkInertia& inertia, const RigidTransform& M_new_old) {
    LinkInertia moved = inertia;
    moved.com_in_link = M_new_old.apply(inertia.com_in_link);
    moved.inertia_about_com = M_new_old.R * inertia.inertia_about_com * M_new_old.R.transpose();
    return moved;
}

void DhRow::set_alpha(Real alpha) {
    alpha_ = alpha;
    cos_alpha_ = cos(alpha);
    sin_alpha_ = sin(alpha);
}

LinkInertia make_last_link_with_payload(const Robot& robot) {
    LinkInertia payload = robot.payload.full_load;
    payload.mass *= robot.payload.ratio;
    payload.inertia_about_com *= robot.payload.ratio;
    return combine_link_inertias(robot.links.back().inertia, payload);
}

Robot with_payload_ratio(const Robot& robot, Real ratio) {
    if (!(ratio >= 0.0 && ratio <= 1.0))
        throw std::invalid_argument("payload ratio must be in [0, 1], got " +
                                    std::to_string(static_cast<double>(ratio)));
    Robot copy = robot;
    copy.payload.ratio = ratio;
    return copy;
}

LinkInertia make_link_inertia(const Robot& robot, int i) {
    if (i < 1 || i > robot.dof())
        throw std::out_of_range("link index " + std::to_string(i) + " outside 1.." +
                                std::to_string(robot.dof()));
    if (i == robot.dof()) return make_last_link_with_payload(robot);
    return robot.links[i - 1].inertia;
}

void throw_joint_vector_size_error(const char* function, const char* name, Eigen::Index size,
                                   int joints) {
    throw std::invalid_argument(std::string(function) + ": " + name + " has " +
                                std::to_string(size) + " values, the robot has " +
                                std::to_string(joints) + " joints");
}

}  // namespace robomech
