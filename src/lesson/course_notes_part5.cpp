// SPDX-License-Identifier: MIT
#include "lesson/course_notes_part5.hpp"

#include <fmt/format.h>

#include "dynamics/energy.hpp"
#include "dynamics/equivalent_inertia.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/joint_space_dynamics.hpp"
#include "dynamics/mass_matrix.hpp"
#include "dynamics/pseudo_inertia.hpp"
#include "lesson/course_notes_report.hpp"
#include "lesson/symbolic_forms.hpp"
#include "math/homogeneous.hpp"
#include "math/matrix_operators.hpp"
#include "math/matrix_views.hpp"
#include "symbolic/symbolic_actions.hpp"
#include "symbolic/symbolic_chain.hpp"
#include "symbolic/symbolic_dynamics.hpp"
#include "symbolic/symbolic_velocity.hpp"
#include "symbolic/trig_simplify.hpp"

namespace robomech {
namespace {

// Stacks 4x4 matrices k = first..n vertically, so a whole chain compares as one matrix.
Eigen::MatrixXd stack(const std::vector<Eigen::Matrix4d>& matrices, int first) {
    const int count = static_cast<int>(matrices.size()) - first;
    Eigen::MatrixXd stacked(4 * count, 4);
    for (int k = 0; k < count; ++k) stacked.middleRows<4>(4 * k) = matrices[first + k];
    return stacked;
}

// The inertia tensor of link i about its frame's origin (the notes' J), from the one about the
// centre of mass: I_O = I_G + m (|c|² E - c cᵀ).
Eigen::Matrix3d tensor_about_origin(const LinkInertia& link) {
    const Eigen::Vector3d& c = link.com_in_link;
    return link.inertia_about_com +
           link.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

// The notes' Part 5 pseudo-inertia from the tensor, printed terms as printed.
Eigen::Matrix4d printed_pseudo_inertia(const LinkInertia& link) {
    const Eigen::Matrix3d J = tensor_about_origin(link);
    Eigen::Matrix4d I = Eigen::Matrix4d::Zero();
    I(0, 0) = (-J(0, 0) + J(1, 1) + J(2, 2)) / 2;
    I(1, 1) = (J(0, 0) - J(1, 1) + J(2, 2)) / 2;
    I(2, 2) = (-J(0, 0) + J(1, 1) + J(2, 2)) / 2;  // printed as "Ixx" a second time
    I(0, 1) = I(1, 0) = -J(0, 1);
    I(0, 2) = I(2, 0) = -J(2, 2);  // printed "Ixz = -Jzz"
    I(1, 2) = I(2, 1) = -J(1, 2);
    I.block<3, 1>(0, 3) = link.mass * link.com_in_link;
    I.block<1, 3>(3, 0) = link.mass * link.com_in_link.transpose();
    I(3, 3) = link.mass;
    return I;
}

// ---- The symbolic readings: both forms as expressions, judged whatever the numbers ----------

// The 4x4 pseudo-inertia from the tensor about the frame's origin (the notes' J, its entries as
// symbols, Jxy the matrix entry -∫xy dm), with the third diagonal term and the (1,3) pair given.
GiNaC::matrix pseudo_inertia_from_tensor(const GiNaC::symbol (&J)[6], const GiNaC::ex& I33,
                                         const GiNaC::ex& I13, const GiNaC::symbol (&h)[4]) {
    const GiNaC::symbol &Jxx = J[0], &Jyy = J[1], &Jzz = J[2], &Jxy = J[3], &Jyz = J[5];
    const GiNaC::ex half = GiNaC::numeric(1, 2);
    const GiNaC::ex &m = h[0], mx = h[0] * h[1], my = h[0] * h[2], mz = h[0] * h[3];
    return GiNaC::matrix(
        4, 4,
        GiNaC::lst{half * (-Jxx + Jyy + Jzz), -Jxy, I13, mx, -Jxy, half * (Jxx - Jyy + Jzz), -Jyz,
                   my, I13, -Jyz, I33, mz, mx, my, mz, m});
}

// The notes' Ixx, Iyy, "Ixx" again and Ixz = -Jzz against Izz = (Jxx + Jyy - Jzz)/2, Ixz = -Jxz.
SymbolicReadings pseudo_inertia_readings() {
    const GiNaC::symbol J[6] = {GiNaC::symbol("Jxx"), GiNaC::symbol("Jyy"), GiNaC::symbol("Jzz"),
                                GiNaC::symbol("Jxy"), GiNaC::symbol("Jxz"), GiNaC::symbol("Jyz")};
    const GiNaC::symbol h[4] = {GiNaC::symbol("m"), GiNaC::symbol("xG"), GiNaC::symbol("yG"),
                                GiNaC::symbol("zG")};
    const GiNaC::ex half = GiNaC::numeric(1, 2);
    SymbolicReadings readings;
    readings.printed = pseudo_inertia_from_tensor(J, half * (-J[0] + J[1] + J[2]), -J[2], h);
    readings.correct = pseudo_inertia_from_tensor(J, half * (J[0] + J[1] - J[2]), -J[4], h);
    return readings;
}

// The two readings in the chain's symbols, their angles for Ci² + Si² = 1, and their scope.
SymbolicReadings make_readings(const Robot& robot, const symbolic::SymbolicChainPoses& poses,
                               const GiNaC::matrix& printed, const GiNaC::matrix& correct,
                               const std::string& scope = "") {
    SymbolicReadings readings;
    readings.printed = printed;
    readings.correct = correct;
    readings.symbols = poses.symbols;
    readings.angles = symbolic::revolute_variables(robot, poses.symbols);
    readings.scope = scope;
    return readings;
}

// Link 1's kinetic energy as the summary prints it (Wi0ᵀ = -W0iᵀ) and as the main text does:
// W01 = L01 q̇1 (joint 1 turns about z0), I1(0) = M01 I1(1) M01ᵀ with I1(1) named (m1, xG1, ...).
SymbolicReadings kinetic_energy_readings(const Robot& robot) {
    const symbolic::SymbolicChainPoses poses = symbolic::compute_symbolic_forward_kinematics(robot);
    const GiNaC::symbol qd1("qd1", "\\dot{q}_{1}");
    GiNaC::matrix W(4, 4);
    W(0, 1) = -qd1;
    W(1, 0) = qd1;
    const GiNaC::matrix J_1 = symbolic::make_named_pseudo_inertia("1").J;
    const GiNaC::matrix J_0_1 = poses.M_0[1].mul(J_1).mul(poses.M_0[1].transpose());
    const auto energy = [&](const GiNaC::matrix& right) {
        return GiNaC::matrix(
            1, 1, GiNaC::lst{GiNaC::numeric(1, 2) * W.mul(J_0_1).mul(right.transpose()).trace()});
    };
    return make_readings(robot, poses, energy(W.mul_scalar(-1)), energy(W));
}

// The first three joints' F with the velocity-product sum added, as printed, and taken away, as
// derived: that sum is c (the velocity products) and the weight's trace is -g, so the printed F
// reads c - g where -c - g is meant (symbolic/symbolic_dynamics.hpp forms c and g by a second
// route, Christoffel symbols and the potential).
SymbolicReadings f_vector_readings(const Robot& robot) {
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const symbolic::SymbolicJointSpaceDynamics dynamics =
        symbolic::compute_symbolic_joint_space_dynamics(robot, poses, false);
    const unsigned rows = static_cast<unsigned>(std::min(3, robot.dof()));
    GiNaC::matrix printed(rows, 1), correct(rows, 1);
    for (unsigned r = 0; r < rows; ++r) {
        printed(r, 0) = dynamics.c(r, 0) - dynamics.g(r, 0);
        correct(r, 0) = dynamics.F(r, 0);
    }
    return make_readings(robot, poses, printed, correct);
}

// Link k = min(2, n), the first link a joint lifts: where the next two readings are judged.
int chosen_link(const Robot& robot) { return std::min(2, robot.dof()); }

// The weight's term of link k's action: the summary's -skew(Hg·Ik(0)) against the equilibrium's
// +skew{Hg Ik(0)}, Ik(0) = M0k Ik(k) M0kᵀ with Ik(k) named (m2, xG2, ...).
SymbolicReadings weight_term_readings(const Robot& robot) {
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const int k = chosen_link(robot);
    const GiNaC::matrix weight = symbolic::compute_symbolic_gravity_action(
        robot, poses, k, symbolic::make_named_pseudo_inertia(std::to_string(k)).J);
    return make_readings(robot, poses, weight.mul_scalar(-1), weight,
                         fmt::format("link {}'s weight term", k));
}

// Gravity seen from link k and carried back by the printed rule, M0k · Hg(k) · M0kᵀ with
// Hg(k) = Mk0 Hg M0k, against Hg itself (an acceleration matrix turns back with M0k⁻¹).
SymbolicReadings gravity_frame_readings(const Robot& robot) {
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const GiNaC::matrix& M_0_k = poses.M_0[chosen_link(robot)];
    const GiNaC::matrix Hg =
        symbolic::make_symbolic_gravity_acceleration_matrix(robot.gravity_in_0);
    const GiNaC::matrix Hg_in_k = symbolic::invert_rigid(M_0_k).mul(Hg).mul(M_0_k);
    return make_readings(robot, poses, M_0_k.mul(Hg_in_k).mul(M_0_k.transpose()), Hg,
                         fmt::format("seen from link {}", chosen_link(robot)));
}

// The notes' mass matrix in frame 0 for joints 1..3 with links 1..`last_link` (the robot's
// numbers): mij = trace{L0i Îh L0jᵀ}, h = max(i, j), Îh = Σ_{h ≤ k ≤ last_link} I0k, or with
// L0i twice (`first_printing`); L0i from the symbolic velocity layer (symbolic_velocity.hpp).
GiNaC::matrix notes_mass_matrix(const Robot& robot, const symbolic::SymbolicChainPoses& poses,
                                int last_link, bool first_printing) {
    const int arm = std::min(3, robot.dof());
    const std::vector<GiNaC::matrix> L = symbolic::compute_symbolic_velocities(robot, poses).L_0;
    std::vector<GiNaC::matrix> J_hat(last_link + 2, GiNaC::matrix(4, 4));
    for (int k = last_link; k >= 1; --k) {
        const GiNaC::matrix J_k = symbolic::make_pseudo_inertia(make_link_inertia(robot, k));
        J_hat[k] = J_hat[k + 1].add(poses.M_0[k].mul(J_k).mul(poses.M_0[k].transpose()));
    }
    GiNaC::matrix M(arm, arm);
    for (int i = 1; i <= arm; ++i)
        for (int j = 1; j <= arm; ++j)
            M(i - 1, j - 1) = L[i].mul(J_hat[std::max(i, j)])
                                  .mul((first_printing ? L[i] : L[j]).transpose())
                                  .trace();
    return M;
}

// The first printing, trace{Li Îh Liᵀ}, against the block diagram's trace{Li Îh Ljᵀ}, for the
// arm: joints and links 1..3.
SymbolicReadings mass_matrix_readings(const Robot& robot) {
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const int arm = std::min(3, robot.dof());
    return make_readings(robot, poses, notes_mass_matrix(robot, poses, arm, true),
                         notes_mass_matrix(robot, poses, arm, false),
                         fmt::format("the arm: joints and links 1..{}", arm));
}

// The block diagram's M in frame 0 (every link) against the symbolic dynamics' M, a second
// route (screws and pseudo-inertias in each link's frame), for joints 1..3.
SymbolicReadings block_diagram_readings(const Robot& robot) {
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const int arm = std::min(3, robot.dof());
    const symbolic::SymbolicJointSpaceDynamics dynamics =
        symbolic::compute_symbolic_joint_space_dynamics(robot, poses, false);
    return make_readings(robot, poses, notes_mass_matrix(robot, poses, robot.dof(), false),
                         symbolic::leading_block(dynamics.M, arm, arm),
                         fmt::format("joints 1..{}", arm));
}

// Link 3's velocity-product acceleration (the arm's last) as the notes print it, Σ_{h≤3} L²h q̇h²
// + 2 Σ_{r≤3} Σ_{s<r} Ls Lr q̇s q̇r, against its derivation at q̈ = 0: H = Ẇ + W² with
// W = Σ Lh q̇h and each screw turning with the joints before it, L̇r = Σ_{s<r} (Ls Lr - Lr Ls) q̇s.
SymbolicReadings velocity_product_readings(const Robot& robot) {
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const int arm = std::min(3, robot.dof());
    const symbolic::SymbolicChainVelocities velocities =
        symbolic::compute_symbolic_velocities(robot, poses);
    const std::vector<GiNaC::matrix>& L = velocities.L_0;
    const std::vector<GiNaC::symbol>& qd = velocities.qd;
    const GiNaC::matrix& W = velocities.W_0[arm];  // Σ_{h≤3} Lh q̇h
    GiNaC::matrix printed(4, 4), W_dot(4, 4);
    for (int r = 1; r <= arm; ++r) {
        printed = printed.add(L[r].mul(L[r]).mul_scalar(GiNaC::pow(qd[r - 1], 2)));
        for (int s = 1; s < r; ++s) {
            const GiNaC::ex rates = qd[s - 1] * qd[r - 1];
            printed = printed.add(L[s].mul(L[r]).mul_scalar(2 * rates));
            W_dot = W_dot.add(L[s].mul(L[r]).sub(L[r].mul(L[s])).mul_scalar(rates));
        }
    }
    return make_readings(robot, poses, printed, W_dot.add(W.mul(W)),
                         fmt::format("H*{} of joints 1..{}", arm, arm));
}

// The arm's equivalent inertias (joints and links 1..3, the robot's numbers) with the notes'
// labels, Ixx + Iyy for a prismatic joint and the mass for a revolute one, against the right
// ones: each link k ≥ i in the frame of joint i's axis (frame i-1, standard DH), I(i-1,k) =
// M(i-1,k) Ik M(i-1,k)ᵀ, summed.
SymbolicReadings equivalent_inertia_readings(const Robot& robot) {
    const symbolic::SymbolicChainPoses poses =
        symbolic::compute_symbolic_forward_kinematics(robot, make_lesson_symbol_style(robot));
    const int arm = std::min(3, robot.dof());
    GiNaC::matrix printed(static_cast<unsigned>(arm), 1), correct(static_cast<unsigned>(arm), 1);
    for (int i = 1; i <= arm; ++i) {
        const GiNaC::matrix M_i_0 = symbolic::invert_rigid(poses.M_0[i - 1]);
        GiNaC::ex across = 0, mass = 0;  // Ixx + Iyy about the axis, and m
        for (int k = i; k <= arm; ++k) {
            const GiNaC::matrix M_ik = M_i_0.mul(poses.M_0[k]);
            const GiNaC::matrix I_ik =
                M_ik.mul(symbolic::make_pseudo_inertia(make_link_inertia(robot, k)))
                    .mul(M_ik.transpose());
            across += I_ik(0, 0) + I_ik(1, 1);
            mass += I_ik(3, 3);
        }
        const bool revolute = robot.joints[i - 1].dh.type == JointType::Revolute;
        printed(static_cast<unsigned>(i - 1), 0) = revolute ? mass : across;
        correct(static_cast<unsigned>(i - 1), 0) = revolute ? across : mass;
    }
    return make_readings(robot, poses, printed, correct,
                         fmt::format("the arm: joints and links 1..{}", arm));
}

// Ĵi = Σ_{j ≥ i} J0j, and H*j = H0j at q̈ = 0 (the velocity products alone).
std::vector<Eigen::Matrix4d> velocity_product_accelerations(const Part5State& s) {
    const Eigen::VectorXd no_qdd = Eigen::VectorXd::Zero(s.q.size());
    return to_matrices(compute_accelerations(s.screws, s.velocities, no_qdd).H_0);
}

// The printed H*j = Σ_{h ≤ j} L²h q̇h² + 2 Σ_{r ≤ j} Σ_{s < r} Ls Lr q̇s q̇r.
std::vector<Eigen::Matrix4d> printed_velocity_product_accelerations(const Part5State& s) {
    const int n = static_cast<int>(s.q.size());
    std::vector<Eigen::Matrix4d> H_star(n + 1, Eigen::Matrix4d::Zero());
    for (int j = 1; j <= n; ++j) {
        Eigen::Matrix4d sum = Eigen::Matrix4d::Zero();
        for (int h = 1; h <= j; ++h)
            sum += s.screws.L_0[h].to_matrix() * s.screws.L_0[h].to_matrix() * s.qd[h - 1] *
                   s.qd[h - 1];
        for (int r = 2; r <= j; ++r)
            for (int k = 1; k < r; ++k)
                sum += 2.0 * s.screws.L_0[k].to_matrix() * s.screws.L_0[r].to_matrix() *
                       s.qd[k - 1] * s.qd[r - 1];
        H_star[j] = sum;
    }
    return H_star;
}

// The printed F with its last sum added, as printed, or subtracted (sign = -1), as derived from
// φi = -Φ*i • L0i. No external action, the motors' φ = 0.
Eigen::MatrixXd f_vector(const Robot& robot, const Part5State& s, double sign_of_velocity_terms) {
    const int n = robot.dof();
    const std::vector<Eigen::Matrix4d> J_hat =
        to_matrices(compute_composite_pseudo_inertias(s.J_0).J_hat);
    const std::vector<Eigen::Matrix4d> H_star = velocity_product_accelerations(s);
    const Eigen::Matrix4d Hg = make_gravity_acceleration_matrix(robot.gravity_in_0).to_matrix();
    Eigen::VectorXd F(n);
    for (int i = 1; i <= n; ++i) {
        const Eigen::Matrix4d L_i = s.screws.L_0[i].to_matrix();
        double f = trace(L_i * J_hat[i] * Hg.transpose());
        for (int j = i; j <= n; ++j)
            f += sign_of_velocity_terms * trace(L_i * s.J_in_0[j] * H_star[j].transpose());
        F[i - 1] = f;
    }
    return F;
}

// Φ*i from the last link down, with the weight's term added (as the main text prints it) or
// taken away (as the summary prints it).
std::vector<Eigen::Matrix4d> action_matrices(const Robot& robot, const Part5State& s,
                                             double sign_of_weight) {
    const int n = robot.dof();
    const Eigen::Matrix4d Hg = make_gravity_acceleration_matrix(robot.gravity_in_0).to_matrix();
    std::vector<Eigen::Matrix4d> Phi_star(n + 1, Eigen::Matrix4d::Zero());
    Eigen::Matrix4d next = Eigen::Matrix4d::Zero();
    for (int i = n; i >= 1; --i) {
        const Eigen::Matrix4d& J = s.J_in_0[i];
        Phi_star[i] =
            -skew(s.accelerations.H_0[i].to_matrix() * J) + sign_of_weight * skew(Hg * J) + next;
        next = Phi_star[i];
    }
    return Phi_star;
}

// The library's Φ*i at the state (inverse dynamics, no armature).
std::vector<Eigen::Matrix4d> library_action_matrices(const Robot& robot, const Part5State& s) {
    return to_matrices(
        compute_inverse_dynamics(robot, s.screws, s.J_0, s.accelerations, s.qdd).Phi_star_0);
}

// Pseudo-inertias, the equation of motion and the mass matrix.
std::vector<CourseNotesFormula<Part5State>> part5_inertia_formulas(const Robot& robot) {
    const int n = robot.dof();
    std::vector<CourseNotesFormula<Part5State>> formulas;
    formulas.push_back(
        {"pseudo-inertia from the inertia tensor",
         "Ixx = (-Jxx+Jyy+Jzz)/2, Iyy = (Jxx-Jyy+Jzz)/2, Ixx = (-Jxx+Jyy+Jzz)/2; Ixy = -Jxy, "
         "Ixz = -Jzz, Iyz = -Jyz",
         "Izz = (Jxx+Jyy-Jzz)/2 and Ixz = -Jxz",
         "the third diagonal term repeats Ixx's formula where Izz = (Jxx + Jyy - Jzz)/2 is meant, "
         "and Ixz = -Jzz should read Ixz = -Jxz",
         [robot, n](const Part5State&) -> Eigen::MatrixXd {
             std::vector<Eigen::Matrix4d> printed(n + 1, Eigen::Matrix4d::Zero());
             for (int i = 1; i <= n; ++i)
                 printed[i] = printed_pseudo_inertia(make_link_inertia(robot, i));
             return stack(printed, 1);
         },
         [robot, n](const Part5State&) -> Eigen::MatrixXd {
             std::vector<Eigen::Matrix4d> library(n + 1, Eigen::Matrix4d::Zero());
             for (int i = 1; i <= n; ++i)
                 library[i] = make_link_pseudo_inertia(robot, i).to_matrix();
             return stack(library, 1);
         }});
    formulas.back().symbolic = pseudo_inertia_readings;
    formulas.push_back({"pseudo-inertias in frame 0", "Ii(0) = M0i · Ii(i) · M0iᵀ", "the same", "",
                        [robot, n](const Part5State& s) -> Eigen::MatrixXd {
                            std::vector<Eigen::Matrix4d> printed(n + 1, Eigen::Matrix4d::Zero());
                            for (int i = 1; i <= n; ++i)
                                printed[i] = s.poses.M_0[i].to_matrix() *
                                             make_link_pseudo_inertia(robot, i).to_matrix() *
                                             s.poses.M_0[i].to_matrix().transpose();
                            return stack(printed, 1);
                        },
                        [](const Part5State& s) -> Eigen::MatrixXd { return stack(s.J_in_0, 1); }});
    formulas.push_back(
        {"the equation of motion",
         "M = Q̈ F",
         "M(Q) Q̈ = F",
         "the first printing reads M = Q̈ F; the equation is M Q̈ = F, as printed further down",
         {},
         {}});
    formulas.push_back(
        {"mass matrix (first printing)", "mij = trace{Li Îh Liᵀ}, h = max(i, j)",
         "mij = trace{Li Îh Ljᵀ}",
         "the second screw matrix is Lj, not Li (the block diagram prints it right); with Li "
         "twice M is not even symmetric",
         [n](const Part5State& s) -> Eigen::MatrixXd {
             const std::vector<Eigen::Matrix4d> J_hat =
                 to_matrices(compute_composite_pseudo_inertias(s.J_0).J_hat);
             Eigen::MatrixXd M(n, n);
             for (int i = 1; i <= n; ++i)
                 for (int j = 1; j <= n; ++j)
                     M(i - 1, j - 1) = trace(s.screws.L_0[i].to_matrix() * J_hat[std::max(i, j)] *
                                             s.screws.L_0[i].to_matrix().transpose());
             return M;
         },
         [robot](const Part5State& s) -> Eigen::MatrixXd {
             return compute_mass_matrix(robot, s.poses, s.screws);
         }});
    formulas.back().symbolic = [robot] { return mass_matrix_readings(robot); };
    formulas.push_back(
        {"mass matrix (block diagram)", "mij = trace{Li Îh Ljᵀ}, Îi = Σ_{j≥i} Ij", "the same", "",
         [n](const Part5State& s) -> Eigen::MatrixXd {
             Eigen::MatrixXd M(n, n);
             for (int i = 1; i <= n; ++i)
                 for (int j = 1; j <= n; ++j) {
                     Eigen::Matrix4d I_hat = Eigen::Matrix4d::Zero();
                     for (int k = std::max(i, j); k <= n; ++k) I_hat += s.J_in_0[k];
                     M(i - 1, j - 1) = trace(s.screws.L_0[i].to_matrix() * I_hat *
                                             s.screws.L_0[j].to_matrix().transpose());
                 }
             return M;
         },
         [robot](const Part5State& s) -> Eigen::MatrixXd {
             return compute_mass_matrix(robot, s.poses, s.screws);
         }});
    formulas.back().symbolic = [robot] { return block_diagram_readings(robot); };
    return formulas;
}

// The velocity products, the F vector, the action matrices and the joint actions.
std::vector<CourseNotesFormula<Part5State>> part5_action_formulas(const Robot& robot) {
    const int n = robot.dof();
    std::vector<CourseNotesFormula<Part5State>> formulas;
    formulas.push_back({"velocity-product accelerations",
                        "H*j = Σ_{h≤j} L²h q̇h² + 2 Σ_{r≤j} Σ_{s<r} Ls Lr q̇s q̇r", "H0j at q̈ = 0", "",
                        [](const Part5State& s) -> Eigen::MatrixXd {
                            return stack(printed_velocity_product_accelerations(s), 1);
                        },
                        [](const Part5State& s) -> Eigen::MatrixXd {
                            return stack(velocity_product_accelerations(s), 1);
                        }});
    formulas.back().symbolic = [robot] { return velocity_product_readings(robot); };
    formulas.push_back(
        {"the F vector", "fi = φi + (Σ_{j≥i} Φ̃j)•Li + trace{Li Îi Hgᵀ} + Σ_{j≥i} trace{Li Ij H*jᵀ}",
         "fi = φi + (Σ_{j≥i} Φ̃j)•Li + trace{Li Îi Hgᵀ} - Σ_{j≥i} trace{Li Ij H*jᵀ}",
         "the velocity-product sum enters F with a minus sign (it comes from -skew{H0j Ij} in "
         "Φ*i); with the printed plus the centrifugal and Coriolis actions push the wrong way",
         [robot](const Part5State& s) -> Eigen::MatrixXd { return f_vector(robot, s, +1.0); },
         [robot](const Part5State& s) -> Eigen::MatrixXd {
             return compute_joint_space_dynamics(robot, s.q, s.qd).F;
         }});
    formulas.back().symbolic = [robot] { return f_vector_readings(robot); };
    formulas.push_back({"action matrices",
                        "Φ*i = -skew{H0i Ii} + skew{Hg Ii} + Φ*i+1 + Φ̃i, from i = 6 down",
                        "the same", "",
                        [robot](const Part5State& s) -> Eigen::MatrixXd {
                            return stack(action_matrices(robot, s, +1.0), 1);
                        },
                        [robot](const Part5State& s) -> Eigen::MatrixXd {
                            return stack(library_action_matrices(robot, s), 1);
                        }});
    formulas.push_back(
        {"the weight in the summary", "\"-skew(Hg·Ii)\"", "+skew{Hg Ii}",
         "the summary gives the weight as -skew(Hg Ii); the equilibrium above adds +skew{Hg Ii}",
         [robot](const Part5State& s) -> Eigen::MatrixXd {
             return stack(action_matrices(robot, s, -1.0), 1);
         },
         [robot](const Part5State& s) -> Eigen::MatrixXd {
             return stack(library_action_matrices(robot, s), 1);
         }});
    formulas.back().symbolic = [robot] { return weight_term_readings(robot); };
    formulas.push_back(
        {"joint actions", "φi = -Φ*i • L(i-1,i), pseudo-scalar product", "φi = -Φ*i • L0i", "",
         [robot, n](const Part5State& s) -> Eigen::MatrixXd {
             const std::vector<Eigen::Matrix4d> Phi_star = action_matrices(robot, s, +1.0);
             Eigen::VectorXd phi(n);
             for (int i = 1; i <= n; ++i)
                 phi[i - 1] = -pseudo_scalar_product(Phi_star[i], s.screws.L_0[i].to_matrix());
             return phi;
         },
         [robot](const Part5State& s) -> Eigen::MatrixXd {
             return compute_joint_actions(robot, s.q, s.qd, s.qdd);
         }});
    return formulas;
}

// The kinetic energy, gravity's acceleration matrix and the equivalent inertia.
std::vector<CourseNotesFormula<Part5State>> part5_energy_and_inertia_formulas(const Robot& robot) {
    const int n = robot.dof();
    std::vector<CourseNotesFormula<Part5State>> formulas;
    formulas.push_back(
        {"kinetic energy (summary)", "Eci = ½ trace{W0i Ii Wi0ᵀ}", "Eci = ½ trace{W0i Ii W0iᵀ}",
         "the summary writes Wi0ᵀ = -W0iᵀ for W0iᵀ (the main text is right), which makes every "
         "energy negative",
         [n](const Part5State& s) -> Eigen::MatrixXd {
             Eigen::VectorXd E(n);
             for (int i = 1; i <= n; ++i) {
                 const Eigen::Matrix4d W_i_0 = -s.velocities.W_0[i].to_matrix();
                 E[i - 1] =
                     0.5 * trace(s.velocities.W_0[i].to_matrix() * s.J_in_0[i] * W_i_0.transpose());
             }
             return E;
         },
         [robot](const Part5State& s) -> Eigen::MatrixXd {
             return compute_energy(robot, s.velocities, s.J_0).kinetic;
         }});
    formulas.back().symbolic = [robot] { return kinetic_energy_readings(robot); };
    formulas.push_back(
        {"gravity's acceleration matrix", "\"Ii(0) = M0i · Hi(i) · M0iᵗ\"",
         "Hg(0) = M0i · Hg(i) · M(i,0)",
         "an acceleration matrix changes frame as M0i · H · M0i⁻¹ (the pseudo-inertia's M · I · Mᵀ "
         "is printed, with I for H); Hg is given in frame 0 and needs no change at all",
         // Gravity seen from link 6, carried back to frame 0 by the printed rule.
         [robot](const Part5State& s) -> Eigen::MatrixXd {
             const Eigen::Matrix4d Hg =
                 make_gravity_acceleration_matrix(robot.gravity_in_0).to_matrix();
             const Eigen::Matrix4d M_0_6 = s.poses.M_0[6].to_matrix();
             const Eigen::Matrix4d Hg_in_6 = change_frame(invert_homogeneous(M_0_6), Hg);
             return M_0_6 * Hg_in_6 * M_0_6.transpose();
         },
         [robot](const Part5State&) -> Eigen::MatrixXd {
             return make_gravity_acceleration_matrix(robot.gravity_in_0).to_matrix();
         }});
    formulas.back().symbolic = [robot] { return gravity_frame_readings(robot); };
    formulas.push_back(
        {"equivalent inertia", "prismatic: Σ_{j>i} Ixx(i,j) + Iyy(i,j); revolute: Σ_{j>i} m(i,j)",
         "revolute: Σ Ixx + Iyy (= Jzz about the axis); prismatic: Σ m",
         "the labels are swapped: the mass adds up for a prismatic joint, Ixx + Iyy = Jzz about "
         "the axis for a revolute one",
         [robot, n](const Part5State& s) -> Eigen::MatrixXd {
             Eigen::VectorXd inertia = Eigen::VectorXd::Zero(n);
             for (int i = 0; i < n; ++i)  // axis of joint i+1 is z of frame i (standard DH)
                 for (int k = i + 1; k <= n; ++k) {
                     const Eigen::Matrix4d I_ik = to_frame(compute_relative_pose(s.poses, i, k),
                                                           make_link_pseudo_inertia(robot, k))
                                                      .to_matrix();
                     inertia[i] += robot.joints[i].dh.type == JointType::Prismatic
                                       ? I_ik(0, 0) + I_ik(1, 1)
                                       : I_ik(3, 3);
                 }
             return inertia;
         },
         [robot](const Part5State& s) -> Eigen::MatrixXd {
             return compute_equivalent_inertias(robot, s.poses, false);
         }});
    formulas.back().symbolic = [robot] { return equivalent_inertia_readings(robot); };
    return formulas;
}

const CourseNotesLayout kPart5Layout{5, true, SlipLineDetail::SlipOnly, "", ""};

}  // namespace

Part5State make_part5_state(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                            const Eigen::VectorXd& qdd) {
    Part5State s;
    s.q = q;
    s.qd = qd;
    s.qdd = qdd;
    s.poses = compute_forward_kinematics(robot, q);
    s.screws = compute_screws(robot, s.poses);
    s.velocities = compute_velocities(s.screws, qd);
    s.accelerations = compute_accelerations(s.screws, s.velocities, qdd);
    s.J_0 = compute_pseudo_inertias_in_0(robot, s.poses);
    s.J_in_0 = to_matrices(s.J_0);
    return s;
}

std::vector<CourseNotesFormula<Part5State>> course_notes_part5_dynamics(const Robot& course_robot) {
    std::vector<CourseNotesFormula<Part5State>> formulas;
    for (auto topic :
         {part5_inertia_formulas, part5_action_formulas, part5_energy_and_inertia_formulas})
        for (auto& f : topic(course_robot)) formulas.push_back(std::move(f));
    return formulas;
}

nlohmann::json print_course_notes_part5(const Robot& course_robot, const Part5State& state) {
    return print_course_notes(
        kPart5Layout, evaluate_course_notes(course_notes_part5_dynamics(course_robot), state));
}

}  // namespace robomech
