// SPDX-License-Identifier: MIT
#include "symbolic/symbolic_velocity.hpp"

#include <stdexcept>
#include <string>

#include "symbolic/evaluate.hpp"
#include "symbolic/trig_simplify.hpp"

namespace robomech::symbolic {

GiNaC::matrix make_symbolic_screw_in_own_frame(JointType type) {
    GiNaC::matrix L(4, 4);
    if (type == JointType::Revolute) {
        L(0, 1) = -1;  // [z]× with z = (0, 0, 1)
        L(1, 0) = 1;
    } else {
        L(2, 3) = 1;  // a slide along z
    }
    return L;
}

SymbolicChainVelocities compute_symbolic_velocities(const Robot& robot,
                                                    const SymbolicChainPoses& poses) {
    const int n = robot.dof();
    const std::vector<GiNaC::symbol> angles = revolute_variables(robot, poses.symbols);
    SymbolicChainVelocities v;
    v.L_0.push_back(GiNaC::matrix(4, 4));
    v.W_im1_i_in_0.push_back(GiNaC::matrix(4, 4));
    v.W_0.push_back(GiNaC::matrix(4, 4));
    for (int i = 1; i <= n; ++i) {
        const std::string index = std::to_string(i);
        v.qd.emplace_back("qd" + index, "\\dot{q}_{" + index + "}");
        // The frame whose z axis is joint i's: i-1 in the standard convention, i in Craig's.
        const GiNaC::matrix& M_0_a =
            poses.M_0[robot.convention == DhConvention::Modified ? i : i - 1];
        const GiNaC::matrix L =
            M_0_a.mul(make_symbolic_screw_in_own_frame(robot.joints[i - 1].dh.type))
                .mul(invert_rigid(M_0_a));
        v.L_0.push_back(simplify_trig(L, angles));
        v.W_im1_i_in_0.push_back(v.L_0[i].mul_scalar(v.qd.back()));
        v.W_0.push_back(simplify_trig(v.W_0[i - 1].add(v.W_im1_i_in_0[i]), angles));
    }
    return v;
}

GiNaC::matrix compute_symbolic_coriolis_term(const Robot& robot, const SymbolicChainPoses& poses,
                                             const SymbolicChainVelocities& velocities, int i) {
    if (i < 1 || i > robot.dof())
        throw std::out_of_range("compute_symbolic_coriolis_term: joint " + std::to_string(i) +
                                " is outside 1.." + std::to_string(robot.dof()));
    const GiNaC::matrix product = velocities.W_0[i - 1].mul(velocities.W_im1_i_in_0[i]);
    return simplify_trig(product.mul_scalar(2), revolute_variables(robot, poses.symbols));
}

GiNaC::exmap make_rate_values(const SymbolicChainVelocities& velocities,
                              const Eigen::VectorXd& qd) {
    return make_values(velocities.qd, qd, "make_rate_values");
}

}  // namespace robomech::symbolic
