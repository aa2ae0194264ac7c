// SPDX-License-Identifier: MIT
// Eigen values as JSON: a matrix as an array of rows (row-major), a vector as an array. SI units.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace robomech {

nlohmann::json to_json_rows(const Eigen::MatrixXd& M);
nlohmann::json to_json_array(const Eigen::VectorXd& v);

}  // namespace robomech
