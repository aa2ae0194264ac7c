// SPDX-License-Identifier: MIT
#include "math/homogeneous.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "math/rigid_transform.hpp"

namespace robomech {

Matrix4 make_Rx(Real angle) {
    const Real c = cos(angle), s = sin(angle);
    Matrix4 M;
    M << 1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1;
    return M;
}

Matrix4 make_Ry(Real angle) {
    const Real c = cos(angle), s = sin(angle);
    Matrix4 M;
    M << c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1;
    return M;
}

Matrix4 make_Rz(Real angle) {
    const Real c = cos(angle), s = sin(angle);
    Matrix4 M;
    M << c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
    return M;
}

Matrix4 make_Tx(Real distance) {
    Matrix4 M = Matrix4::Identity();
    M(0, 3) = distance;
    return M;
}

Matrix4 make_Ty(Real distance) {
    Matrix4 M = Matrix4::Identity();
    M(1, 3) = distance;
    return M;
}

Matrix4 make_Tz(Real distance) {
    Matrix4 M = Matrix4::Identity();
    M(2, 3) = distance;
    return M;
}

Matrix4 make_homogeneous(const Matrix3& R, const Vector3& p) {
    Matrix4 M = Matrix4::Identity();
    M.topLeftCorner<3, 3>() = R;
    M.topRightCorner<3, 1>() = p;
    return M;
}

Matrix4 invert_homogeneous(const Matrix4& M) {
    return RigidTransform::from_matrix(M).inverse().to_matrix();
}

Real measure_rigidity_error(const Matrix4& M) {
    const Matrix3 R = M.topLeftCorner<3, 3>();
    const Real orthonormality = (R.transpose() * R - Matrix3::Identity()).cwiseAbs().maxCoeff();
    const Real determinant = abs(R.determinant() - 1.0);
    const Real bottom_row = (M.row(3) - RowVector4(0, 0, 0, 1)).cwiseAbs().maxCoeff();
    return std::max({orthonormality, determinant, bottom_row});
}

}  // namespace robomech
