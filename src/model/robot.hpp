// SPDX-License-Identifier: MIT
// The robot model: a serial chain of revolute and prismatic joints described by one
// Denavit-Hartenberg row per joint, with each link's mass properties, limits and visuals.
// It is built once (by io/robot_file) and never changes during a computation (Pinocchio's Model).
// Everything here is SI: metres, radians, kilograms, seconds.
#pragma once

#include <string>
#include <vector>

#include "math/real.hpp"
#include "math/rigid_transform.hpp"

namespace robomech {

enum class JointType { Revolute, Prismatic };

// standard (distal, the course's):  M(i-1,i) = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
// modified (Craig's, proximal):     M(i-1,i) = Rx(alpha_i-1) Tx(a_i-1) Rz(theta_i) Tz(d_i)
// In the modified convention a row's `a` and `alpha` are a_(i-1) and alpha_(i-1), as printed
// in Craig's tables, so a table is typed in row by row as the textbook shows it.
enum class DhConvention { Standard, Modified };

// The constant parts of one DH row. For a revolute joint theta_i = q_i + theta, d_i = d;
// for a prismatic joint theta_i = theta, d_i = q_i + d. Radians and metres.
// The twist α is a constant of the robot, and so are its cosine and sine, which every frame
// product needs: they are computed here, once, when the row is built or its twist is set (α is
// reached through alpha() and set_alpha() so the three can never disagree).
struct DhRow {
    JointType type = JointType::Revolute;
    Real theta = 0.0;
    Real d = 0.0;
    Real a = 0.0;

    DhRow() = default;
    DhRow(JointType type_, Real theta_, Real d_, Real a_, Real alpha_)
        : type(type_), theta(theta_), d(d_), a(a_) {
        set_alpha(alpha_);
    }
    Real alpha() const { return alpha_; }
    Real cos_alpha() const { return cos_alpha_; }
    Real sin_alpha() const { return sin_alpha_; }
    void set_alpha(Real alpha);

private:
    Real alpha_ = 0.0;
    Real cos_alpha_ = 1.0;
    Real sin_alpha_ = 0.0;
};

// Joint-space limits: rad, rad/s, rad/s^2 for revolute joints; m, m/s, m/s^2 for prismatic.
struct JointLimits {
    Real q_min = 0.0;
    Real q_max = 0.0;
    Real v_max = 0.0;
    Real a_max = 0.0;       // acceleration limit
    Real d_max = 0.0;       // deceleration limit
    Real effort_max = 0.0;  // N m or N; 0: not given (a URDF's <limit effort>, kept for it)
};

struct Joint {
    std::string name;
    DhRow dh;
    JointLimits limits;
    Real armature = 0.0;  // reflected rotor inertia: kg m^2 (revolute) or kg (prismatic)
};

// Mass properties of a rigid body in the frame of its link.
struct LinkInertia {
    Real mass = 0.0;                              // kg
    Vector3 com_in_link = Vector3::Zero();        // m, in the link frame
    Matrix3 inertia_about_com = Matrix3::Zero();  // kg m^2, axes of the link
                                                  // frame; off-diagonals are the
                                                  // tensor's (Ixy = -∫xy dm)
};

struct VisualMesh {
    std::string file;                                 // absolute path, checked to exist
    Matrix4 placement_in_link = Matrix4::Identity();  // mesh -> link frame
    Vector3 scale = Vector3::Ones();
    Vector4 colour = Vector4(0.7, 0.7, 0.7, 1.0);  // RGBA in [0, 1]
    // Where the robot file names it ("robots/arm.yaml:16: field 'joints[0].link.visual[0].mesh'"),
    // for a message about the mesh's content, which is read only when the robot is drawn; empty
    // for a robot built in code.
    std::string declared_at;
};

struct Link {
    std::string name;
    LinkInertia inertia;
    std::vector<VisualMesh> visuals;
};

// A payload carried by the last link. `ratio` in [0, 1] scales its mass and inertia
// (1 = full load, 0 = none); the full-load values stay as given in the file.
struct Payload {
    LinkInertia full_load;
    Real ratio = 1.0;
};

struct Robot {
    std::string name;
    std::string source;  // the file it was loaded from, or "<embedded ...>"
    DhConvention convention = DhConvention::Standard;
    std::vector<Joint> joints;  // joints[k] is joint k+1 of the course, moving link k+1
    std::vector<Link> links;    // links[k] is link k+1 (the base, link 0, is fixed)
    std::vector<VisualMesh> base_visuals;
    // Frame 0 in the base frame b the robot is mounted by (a URDF's root link, where frame 0
    // cannot be the root because joint 1 does not turn about the root's z). Every computation
    // is in frame 0; this only says where frame 0 sits, for reading and writing URDF and for
    // comparing with toolkits that start the chain at b.
    RigidTransform M_b_0;
    RigidTransform M_n_t;  // tool frame t in the last frame n
    Payload payload;
    Vector3 gravity_in_0 = Vector3(0.0, 0.0, -9.81);  // m/s^2, frame 0
    // The file declared its mass properties a published model's, kept as published even where
    // no rigid body has them (model/physical_consistency.hpp says what and where).
    bool mass_properties_as_published = false;

    int dof() const { return static_cast<int>(joints.size()); }
};

// Two bodies fixed to the same frame as one: the combined centre of mass, and both inertias
// shifted to it by the parallel-axis theorem (I_c = I + m (|r|² 1 - r rᵀ)).
LinkInertia combine_link_inertias(const LinkInertia& a, const LinkInertia& b);

// The same body's mass properties in another frame: M_new_old is the old frame in the new one
// (com' = R com + p, I' = R I Rᵀ).
LinkInertia express_link_inertia(const LinkInertia& inertia, const RigidTransform& M_new_old);

// The mass properties of the last link with the payload at the robot's ratio added.
LinkInertia make_last_link_with_payload(const Robot& robot);

// A copy of the robot carrying the payload at `ratio` in [0, 1].
Robot with_payload_ratio(const Robot& robot, Real ratio);

// The mass properties of link i (1..n) as the dynamics sees them: the last link with payload.
LinkInertia make_link_inertia(const Robot& robot, int i);

// Every computation that starts from a joint vector (q, q̇, q̈, φ) checks it has one value per
// joint, with this one message: "<function>: <name> has K values, the robot has N joints"
// (std::invalid_argument). Inline, so the check costs the hot paths a comparison; the message is
// built out of line, only when thrown.
[[noreturn]] void throw_joint_vector_size_error(const char* function, const char* name,
                                                Eigen::Index size, int joints);
inline void check_joint_vector_size(const char* function, const char* name, const VectorX& x,
                                    int joints) {
    if (x.size() != joints) throw_joint_vector_size_error(function, name, x.size(), joints);
}

}  // namespace robomech
