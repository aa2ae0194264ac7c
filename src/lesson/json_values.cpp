// SPDX-License-Identifier: MIT
#include "lesson/json_values.hpp"

namespace robomech {

nlohmann::json to_json_rows(const Eigen::MatrixXd& M) {
    nlohmann::json rows = nlohmann::json::array();
    for (int r = 0; r < M.rows(); ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (int c = 0; c < M.cols(); ++c) row.push_back(M(r, c));
        rows.push_back(row);
    }
    return rows;
}

nlohmann::json to_json_array(const Eigen::VectorXd& v) {
    nlohmann::json values = nlohmann::json::array();
    for (int i = 0; i < v.size(); ++i) values.push_back(v[i]);
    return values;
}

}  // namespace robomech
