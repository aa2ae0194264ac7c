// SPDX-License-Identifier: MIT
#include "render/scene.hpp"

#include <cmath>

#include "math/units.hpp"

namespace robomech {

SceneRobot& SceneRobot::show_all_frames() {
    frames.clear();
    for (int i = 0; i <= q.size(); ++i) frames.push_back(i);
    tool_frame = true;
    return *this;
}

SceneRobot& SceneRobot::show_frames(const std::vector<int>& frame_numbers) {
    frames = frame_numbers;
    return *this;
}

SceneRobot& SceneRobot::show_tool_frame(bool show) {
    tool_frame = show;
    return *this;
}

SceneRobot& Scene::add_robot(const Eigen::VectorXd& q) {
    robots.emplace_back();
    robots.back().q = q;
    return robots.back();
}

SceneArrow& Scene::add_arrow(const Eigen::Vector3d& origin_in_0, const Eigen::Vector3d& vector_in_0,
                             const Eigen::Vector3d& colour) {
    arrows.emplace_back();
    arrows.back().origin_in_0 = origin_in_0;
    arrows.back().vector_in_0 = vector_in_0;
    arrows.back().colour = colour;
    return arrows.back();
}

ScenePolyline& Scene::add_polyline(const std::vector<Eigen::Vector3d>& points_in_0,
                                   const Eigen::Vector3d& colour) {
    polylines.emplace_back();
    polylines.back().points_in_0 = points_in_0;
    polylines.back().colour = colour;
    return polylines.back();
}

SceneText& Scene::add_text(const Eigen::Vector3d& position_in_0, const std::string& text) {
    texts.emplace_back();
    texts.back().position_in_0 = position_in_0;
    texts.back().text = text;
    return texts.back();
}

void Scene::arrange_robots_side_by_side(double spacing, double azimuth_deg) {
    const double az = azimuth_deg * kPi / 180.0;
    const Eigen::Vector3d right(std::cos(az), std::sin(az), 0.0);
    const double middle = 0.5 * (static_cast<double>(robots.size()) - 1.0);
    for (std::size_t k = 0; k < robots.size(); ++k)
        robots[k].offset_in_0 = (static_cast<double>(k) - middle) * spacing * right;
}

}  // namespace robomech
