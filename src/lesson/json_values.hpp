// SPDX-License-Identifier: MIT
// Eigen values as JSON: a matrix as an array of rows (row-major), a vector as an array. SI units.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "velocity/inverse_velocity.hpp"

namespace robomech {

nlohmann::json to_json_rows(const Eigen::MatrixXd& M);
nlohmann::json to_json_array(const Eigen::VectorXd& v);
// A structured matrix of the library (RigidTransform, MotionMatrix, ...) as its 4x4 view's rows.
template <typename Structured, typename = decltype(std::declval<const Structured&>().to_matrix())>
nlohmann::json to_json_rows(const Structured& X) {
    return to_json_rows(Eigen::MatrixXd(X.to_matrix()));
}

// Lessons 3 and 4's inverse (velocity or acceleration): how it was solved and what it gave,
// `unknown` naming the result ("qd", "qdd"); `tiny` is the measure below which J counts as
// singular.
nlohmann::json make_inverse_solution_json(const InverseSolution& inverse, double tiny,
                                          const std::string& unknown);

}  // namespace robomech
