// SPDX-License-Identifier: MIT
#include "math/homogeneous.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "math/rigid_transform.hpp"

namespace robomech {

Eigen::Matrix4d make_Rx(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Eigen::Matrix4d M;
    M << 1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1;
    return M;
}

Eigen::Matrix4d make_Ry(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Eigen::Matrix4d M;
    M << c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1;
    return M;
}

Eigen::Matrix4d make_Rz(double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Eigen::Matrix4d M;
    M << c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
    return M;
}

Eigen::Matrix4d make_Tx(double distance) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M(0, 3) = distance;
    return M;
}

Eigen::Matrix4d make_Ty(double distance) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M(1, 3) = distance;
    return M;
}

Eigen::Matrix4d make_Tz(double distance) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M(2, 3) = distance;
    return M;
}

Eigen::Matrix4d make_homogeneous(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M.topLeftCorner<3, 3>() = R;
    M.topRightCorner<3, 1>() = p;
    return M;
}

Eigen::Matrix4d invert_homogeneous(const Eigen::Matrix4d& M) {
    return RigidTransform::from_matrix(M).inverse().to_matrix();
}

double measure_rigidity_error(const Eigen::Matrix4d& M) {
    const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
    const double orthonormality =
        (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    const double determinant = std::abs(R.determinant() - 1.0);
    const double bottom_row = (M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
    return std::max({orthonormality, determinant, bottom_row});
}

}  // namespace robomech
