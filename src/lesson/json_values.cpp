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

nlohmann::json make_inverse_solution_json(const InverseSolution& inverse, double tiny,
                                          const std::string& unknown) {
    return {{"method", to_string(inverse.method)}, {"singular", inverse.singular()},
            {"measure", inverse.measure},          {"tiny", tiny},
            {"damping", inverse.damping},          {unknown, to_json_array(inverse.x)},
            {"residual", inverse.residual}};
}

}  // namespace robomech
