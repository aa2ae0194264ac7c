// SPDX-License-Identifier: MIT
#include "model/dh_convention_change.hpp"

#include <cmath>

namespace robomech {
namespace {

// Tx(a)Rx(α): where frame i of one convention sits in the other's (a pure x step and twist).
RigidTransform make_x_step(double a, double cos_alpha, double sin_alpha) {
    RigidTransform Q;
    Q.R << 1.0, 0.0, 0.0,  //
        0.0, cos_alpha, -sin_alpha, 0.0, sin_alpha, cos_alpha;
    Q.p << a, 0.0, 0.0;
    return Q;
}

RigidTransform make_x_step(const DhRow& row) {
    return make_x_step(row.a, row.cos_alpha(), row.sin_alpha());
}

// The link's mass properties and meshes, given in its old frame, in a new frame fixed to the
// same body: M_old_new is the new frame in the old one.
void move_link_frame(Link& link, const RigidTransform& M_old_new) {
    const RigidTransform M_new_old = M_old_new.inverse();
    link.inertia = express_link_inertia(link.inertia, M_new_old);
    for (VisualMesh& visual : link.visuals)
        visual.placement_in_link = M_new_old.to_matrix() * visual.placement_in_link;
}

}  // namespace

ConventionChange change_dh_convention(const Robot& robot, DhConvention target) {
    ConventionChange change{robot, RigidTransform()};
    if (robot.convention == target) return change;
    Robot& out = change.robot;
    out.convention = target;
    const int n = robot.dof();
    const auto& old_rows = robot.joints;
    if (target == DhConvention::Standard) {
        // Modified row i + 1's (a, α) belong to standard row i; row 1's become frame 0's place.
        change.M_old_0_new_0 = make_x_step(old_rows[0].dh);
        for (int i = 0; i < n; ++i) {
            DhRow& row = out.joints[i].dh;
            row.a = i + 1 < n ? old_rows[i + 1].dh.a : 0.0;
            row.set_alpha(i + 1 < n ? old_rows[i + 1].dh.alpha() : 0.0);
            // Standard frame i + 1 is modified frame i + 1 moved by this row's x step.
            move_link_frame(out.links[i], make_x_step(row));
        }
        out.M_b_0 = robot.M_b_0 * change.M_old_0_new_0;
        const RigidTransform M_new_0_old_0 = change.M_old_0_new_0.inverse();
        out.gravity_in_0 = M_new_0_old_0.R * robot.gravity_in_0;
        for (VisualMesh& visual : out.base_visuals)
            visual.placement_in_link = M_new_0_old_0.to_matrix() * visual.placement_in_link;
    } else {
        // Standard row i - 1's (a, α) belong to modified row i; the last row's go to the tool.
        for (int i = 0; i < n; ++i) {
            DhRow& row = out.joints[i].dh;
            row.a = i > 0 ? old_rows[i - 1].dh.a : 0.0;
            row.set_alpha(i > 0 ? old_rows[i - 1].dh.alpha() : 0.0);
            // Modified frame i + 1 is standard frame i + 1 moved back by that row's x step.
            move_link_frame(out.links[i], make_x_step(old_rows[i].dh).inverse());
        }
        out.M_n_t = make_x_step(old_rows[n - 1].dh) * robot.M_n_t;
    }
    // The payload rides on the last link: its frame moved with it.
    if (n > 0) {
        Link payload_carrier{"", robot.payload.full_load, {}};
        const RigidTransform M_old_new = target == DhConvention::Standard
                                             ? RigidTransform()
                                             : make_x_step(old_rows[n - 1].dh).inverse();
        move_link_frame(payload_carrier, M_old_new);
        out.payload.full_load = payload_carrier.inertia;
    }
    return change;
}

}  // namespace robomech
