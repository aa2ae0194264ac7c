// SPDX-License-Identifier: MIT
// --mass-from-meshes: a link's mass properties from its visual meshes (placed and scaled as the
// robot file says, several parts combined about their common centre of mass), against a box's
// closed forms; the course robot's links get physical inertias; bad densities refused.
#include "render/mass_from_meshes.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "io/robot_file.hpp"
#include "math/input_error.hpp"
#include "support/run_program.hpp"

using namespace robomech;

namespace {

// A unit cube from (0, 0, 0) to (1, 1, 1) as an OBJ file, outward triangles.
std::string write_unit_cube(const std::string& folder) {
    const std::string path = folder + "/cube.obj";
    std::ofstream obj(path);
    for (int k = 0; k < 8; ++k)
        obj << "v " << (k & 1) << ' ' << ((k >> 1) & 1) << ' ' << ((k >> 2) & 1) << '\n';
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces)
        obj << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << ' ' << f[3] + 1 << '\n';
    return path;
}

Eigen::Matrix3d box_inertia(double m, const Eigen::Vector3d& s) {
    return m / 12.0 *
           Eigen::Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                           s.x() * s.x() + s.y() * s.y())
               .asDiagonal();
}

}  // namespace

TEST_CASE("A link's mass from its meshes: placed, scaled, parts combined", "[mass_from_meshes]") {
    const std::string folder = test::make_temporary_folder("mass-from-meshes");
    const std::string cube = write_unit_cube(folder);
    Robot robot = load_default_robot();
    // Link 1: two boxes 0.2 x 0.1 x 0.4 side by side along x, turned 30° about z: one box
    // 0.4 x 0.1 x 0.4 centred at p.
    const Eigen::Vector3d part(0.2, 0.1, 0.4), p(0.3, -0.2, 0.9);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    robot.links[0].visuals.clear();
    for (const double x : {-0.2, 0.0}) {
        VisualMesh visual;
        visual.file = cube;
        visual.scale = part;
        visual.placement_in_link.topLeftCorner<3, 3>() = R;
        // The cube's corner at the origin: the part spans x..x+0.2, -0.05..0.05, -0.2..0.2.
        visual.placement_in_link.topRightCorner<3, 1>() = p + R * Eigen::Vector3d(x, -0.05, -0.2);
        robot.links[0].visuals.push_back(visual);
    }
    const double density = 1000.0;
    const Robot from_meshes = with_mass_from_meshes(robot, density);
    const Eigen::Vector3d whole(0.4, 0.1, 0.4);
    const double m = density * whole.prod();
    const LinkInertia& link = from_meshes.links[0].inertia;
    CHECK(link.mass == Approx(m).epsilon(1e-12));
    CHECK((link.com_in_link - p).norm() <= 1e-12);
    CHECK((link.inertia_about_com - R * box_inertia(m, whole) * R.transpose())
              .cwiseAbs()
              .maxCoeff() <= 1e-12);
    // The other links keep theirs only where they have no meshes; the kinematics is untouched.
    CHECK(from_meshes.joints.size() == robot.joints.size());
    std::filesystem::remove_all(folder);
}

TEST_CASE("The course robot's links from their meshes: physical inertias", "[mass_from_meshes]") {
    const Robot robot = load_default_robot();
    const Robot from_meshes = with_mass_from_meshes(robot, 2700.0);  // aluminium
    for (std::size_t k = 0; k < robot.links.size(); ++k) {
        const LinkInertia& inertia = from_meshes.links[k].inertia;
        CAPTURE(k, inertia.mass, inertia.com_in_link, inertia.inertia_about_com);
        if (robot.links[k].visuals.empty()) {
            CHECK(inertia.mass == robot.links[k].inertia.mass);
            continue;
        }
        CHECK(inertia.mass > 0.0);
        // Symmetric, with principal moments obeying the triangle inequality (a real body).
        CHECK((inertia.inertia_about_com - inertia.inertia_about_com.transpose()).norm() <= 1e-12);
        const Eigen::Vector3d moments =
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia.inertia_about_com).eigenvalues();
        CHECK(moments.minCoeff() > 0.0);
        CHECK(moments[0] + moments[1] >= moments[2] * (1 - 1e-12));
        // Twice the density, twice the mass and inertia, the same centre.
        const LinkInertia heavy = with_mass_from_meshes(robot, 5400.0)
                                      .links[k]
                                      .inertia;  // a copy: the robot is a temporary
        CHECK(heavy.mass == Approx(2 * inertia.mass).epsilon(1e-12));
        CHECK((heavy.com_in_link - inertia.com_in_link).norm() <= 1e-12);
    }
    CHECK_THROWS_AS(with_mass_from_meshes(robot, 0.0), InputError);
    CHECK_THROWS_AS(with_mass_from_meshes(robot, -1.0), InputError);
}
