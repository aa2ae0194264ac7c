// SPDX-License-Identifier: MIT
// What a lesson asks to see: one or more robots at configurations q, with frame triads for
// chosen DH frames, arrows, polylines (a TCP path), labels and a floor grid. A Scene is a plain
// request in frame 0 (m); RobotRenderer turns it into Simbody decorations on the twin and draws
// them. Eigen only: lessons built with -DNDEBUG include it. Example in docs/rendering.md.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.hpp"

namespace robomech {

// One robot of the scene.
struct SceneRobot {
    Eigen::VectorXd q;               // joint values, rad (revolute) or m (prismatic)
    std::vector<int> frames;         // DH frames 0..n drawn as triads (x red, y green, z blue)
    bool tool_frame = false;         // the tool frame t as a triad too
    bool label_frames = true;        // axis tips labelled "x3", "y3", "z3", "xt", ...
    double frame_axis_length = 0.0;  // m; <= 0: 7% of the robot's bounding-box diagonal
    Eigen::Vector3d offset_in_0 = Eigen::Vector3d::Zero();  // the whole robot moved by this (m)
    bool greyed = false;  // drawn pale grey (an inadmissible IK solution)
    std::string label;    // written above the robot ("NS1"); empty: none

    // Every DH frame 0..n (n = q.size()), and the tool frame.
    SceneRobot& show_all_frames();
    SceneRobot& show_frames(const std::vector<int>& frame_numbers);
    SceneRobot& show_tool_frame(bool show = true);
};

// An arrow from `origin_in_0` along `vector_in_0` (m; a velocity drawn at some m per m/s is the
// caller's choice of scale), its head 20% of its length (at most 0.1 m).
struct SceneArrow {
    Eigen::Vector3d origin_in_0 = Eigen::Vector3d::Zero();
    Eigen::Vector3d vector_in_0 = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d colour = Eigen::Vector3d(0.85, 0.1, 0.1);
    double shaft_radius = 0.008;  // m
    std::string label;            // written at the tip; empty: none
};

// Connected straight segments through the points (frame 0, m), e.g. a TCP path.
struct ScenePolyline {
    std::vector<Eigen::Vector3d> points_in_0;
    Eigen::Vector3d colour = Eigen::Vector3d(0.1, 0.1, 0.1);
    double width_px = 2.0;  // line width in pixels of the final image
};

// A label at a point of frame 0, drawn on top of everything, facing the camera.
struct SceneText {
    Eigen::Vector3d position_in_0 = Eigen::Vector3d::Zero();
    std::string text;
    Eigen::Vector3d colour = Eigen::Vector3d(0.1, 0.1, 0.1);
    double height_px = 18.0;  // cap height in pixels of a 960-row image (scaled with the height)
};

// A region enlarged in an inset at the top right of the picture, ringed in the main view. Labels
// of frames inside it appear in the inset only.
struct SceneDetail {
    Eigen::Vector3d centre_in_0 = Eigen::Vector3d::Zero();  // m
    double radius = 0.1;                                    // m
    std::string caption;                                    // written in the inset
};

struct Scene {
    std::vector<SceneRobot> robots;
    std::vector<SceneArrow> arrows;
    std::vector<ScenePolyline> polylines;
    std::vector<SceneText> texts;
    std::string title;       // top-left corner, line by line ('\n'), the first larger; or none
    bool floor_grid = true;  // a floor at z0 = 0 with a grid under the scene
    // What the floor spans (frame 0, m; x and y used); empty: this scene's bounding box. An
    // animation gives every frame the whole motion's box, so the floor stays still.
    Bounds floor_under;
    std::optional<SceneDetail> detail;
    // With no detail given: where three or more drawn frames share an origin (a spherical
    // wrist), an inset enlarges them, captioned with their names.
    bool auto_detail = true;

    SceneRobot& add_robot(const Eigen::VectorXd& q);
    SceneArrow& add_arrow(const Eigen::Vector3d& origin_in_0, const Eigen::Vector3d& vector_in_0,
                          const Eigen::Vector3d& colour);
    ScenePolyline& add_polyline(const std::vector<Eigen::Vector3d>& points_in_0,
                                const Eigen::Vector3d& colour);
    SceneText& add_text(const Eigen::Vector3d& position_in_0, const std::string& text);

    // Spreads the robots `spacing` m apart along the screen's horizontal for a camera at
    // `azimuth_deg` (its right is (cos az, sin az, 0)), centred on frame 0, in their order.
    void arrange_robots_side_by_side(double spacing, double azimuth_deg = 140.0);
};

}  // namespace robomech
