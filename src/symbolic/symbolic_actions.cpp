// SPDX-License-Identifier: MIT
#include "symbolic/symbolic_actions.hpp"

#include <stdexcept>
#include <string>

#include "symbolic/trig_simplify.hpp"

namespace robomech::symbolic {

GiNaC::matrix make_symbolic_gravity_acceleration_matrix(const Eigen::Vector3d& gravity_in_0) {
    GiNaC::matrix Hg(4, 4);
    for (int r = 0; r < 3; ++r) Hg(r, 3) = make_exact_number(gravity_in_0[r]);
    return Hg;
}

GiNaC::matrix make_skew_part(const GiNaC::matrix& X) { return X.sub(X.transpose()); }

GiNaC::matrix compute_symbolic_gravity_action(const Robot& robot, const SymbolicChainPoses& poses,
                                              int i, const GiNaC::matrix& J) {
    const int n = static_cast<int>(poses.M_0.size()) - 1;
    if (i < 1 || i > n)
        throw std::invalid_argument("compute_symbolic_gravity_action: link " + std::to_string(i) +
                                    " outside 1.." + std::to_string(n));
    const GiNaC::matrix& M_0_i = poses.M_0[i];
    const GiNaC::matrix J_0_i = M_0_i.mul(J).mul(M_0_i.transpose());
    const GiNaC::matrix Hg = make_symbolic_gravity_acceleration_matrix(robot.gravity_in_0);
    return simplify_trig(make_skew_part(Hg.mul(J_0_i)), revolute_variables(robot, poses.symbols));
}

}  // namespace robomech::symbolic
