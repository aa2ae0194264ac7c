// SPDX-License-Identifier: MIT
#include "model/dh.hpp"

#include <cmath>

namespace robomech {

RigidTransform make_dh_transform(DhConvention convention, const DhRow& row, Real q) {
    const Real theta = joint_theta(row, q);
    RigidTransform M_im1_i;
    make_dh_transform(convention, row, {cos(theta), sin(theta), joint_d(row, q)}, M_im1_i);
    return M_im1_i;
}

std::string to_string(JointType type) {
    return type == JointType::Revolute ? "revolute" : "prismatic";
}

std::string to_string(DhConvention convention) {
    return convention == DhConvention::Standard ? "standard" : "modified";
}

}  // namespace robomech
