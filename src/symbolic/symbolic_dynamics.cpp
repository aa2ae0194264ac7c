// SPDX-License-Identifier: MIT
#include "symbolic/symbolic_dynamics.hpp"

#include <stdexcept>

#include "symbolic/evaluate.hpp"
#include "symbolic/trig_simplify.hpp"

namespace robomech::symbolic {
namespace {

// L(i) in the frame whose z axis is the joint's axis: [[z]× 0; 0 0] or [0 z; 0 0].
GiNaC::matrix make_screw_in_own_frame(JointType type) {
    GiNaC::matrix L(4, 4);
    if (type == JointType::Revolute) {
        L(0, 1) = -1;
        L(1, 0) = 1;
    } else {
        L(2, 3) = 1;
    }
    return L;
}

GiNaC::ex trace_of(const GiNaC::matrix& m) {
    GiNaC::ex sum = 0;
    for (unsigned k = 0; k < m.rows(); ++k) sum += m(k, k);
    return sum;
}

// M_a_k = M(a,a+1) ... M(k-1,k), frame k seen from frame a (a <= k): the joints between only,
// so the entries stay short.
GiNaC::matrix make_pose_between(const SymbolicChainPoses& poses, int a, int k) {
    GiNaC::matrix M = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(4));
    for (int i = a + 1; i <= k; ++i) M = M.mul(poses.M_im1_i[i]);
    return M;
}

// Every joint's screw seen from every link frame k at or after it: L_i^(k) = M_k_a L(i) M_a_k,
// a the frame of joint i's axis. The mass matrix needs them in the link's own frame only, where
// its pseudo-inertia is a matrix of numbers: trace{L0i J0k L0jᵀ} = trace{Li^(k) J(k) Lj^(k)ᵀ}.
std::vector<std::vector<GiNaC::matrix>> make_screws_in_link_frames(
    const Robot& robot, const SymbolicChainPoses& poses, const std::vector<GiNaC::symbol>& angles) {
    const int n = robot.dof();
    std::vector<std::vector<GiNaC::matrix>> L(n + 1, std::vector<GiNaC::matrix>(n + 1));
    for (int i = 1; i <= n; ++i) {
        const int a = robot.convention == DhConvention::Modified ? i : i - 1;
        const GiNaC::matrix L_own = make_screw_in_own_frame(robot.joints[i - 1].dh.type);
        for (int k = std::max(i, a); k <= n; ++k) {
            const GiNaC::matrix M_a_k = make_pose_between(poses, a, k);
            L[i][k] = simplify_trig(invert_rigid(M_a_k).mul(L_own).mul(M_a_k), angles);
        }
    }
    return L;
}

std::vector<LinkInertia> links_with_payload(const Robot& robot) {
    std::vector<LinkInertia> links;
    for (int i = 1; i <= robot.dof(); ++i)
        links.push_back(i == robot.dof() ? make_last_link_with_payload(robot)
                                         : robot.links[i - 1].inertia);
    return links;
}

GiNaC::matrix compute_mass_matrix(const Robot& robot, const SymbolicChainPoses& poses,
                                  bool with_armature, const std::vector<GiNaC::symbol>& angles) {
    const int n = robot.dof();
    const auto L = make_screws_in_link_frames(robot, poses, angles);
    const std::vector<LinkInertia> links = links_with_payload(robot);
    std::vector<GiNaC::matrix> J(n + 1);
    for (int k = 1; k <= n; ++k) J[k] = make_pseudo_inertia(links[k - 1]);
    GiNaC::matrix M(n, n);
    for (int i = 1; i <= n; ++i) {
        for (int j = i; j <= n; ++j) {
            GiNaC::ex m_ij = 0;
            for (int k = j; k <= n; ++k)
                m_ij += trace_of(L[i][k].mul(J[k]).mul(L[j][k].transpose()));
            if (i == j && with_armature) m_ij += make_exact_number(robot.joints[i - 1].armature);
            M(i - 1, j - 1) = M(j - 1, i - 1) = simplify_trig(m_ij, angles);
        }
    }
    return M;
}

// U = -Σ m_k g·c_k with c_k = M0k [com_k; 1], and g_i = ∂U/∂qi.
GiNaC::matrix compute_weight_share(const Robot& robot, const SymbolicChainPoses& poses,
                                   const std::vector<GiNaC::symbol>& angles) {
    const std::vector<LinkInertia> links = links_with_payload(robot);
    GiNaC::ex U = 0;
    for (int k = 1; k <= robot.dof(); ++k) {
        const Eigen::Vector3d& c = links[k - 1].com_in_link;
        for (unsigned r = 0; r < 3; ++r) {
            GiNaC::ex c_in_0 = poses.M_0[k](r, 3);
            for (unsigned s = 0; s < 3; ++s) c_in_0 += poses.M_0[k](r, s) * make_exact_number(c[s]);
            U -= make_exact_number(links[k - 1].mass) * make_exact_number(robot.gravity_in_0[r]) *
                 c_in_0;
        }
    }
    U = GiNaC::expand(U.subs(poses.symbols.definitions));
    GiNaC::matrix g(robot.dof(), 1);
    for (int i = 0; i < robot.dof(); ++i)
        g(i, 0) =
            simplify_trig(collapse_definitions(U.diff(poses.symbols.q[i]), poses.symbols), angles);
    return g;
}

// c_i = Σ_jk Γ_ijk q̇j q̇k, Γ_ijk = ½(∂m_ij/∂qk + ∂m_ik/∂qj - ∂m_jk/∂qi), from M in the q alone.
GiNaC::matrix compute_velocity_products(const GiNaC::matrix& M, const ChainSymbols& symbols,
                                        const std::vector<GiNaC::symbol>& qd,
                                        const std::vector<GiNaC::symbol>& angles) {
    const int n = static_cast<int>(qd.size());
    GiNaC::matrix M_q(n, n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) M_q(r, c) = GiNaC::expand(M(r, c).subs(symbols.definitions));
    const auto dM = [&](int r, int c, int k) { return M_q(r, c).diff(symbols.q[k]); };
    GiNaC::matrix c_vector(n, 1);
    for (int i = 0; i < n; ++i) {
        GiNaC::ex sum = 0;
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
                sum += GiNaC::numeric(1, 2) * (dM(i, j, k) + dM(i, k, j) - dM(j, k, i)) * qd[j] *
                       qd[k];
        c_vector(i, 0) = simplify_trig(collapse_definitions(sum, symbols), angles);
    }
    return c_vector;
}

}  // namespace

GiNaC::exmap NamedPseudoInertia::values_of(const LinkInertia& inertia) const {
    const Eigen::Vector3d& c = inertia.com_in_link;
    const Eigen::Matrix3d& I = inertia.inertia_about_com;
    return {{m, inertia.mass}, {xG, c.x()},    {yG, c.y()},    {zG, c.z()},    {Ixx, I(0, 0)},
            {Iyy, I(1, 1)},    {Izz, I(2, 2)}, {Ixy, I(0, 1)}, {Ixz, I(0, 2)}, {Iyz, I(1, 2)}};
}

NamedPseudoInertia make_named_pseudo_inertia(const std::string& suffix) {
    // LaTeX: one subscript holding both the quantity's and the link's (x_{G2}, I_{xx2}).
    const auto named = [&](const std::string& name, const std::string& letter,
                           const std::string& index) {
        return GiNaC::symbol(name + suffix, letter + "_{" + index + suffix + "}");
    };
    NamedPseudoInertia p{named("m", "m", ""),     named("xG", "x", "G"),   named("yG", "y", "G"),
                         named("zG", "z", "G"),   named("Ixx", "I", "xx"), named("Iyy", "I", "yy"),
                         named("Izz", "I", "zz"), named("Ixy", "I", "xy"), named("Ixz", "I", "xz"),
                         named("Iyz", "I", "yz"), GiNaC::matrix(4, 4)};
    const GiNaC::ex h = GiNaC::numeric(1, 2);
    // Second moments about the frame origin: ½ trace(I) 1 - I about the centre of mass, then
    // the parallel-axis shift m c cᵀ (dynamics/pseudo_inertia.hpp).
    const GiNaC::ex half_trace = h * (p.Ixx + p.Iyy + p.Izz);
    const GiNaC::ex c[3] = {p.xG, p.yG, p.zG};
    const GiNaC::ex I[3][3] = {{p.Ixx, p.Ixy, p.Ixz}, {p.Ixy, p.Iyy, p.Iyz}, {p.Ixz, p.Iyz, p.Izz}};
    for (unsigned r = 0; r < 3; ++r) {
        for (unsigned s = 0; s < 3; ++s)
            p.J(r, s) = (r == s ? half_trace : GiNaC::ex(0)) - I[r][s] + p.m * c[r] * c[s];
        p.J(r, 3) = p.J(3, r) = p.m * c[r];
    }
    p.J(3, 3) = p.m;
    return p;
}

GiNaC::matrix make_pseudo_inertia(const LinkInertia& inertia) {
    const NamedPseudoInertia named = make_named_pseudo_inertia("");
    GiNaC::exmap exact;
    for (const auto& [symbol, value] : named.values_of(inertia))
        exact[symbol] = make_exact_number(GiNaC::ex_to<GiNaC::numeric>(value).to_double());
    return GiNaC::ex_to<GiNaC::matrix>(named.J.subs(exact));
}

SymbolicJointSpaceDynamics compute_symbolic_joint_space_dynamics(const Robot& robot,
                                                                 const SymbolicChainPoses& poses,
                                                                 bool with_armature) {
    const int n = robot.dof();
    if (n > kMaxSymbolicDynamicsJoints)
        throw std::invalid_argument("compute_symbolic_joint_space_dynamics: " + std::to_string(n) +
                                    " joints; the closed form is formed for at most " +
                                    std::to_string(kMaxSymbolicDynamicsJoints));
    const std::vector<GiNaC::symbol> angles = revolute_variables(robot, poses.symbols);
    SymbolicJointSpaceDynamics dynamics;
    for (int i = 1; i <= n; ++i)
        dynamics.qd.emplace_back("qd" + std::to_string(i), "\\dot{q}_{" + std::to_string(i) + "}");
    dynamics.M = compute_mass_matrix(robot, poses, with_armature, angles);
    dynamics.c = compute_velocity_products(dynamics.M, poses.symbols, dynamics.qd, angles);
    dynamics.g = compute_weight_share(robot, poses, angles);
    dynamics.F = dynamics.c.add(dynamics.g).mul_scalar(-1);
    return dynamics;
}

GiNaC::exmap make_rate_values(const SymbolicJointSpaceDynamics& dynamics,
                              const Eigen::VectorXd& qd) {
    return make_values(dynamics.qd, qd, "make_rate_values");
}

}  // namespace robomech::symbolic
