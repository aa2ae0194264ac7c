// SPDX-License-Identifier: MIT
// The pictures lessons 2-5 and 7 draw of the robot, one function each, so a lesson asks for its
// picture in one call and holds no drawing code: the four IK solutions side by side (lesson 2),
// the TCP's velocity or acceleration arrows (lessons 3, 4), the TCP path between the start and
// the end pose (lesson 5), and the animation of an integrated motion (lesson 7). Every picture
// is seen from the course's ViewP = [140 25]. docs/rendering.md shows them; the lesson tests check
// that each exists, has its size and is not blank.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kinematics/ik_solution.hpp"
#include "model/robot.hpp"
#include "render/animation.hpp"
#include "velocity/numerical_inverse_kinematics.hpp"

namespace robomech {

// Lesson 2's tiles: 640 x 480 each, so four make a picture of about 1280 x 960.
RenderOptions make_ik_tile_options();

// Lesson 2: one tile per solution, two by two, through one camera, each titled "NS1:
// admissible" or "NS3: inadmissible (q3 outside its range)" with its joint values; inadmissible
// solutions greyed, the chosen one marked, a solution with an earlier one's arm titled as its
// wrist flip. Every tile shows the goal frame (longer arrows) over the tool frame and an inset
// of the wrist, where the wrist branches differ. `tile` sets each tile's size.
void write_ik_solutions_picture(const Robot& robot, const std::vector<IkSolution>& solutions,
                                int chosen, const Eigen::Matrix4d& goal, const std::string& path,
                                const RenderOptions& tile = make_ik_tile_options());

// Lesson 2 for a robot outside Paul's family: two tiles through one camera, the start of the
// numerical search (greyed) and where it ended (greyed too when inadmissible; titled as not
// reaching the goal when it did not converge), both with the goal frame drawn as three arrows
// (x red, y green, z blue) and the robot's tool frame.
void write_numerical_ik_picture(const Robot& robot, const Eigen::VectorXd& q_start,
                                const NumericalIkResult& search, const Eigen::Matrix4d& goal,
                                const std::string& path,
                                const RenderOptions& tile = make_ik_tile_options());

// A vector drawn at the TCP (lessons 3, 4): its name in the picture ("v", "ω"), what it is for
// the legend ("linear velocity"), its value in frame 0 (SI) and unit ("m/s"), its colour and the
// colour's name for the legend.
struct TcpArrow {
    std::string name;
    std::string quantity;
    Eigen::Vector3d vector_in_0 = Eigen::Vector3d::Zero();
    std::string unit;
    Eigen::Vector3d colour = Eigen::Vector3d(0.85, 0.1, 0.1);
    std::string colour_name = "red";
};

// The robot at q with frame 0's triad (the directions the arrows are given in) and each arrow
// from the TCP, each at its own round scale (arrow_scale.hpp: at most 30% of the robot's
// bounding-box diagonal). The title's first line is `title`, the next ones the legend: colour,
// quantity, magnitude and scale, q, the `state_lines` (the joint rates that give the arrows),
// and the azimuth when the course's would hide an arrow (then the one from which the arrows
// show best). Returns the scales (m per unit), one per arrow (0 for a zero vector, not drawn).
std::vector<double> write_tcp_arrows_picture(const Robot& robot, const Eigen::VectorXd& q,
                                             const std::vector<TcpArrow>& arrows,
                                             const std::string& title,
                                             const std::vector<std::string>& state_lines,
                                             const std::string& path,
                                             const RenderOptions& options = {});

// Joint rates for a picture's legend, in the course's units per second^order (the stroke font
// has no dot accent): "(10.0°/s, 0.100 m/s, ...)" for order 1, "°/s²" and "m/s²" for order 2.
std::string format_short_joint_rates(const Robot& robot, const Eigen::VectorXd& rates, int order);

// Lesson 5: the robot at the first column of Q (n x samples, SI), drawn in colour, and at the
// last, greyed, with the TCP's path through every column (forward kinematics) as a polyline,
// "start" and "end" written at its ends.
void write_tcp_path_picture(const Robot& robot, const Eigen::MatrixXd& Q, const std::string& title,
                            const std::string& path, const RenderOptions& options = {});

// Lesson 7: the motion sampled at times t (s) with Q, Qd (n x samples, SI) read at options.fps
// frames per second from t = t_0 to the last sample (animation_timing.hpp), each frame showing
// the robot, the TCP's path so far and a title with the time; written by write_animation into
// `folder`, with a progress bar on standard error when it is a terminal.
// The animation's command line. --fps: a number in [kMinFrameRate, kMaxFrameRate] per second;
// --frame-size: WIDTHxHEIGHT in pixels, each from kMinFrameSide to kMaxFrameSide ("640x480").
// Throws InputError naming `option`, what it got and the allowed range.
// At least one frame per second: a slower rate (1e-300) is no animation, and ffmpeg refuses it.
constexpr double kMinFrameRate = 1.0, kMaxFrameRate = 120.0;
constexpr int kMinFrameSide = 16, kMaxFrameSide = 3840;
double parse_frame_rate(const std::string& text, const std::string& option);
Eigen::Vector2i parse_frame_size(const std::string& text, const std::string& option);

AnimationResult write_motion_animation(const Robot& robot, const Eigen::VectorXd& t,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& Qd,
                                       const std::string& title, const std::string& folder,
                                       const AnimationOptions& options);

}  // namespace robomech
