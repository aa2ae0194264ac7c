// SPDX-License-Identifier: MIT
#include "lesson/course_notes.hpp"

#include <cmath>

#include "math/euler_angles.hpp"
#include "math/homogeneous.hpp"

namespace robomech {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix4d rows(std::initializer_list<double> values) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    int k = 0;
    for (const double v : values) {
        M(k / 4, k % 4) = v;
        ++k;
    }
    return M;
}

}  // namespace

bool is_course_robot(const Robot& robot) {
    struct Row {
        JointType type;
        double theta, d, a, alpha;
    };
    const Row course[6] = {{JointType::Revolute, 0, 0, 0, 0},
                           {JointType::Prismatic, kPi / 2, 0.80, 0, kPi / 2},
                           {JointType::Prismatic, 0, 0.50, 0, 0},
                           {JointType::Revolute, 1.5 * kPi, 0, 0, kPi / 2},
                           {JointType::Revolute, kPi / 2, 0, 0, kPi / 2},
                           {JointType::Revolute, 0, 0, 0, 0}};
    if (robot.dof() != 6 || robot.convention != DhConvention::Standard) return false;
    constexpr double tol = 1e-12;
    for (int i = 0; i < 6; ++i) {
        const DhRow& dh = robot.joints[i].dh;
        const Row& c = course[i];
        const double theta_gap = std::remainder(dh.theta - c.theta, 2.0 * kPi);
        if (dh.type != c.type || std::abs(theta_gap) > tol || std::abs(dh.d - c.d) > tol ||
            std::abs(dh.a - c.a) > tol ||
            std::abs(std::remainder(dh.alpha - c.alpha, 2.0 * kPi)) > tol)
            return false;
    }
    return true;
}

Eigen::VectorXd worked_example_q_initial() {
    Eigen::VectorXd q(6);
    q << -kPi / 2, 0.10, 0.40, kPi / 3, 50.0 * kPi / 180.0, 20.0 * kPi / 180.0;
    return q;
}

Eigen::Matrix4d worked_example_goal_pose() {
    const Eigen::Vector3d angles(kPi, 0.0, 11.0 * kPi / 180.0);
    return make_homogeneous(make_rotation_from_euler(EulerConvention::XYZ, angles),
                            Eigen::Vector3d(0.12, 1.23, 1.30));
}

Eigen::VectorXd default_lesson_configuration(const Robot& robot) {
    if (is_course_robot(robot)) return worked_example_q_initial();
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
        const JointLimits& limits = robot.joints[i].limits;
        q[i] = (limits.q_min <= 0.0 && 0.0 <= limits.q_max) ? 0.0
                                                            : 0.5 * (limits.q_min + limits.q_max);
    }
    return q;
}

std::vector<Eigen::VectorXd> course_notes_part2_solutions(const Robot& course_robot,
                                                          const Eigen::Matrix4d& M_0_6) {
    const double h = course_robot.joints[1].dh.d, w = course_robot.joints[2].dh.d;
    // The notes index from 1: R06(2,4) is M_0_6(1, 3).
    const double x = M_0_6(0, 3), y = M_0_6(1, 3), z = M_0_6(2, 3);
    const double q1 = std::atan2(y, x);  // the same in all four columns, as printed
    const double C1 = std::cos(q1), S1 = std::sin(q1);
    Eigen::Matrix3d R_0_3_inverse;  // as printed: [-S1 C1 0; 0 0 1; C1 S1 0]
    R_0_3_inverse << -S1, C1, 0, 0, 0, 1, C1, S1, 0;
    const Eigen::Matrix3d R36 = R_0_3_inverse * M_0_6.topLeftCorner<3, 3>();
    const double radius = std::sqrt(x * x + y * y);
    std::vector<Eigen::VectorXd> columns;
    for (int k = 0; k < 4; ++k) {
        const bool odd = k % 2 == 0;  // NS1 and NS3 share their formulas, as do NS2 and NS4
        Eigen::VectorXd q(6);
        q[0] = q1;
        q[1] = z - h;
        q[2] = (odd ? radius : -radius) - w;
        q[3] = std::atan2(R36(0, 2), -R36(1, 2));
        q[4] = std::atan2(R36(2, 2), (odd ? -1.0 : 1.0) * std::sqrt(1.0 - R36(2, 2)));
        q[5] = std::atan2(-R36(2, 1), (odd ? 1.0 : -1.0) * R36(2, 0));
        columns.push_back(q);
    }
    return columns;
}

std::vector<PrintedFrame> course_notes_part1_frames(const Robot& course_robot) {
    const double h0 = course_robot.joints[1].dh.d;  // 0.80 m
    const double w0 = course_robot.joints[2].dh.d;  // 0.50 m
    // Every entry below is copied from the notes' Part 1, symbol by symbol.
    std::vector<PrintedFrame> frames;
    frames.push_back({"M01", 0, 1, [](const Eigen::VectorXd& q) {
                          const double C1 = std::cos(q[0]), S1 = std::sin(q[0]);
                          return rows({C1, -S1, 0, 0, S1, C1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
                      }, ""});
    frames.push_back({"M12", 1, 2, [w0](const Eigen::VectorXd& q) {
                          const double w = q[2] + w0;
                          return rows({0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, w, 0, 0, 0, 1});
                      },
                      "printed with the arm length w as its z translation; joint 2 moves the "
                      "carriage, so it is h = q2 + 0.80 m"});
    frames.push_back({"M23", 2, 3, [w0](const Eigen::VectorXd& q) {
                          const double w = q[2] + w0;
                          return rows({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, w, 0, 0, 0, 1});
                      }, ""});
    frames.push_back({"M34", 3, 4, [](const Eigen::VectorXd& q) {
                          const double C4 = std::cos(q[3]), S4 = std::sin(q[3]);
                          return rows({C4, 0, S4, 0, S4, 0, -C4, 0, 0, 1, 0, 0, 0, 0, 0, 1});
                      },
                      "printed for θ4 = q4, but the DH table has θ4 = q4 + 270°, so cos θ4 = S4 "
                      "and sin θ4 = -C4"});
    frames.push_back({"M45", 4, 5, [](const Eigen::VectorXd& q) {
                          const double C5 = std::cos(q[4]), S5 = std::sin(q[4]);
                          return rows({C5, 0, S5, 0, S5, 0, -C5, 0, 0, 1, 0, 0, 0, 0, 0, 1});
                      },
                      "printed for θ5 = q5, but the DH table has θ5 = q5 + 90°, so cos θ5 = -S5 "
                      "and sin θ5 = C5"});
    frames.push_back({"M56", 5, 6, [](const Eigen::VectorXd& q) {
                          const double C6 = std::cos(q[5]), S6 = std::sin(q[5]);
                          return rows({C6, -S6, 0, 0, S6, C6, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
                      }, ""});
    frames.push_back({"M02", 0, 2, [h0](const Eigen::VectorXd& q) {
                          const double C1 = std::cos(q[0]), S1 = std::sin(q[0]), h = q[1] + h0;
                          return rows({S1, 0, C1, 0, C1, 0, S1, 0, 0, 1, 0, h, 0, 0, 0, 1});
                      },
                      "the first entry is printed S1; M01·M12 gives -S1"});
    frames.push_back({"M03", 0, 3, [h0, w0](const Eigen::VectorXd& q) {
                          const double C1 = std::cos(q[0]), S1 = std::sin(q[0]);
                          const double h = q[1] + h0, w = q[2] + w0;
                          // The notes print "Cθ" for the (2,1) entry: read as C1.
                          return rows({-S1, 0, C1, C1 * w, C1, 0, S1, S1 * w, 0, 1, 0, h, 0, 0, 0, 1});
                      }, ""});
    frames.push_back({"M04", 0, 4, [h0, w0](const Eigen::VectorXd& q) {
                          const double C1 = std::cos(q[0]), S1 = std::sin(q[0]);
                          const double C4 = std::cos(q[3]), S4 = std::sin(q[3]);
                          const double h = q[1] + h0, w = q[2] + w0;
                          return rows({-S1 * C4, C1, -S1 * S4, C1 * w, C1 * C4, S1, C1 * S4, S1 * w,
                                       S4, 0, -C4, h, 0, 0, 0, 1});
                      },
                      "carries the M34 slip (θ4 = q4 instead of q4 + 270°)"});
    frames.push_back({"M05", 0, 5, [h0, w0](const Eigen::VectorXd& q) {
                          const double C1 = std::cos(q[0]), S1 = std::sin(q[0]);
                          const double C4 = std::cos(q[3]), S4 = std::sin(q[3]);
                          const double C5 = std::cos(q[4]), S5 = std::sin(q[4]);
                          const double h = q[1] + h0, w = q[2] + w0;
                          return rows({-S1 * C4 * C5 + C1 * S5, -S1 * S4, -S1 * C4 * S5 - C1 * C5,
                                       C1 * w, C1 * C4 * C5 + S1 * S5, C1 * S4,
                                       C1 * C4 * S5 - S1 * C5, S1 * w, S4 * C5, -C4, S4 * S5, h,
                                       0, 0, 0, 1});
                      },
                      "carries the M34 and M45 slips (θ4 = q4, θ5 = q5 without their offsets)"});
    frames.push_back({"M06", 0, 6, [h0, w0](const Eigen::VectorXd& q) {
                          const double C1 = std::cos(q[0]), S1 = std::sin(q[0]);
                          const double C4 = std::cos(q[3]), S4 = std::sin(q[3]);
                          const double C5 = std::cos(q[4]), S5 = std::sin(q[4]);
                          const double C6 = std::cos(q[5]), S6 = std::sin(q[5]);
                          const double h = q[1] + h0, w = q[2] + w0;
                          const double a = -S1 * C4 * C5 + C1 * S5, b = C1 * C4 * C5 + S1 * S5;
                          return rows({a * C6 - S1 * S4 * S6, a * (-S6) - S1 * S4 * C6,
                                       -S1 * C4 * S5 - C1 * C5, C1 * w,
                                       b * C6 + C1 * S4 * S6, b * (-S6) + C1 * S4 * C6,
                                       C1 * C4 * S5 - S1 * C5, S1 * w,
                                       S4 * C5 * C6 - C4 * S6, -S4 * C5 * S6 - C4 * C6, S4 * S5, h,
                                       0, 0, 0, 1});
                      },
                      "carries the M34 and M45 slips; the printed last row also lacks one 0"});
    return frames;
}

}  // namespace robomech
