// SPDX-License-Identifier: MIT
// Lesson 1 — Denavit-Hartenberg frames and position forward kinematics (course notes Parts 1-2).
//
// What you learn: how the DH rules place one frame per link, how each joint's 4x4 matrix
// M(i-1,i)(q_i) = Rz(θi) Tz(di) Tx(ai) Rx(αi) follows from its row of the DH table, how the
// chain M0i = M0,i-1 M(i-1,i) gives every frame in the base frame, and how the tool frame
// M0t = M06 M6t yields the TCP position and the tool's Euler angles (XYZ, ZXZ, ZYZ).
// Every matrix is then compared with the pose of the same body in an independent Simbody model
// whose motion comes from Simbody's own mobilizers.
// The figure, output/lesson01_dh_frames/robot_dh_frames.png, shows the robot at the configuration
// with every DH frame drawn (x red, y green, z blue) and labelled, frames sharing an origin (the
// wrist's) enlarged in an inset.
//
// Run: lesson01_dh_frames [--q V1 ... Vn] [--robot FILE] [--json FILE] [--output DIR]
//      [--no-figures]
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "io/course_units.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "lesson/course_notes.hpp"
#include "lesson/cross_check.hpp"
#include "lesson/json_values.hpp"
#include "lesson/lesson_cli.hpp"
#include "lesson/narration.hpp"
#include "math/euler_angles.hpp"
#include "math/homogeneous.hpp"
#include "math/input_error.hpp"
#include "math/tolerances.hpp"
#include "model/dh.hpp"
#include "render/robot_renderer.hpp"
#include "simbody/simbody_twin.hpp"
#include "math/units.hpp"

namespace {

using namespace robomech;


std::string describe_theta(const Joint& joint, int i) {
    const double constant = joint.dh.theta * kDegreesPerRadian;
    if (joint.dh.type == JointType::Prismatic) return fmt::format("{:g}°", constant);
    if (std::abs(constant) < 1e-9) return fmt::format("q{}", i);
    return fmt::format("q{} {} {:g}°", i, constant < 0 ? "-" : "+", std::abs(constant));
}

std::string describe_d(const Joint& joint, int i) {
    if (joint.dh.type == JointType::Revolute) return fmt::format("{:g} m", joint.dh.d);
    if (std::abs(joint.dh.d) < 1e-15) return fmt::format("q{}", i);
    return fmt::format("q{} {} {:g} m", i, joint.dh.d < 0 ? "-" : "+", std::abs(joint.dh.d));
}

std::string frame_pair(int i) { return fmt::format("M{}{}", i - 1, i); }

void print_dh_table(const Robot& robot) {
    const bool standard = robot.convention == DhConvention::Standard;
    std::vector<std::vector<std::string>> rows;
    for (int i = 1; i <= robot.dof(); ++i) {
        const Joint& joint = robot.joints[i - 1];
        rows.push_back({std::to_string(i), to_string(joint.dh.type), describe_theta(joint, i),
                        describe_d(joint, i), fmt::format("{:g} m", joint.dh.a),
                        fmt::format("{:g}°", joint.dh.alpha() * kDegreesPerRadian),
                        fmt::format("[{:g}, {:g}]{}",
                                    to_course_units(joint.dh.type, joint.limits.q_min),
                                    to_course_units(joint.dh.type, joint.limits.q_max),
                                    course_unit(joint.dh.type))});
    }
    if (standard)
        print_table({"i", "type", "θi", "di", "ai", "αi", "range of qi"}, rows);
    else
        print_table({"i", "type", "θi", "di", "ai-1", "αi-1", "range of qi"}, rows);
}

void print_euler_angles(const Eigen::Matrix3d& R, nlohmann::json& euler_json,
                        nlohmann::json& euler_details) {
    std::vector<std::vector<std::string>> rows;
    for (const EulerConvention convention : kEulerConventions) {
        const EulerAngles angles = to_euler_angles(convention, R);
        const auto show = [](const Eigen::Vector3d& a) {
            return fmt::format("({:9.4f}°, {:9.4f}°, {:9.4f}°)", a[0] * kDegreesPerRadian,
                               a[1] * kDegreesPerRadian, a[2] * kDegreesPerRadian);
        };
        rows.push_back({to_string(convention), show(angles.branch_1), show(angles.branch_2),
                        angles.singular ? "singular: only φ±ψ defined, ψ set to 0" : ""});
        euler_json[to_string(convention)] = to_json_array(angles.branch_1);
        euler_details[to_string(convention)] = {{"branch_1", to_json_array(angles.branch_1)},
                                                {"branch_2", to_json_array(angles.branch_2)},
                                                {"singular", angles.singular}};
    }
    print_table({"convention", "(φ, θ, ψ) branch 1", "(φ, θ, ψ) branch 2", ""}, rows);
}

int run(LessonCli& cli, const std::vector<std::string>& q_text, const Robot& robot) {
    const int n = robot.dof();
    const Eigen::VectorXd q =
        q_text.empty() ? default_lesson_configuration(robot) : parse_joint_values(robot, q_text, "--q");

    Chapter chapter("Lesson 1 — Denavit-Hartenberg frames and forward kinematics",
                  fmt::format("Robot '{}' ({} joints, {} DH convention), from {}", robot.name, n,
                              to_string(robot.convention), robot.source));

    // Step 1: the rules that place the frames.
    chapter.step("The Denavit-Hartenberg rules");
    if (robot.convention == DhConvention::Standard)
        print_paragraph(
            "Frame i is fixed to link i. Its Z_i axis lies along the axis of joint i+1; its X_i "
            "axis is perpendicular to Z_(i-1) and intersects it, along the common normal of "
            "Z_(i-1) and Z_i. Four numbers then place frame i in frame i-1: θi, the angle from "
            "X_(i-1) to X_i about Z_(i-1); di, the distance from O_(i-1) to X_i along Z_(i-1); "
            "ai, the distance from Z_(i-1) to O_i along X_i; αi, the angle from Z_(i-1) to Z_i "
            "about X_i. A revolute joint varies θi = qi + constant, a prismatic one di = qi + "
            "constant, and M(i-1,i) = Rz(θi) Tz(di) Tx(ai) Rx(αi).");
    else
        print_paragraph(
            "Modified (Craig's, proximal) convention: frame i sits on the axis of joint i, Z_i "
            "along that axis. The row of joint i holds a(i-1) and α(i-1) (the common normal "
            "from Z_(i-1) to Z_i and the twist about X_(i-1)) with θi and di measured about and "
            "along Z_i, and M(i-1,i) = Rx(α(i-1)) Tx(a(i-1)) Rz(θi) Tz(di).");

    // Step 2: the robot's table.
    chapter.step("The DH table of the robot");
    print_dh_table(robot);
    std::cout << "Tool frame t in frame " << n << ":\n";
    print_matrix(fmt::format("M{}t", n), robot.M_n_t.to_matrix());

    // Step 3: one matrix per joint.
    chapter.step("The joint matrices M(i-1,i)(qi)");
    std::cout << "Configuration: " << format_joint_values(robot, q) << "\n\n";
    const ChainPoses poses = compute_forward_kinematics(robot, q);
    for (int i = 1; i <= n; ++i) {
        const Joint& joint = robot.joints[i - 1];
        std::cout << fmt::format("θ{} = {:.4f}°, d{} = {:.4f} m, a = {:g} m, α = {:g}°\n", i,
                                 joint_theta(joint.dh, q[i - 1]) * kDegreesPerRadian, i,
                                 joint_d(joint.dh, q[i - 1]), joint.dh.a,
                                 joint.dh.alpha() * kDegreesPerRadian);
        print_matrix(frame_pair(i), poses.M_im1_i[i]);
        std::cout << '\n';
    }

    // Step 4: the chain.
    chapter.step("Every frame in the base frame: M0i = M0,i-1 · M(i-1,i)");
    for (int i = 1; i <= n; ++i) {
        print_matrix(fmt::format("M0{}", i), poses.M_0[i].to_matrix());
        std::cout << '\n';
    }

    // Step 5: the tool.
    chapter.step("The tool frame: M0t = M0n · Mnt, the TCP and the tool's Euler angles");
    print_matrix("M0t", poses.M_0_t.to_matrix());
    const Eigen::Vector3d p_tcp = poses.M_0_t.p;
    std::cout << fmt::format("\nTCP position in frame 0: ({:.4f}, {:.4f}, {:.4f}) m\n", p_tcp[0],
                             p_tcp[1], p_tcp[2]);
    std::cout << "Orientation of the tool, R0t = R1(φ) R2(θ) R3(ψ), both angle sets:\n";
    nlohmann::json euler_json, euler_details;
    const Eigen::Matrix3d R_0_t = poses.M_0_t.R;
    print_euler_angles(R_0_t, euler_json, euler_details);

    // Step 6: where the course notes print something else.
    if (is_course_robot(robot)) {
        chapter.step("The course notes' printed matrices at this configuration");
        print_course_notes_part1(robot, {q, poses});
    }

    // Step 7: the same frames from Simbody.
    chapter.step("Cross-check against the Simbody twin");
    print_paragraph(
        "The Simbody twin builds the robot from the same file with one Pin (revolute) or "
        "Slider (prismatic) mobilizer per joint; the motion comes from Simbody's mobilizers. "
        "Below: per frame, the largest absolute difference between M0i and Simbody's body "
        "transform X_GB.");
    const SimbodyTwin twin(robot);
    CrossCheckTable checks;
    double simbody_max = 0.0;
    for (int i = 1; i <= n; ++i) {
        const double gap = (poses.M_0[i].to_matrix() - twin.calc_body_pose(q, i)).cwiseAbs().maxCoeff();
        simbody_max = std::max(simbody_max, gap);
        checks.add(fmt::format("M0{}", i), fmt::format("Simbody X_GB of body {}", i), gap,
                   kKinematicsTol);
    }
    const Eigen::Matrix4d X_GT = twin.calc_motion(q, Eigen::VectorXd::Zero(n),
                                                  Eigen::VectorXd::Zero(n)).X_GT;
    const double tool_gap = (poses.M_0_t.to_matrix() - X_GT).cwiseAbs().maxCoeff();
    simbody_max = std::max(simbody_max, tool_gap);
    checks.add("M0t", "Simbody tool frame X_GT", tool_gap, kKinematicsTol);
    double euler_gap = 0.0;
    for (const EulerConvention convention : kEulerConventions) {
        const EulerAngles angles = to_euler_angles(convention, R_0_t);
        for (const Eigen::Vector3d& set : {angles.branch_1, angles.branch_2})
            euler_gap = std::max(euler_gap, (make_rotation_from_euler(convention, set) - R_0_t)
                                                .cwiseAbs()
                                                .maxCoeff());
    }
    checks.add("Euler angles (3 conventions, 2 sets)", "R0t rebuilt from the angles", euler_gap,
               kKinematicsTol);
    checks.print("");

    // The picture: the robot at q with every DH frame, drawn from the Simbody twin's bodies.
    nlohmann::json figures = nlohmann::json::array();
    if (cli.figures_enabled()) {
        Scene scene;
        scene.title = fmt::format("Lesson 1: the DH frames of the robot '{}'\n{}", robot.name,
                                  format_joint_values(robot, q, 2));
        scene.add_robot(q).show_all_frames();
        const std::string picture = cli.output_folder() + "/robot_dh_frames.png";
        RobotRenderer(robot).render(scene).write_png(picture);
        std::cout << "\nPicture of the frames: " << picture << '\n';
        figures.push_back(picture);
    }

    nlohmann::json M_0_i = nlohmann::json::array(), M_prev = nlohmann::json::array();
    for (int i = 1; i <= n; ++i) {
        M_0_i.push_back(to_json_rows(poses.M_0[i].to_matrix()));
        M_prev.push_back(to_json_rows(poses.M_im1_i[i]));
    }
    cli.write_json({{"lesson", "lesson01_dh_frames"},
                    {"robot", robot.name},
                    {"units", "SI: rad, m"},
                    {"q", to_json_array(q)},
                    {"M_prev_i", M_prev},
                    {"M0i", M_0_i},
                    {"M0t", to_json_rows(poses.M_0_t.to_matrix())},
                    {"tcp_position", to_json_array(p_tcp)},
                    {"euler", euler_json},
                    {"euler_both_branches", euler_details},
                    {"simbody_max_abs_diff", simbody_max},
                    {"cross_checks", checks.to_json()},
                    {"all_passed", checks.all_passed()},
                    {"figures", figures}});
    return checks.all_passed() ? 0 : kExitCrossCheckFailed;
}

}  // namespace

int main(int argc, char** argv) {
    LessonCli cli("lesson01_dh_frames",
                  "Lesson 1: Denavit-Hartenberg frames, M(i-1,i), M0i, the tool frame M0t and its "
                  "Euler angles, cross-checked against Simbody.");
    std::vector<std::string> q_text;
    cli.add_joint_values_option("--q", q_text,
                                "Configuration (default: the worked example's Qin)");
    return cli.run(argc, argv, [&](const Robot& robot) { return run(cli, q_text, robot); });
}
