// SPDX-License-Identifier: MIT
#include "simbody/conversions.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace robomech::bridge {

SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

SimTK::Mat33 to_simtk(const Eigen::Matrix3d& m) {
    SimTK::Mat33 out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
    return out;
}

SimTK::Transform to_simtk_transform(const Eigen::Matrix4d& M) {
    constexpr double kRigidTol = 1e-9;
    const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
    const double orthogonality =
        (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    const double last_row = (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
    if (!(orthogonality < kRigidTol && std::abs(R.determinant() - 1.0) < kRigidTol &&
          last_row < kRigidTol))
        throw std::invalid_argument(
            "homogeneous matrix is not rigid (|RᵀR - 1| = " + std::to_string(orthogonality) + ")");
    // The (Mat33, bool) constructor keeps the rotation as given; the Mat33-only one would
    // re-orthogonalise it and break an exact round trip.
    return SimTK::Transform(SimTK::Rotation(to_simtk(R), true),
                            to_simtk(Eigen::Vector3d(M.topRightCorner<3, 1>())));
}

Eigen::Vector3d from_simtk(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

Eigen::Matrix3d from_simtk(const SimTK::Mat33& m) {
    Eigen::Matrix3d out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
    return out;
}

Eigen::Matrix4d from_simtk(const SimTK::Transform& X) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M.topLeftCorner<3, 3>() = from_simtk(SimTK::Mat33(X.R()));
    M.topRightCorner<3, 1>() = from_simtk(X.p());
    return M;
}

SimTK::MassProperties to_simtk_mass_properties(const LinkInertia& inertia) {
    if (!(inertia.mass >= 0.0))
        throw std::invalid_argument("link mass must be >= 0 kg, got " +
                                    std::to_string(inertia.mass));
    if (inertia.mass == 0.0 && !inertia.inertia_about_com.isZero(0.0))
        throw std::invalid_argument("a link with zero mass must have a zero inertia in Simbody");
    // Symmetrise: Inertia(Mat33) rejects matrices that are not numerically symmetric.
    const Eigen::Matrix3d I =
        0.5 * (inertia.inertia_about_com + inertia.inertia_about_com.transpose());
    const SimTK::Inertia I_C(SimTK::Vec3(I(0, 0), I(1, 1), I(2, 2)),
                             SimTK::Vec3(I(0, 1), I(0, 2), I(1, 2)));
    const SimTK::Vec3 p_BC = to_simtk(inertia.com_in_link);
    // shiftFromMassCenter(p, m) moves a central inertia to the point p measured from the centre
    // of mass; the body origin sits at -p_BC from it.
    const SimTK::Inertia I_B = I_C.shiftFromMassCenter(-p_BC, inertia.mass);
    return SimTK::MassProperties(inertia.mass, p_BC, I_B);
}

}  // namespace robomech::bridge
