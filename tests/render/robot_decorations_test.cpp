// SPDX-License-Identifier: MIT
// The robot's meshes as decorations on the Simbody twin: one DecorativeMesh per visual on the
// right body, Simbody's default geometry off, the twin's kinematics untouched; sticks for links
// without meshes follow the DH path; the floor grid.
#include "render/robot_decorations.hpp"

#include <catch2/catch.hpp>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/tolerances.hpp"
#include "simbody/twin_internals.hpp"
#include "support/random_states.hpp"

using namespace robomech;
using bridge::TwinAccess;

namespace {

// What a decoration is (Simbody's downcasts are not exported by its library): the visitor
// records the kind and the data the tests look at.
struct Inspector : SimTK::DecorativeGeometryImplementation {
    std::string kind;
    const void* mesh = nullptr;
    double half_height = 0.0;
    SimTK::Vec3 p1, p2;

    static Inspector of(const SimTK::DecorativeGeometry& g) {
        Inspector inspector;
        g.implementGeometry(inspector);
        return inspector;
    }
    void implementPointGeometry(const SimTK::DecorativePoint&) override { kind = "point"; }
    void implementLineGeometry(const SimTK::DecorativeLine& g) override {
        kind = "line";
        p1 = g.getPoint1();
        p2 = g.getPoint2();
    }
    void implementBrickGeometry(const SimTK::DecorativeBrick&) override { kind = "brick"; }
    void implementCylinderGeometry(const SimTK::DecorativeCylinder& g) override {
        kind = "cylinder";
        half_height = g.getHalfHeight();
    }
    void implementCircleGeometry(const SimTK::DecorativeCircle&) override { kind = "circle"; }
    void implementSphereGeometry(const SimTK::DecorativeSphere&) override { kind = "sphere"; }
    void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid&) override {
        kind = "ellipsoid";
    }
    void implementFrameGeometry(const SimTK::DecorativeFrame&) override { kind = "frame"; }
    void implementTextGeometry(const SimTK::DecorativeText&) override { kind = "text"; }
    void implementMeshGeometry(const SimTK::DecorativeMesh& g) override {
        kind = "mesh";
        mesh = &g.getMesh().getImpl();
    }
    void implementMeshFileGeometry(const SimTK::DecorativeMeshFile&) override {
        kind = "mesh file";
    }
    void implementTorusGeometry(const SimTK::DecorativeTorus&) override { kind = "torus"; }
    void implementArrowGeometry(const SimTK::DecorativeArrow&) override { kind = "arrow"; }
    void implementConeGeometry(const SimTK::DecorativeCone&) override { kind = "cone"; }
};

}  // namespace

TEST_CASE("The course robot's seven meshes are fixed on Ground and bodies 1-6", "[decorations]") {
    const Robot robot = load_default_robot();
    SimbodyTwin twin(robot);
    const SimbodyTwin reference(robot);
    const auto cache = render::add_visual_meshes(twin, robot);
    CHECK(cache.size() == 7);  // seven files, each loaded once

    test::RandomStates random(11);
    const Eigen::VectorXd q = random.configuration(robot);
    const SimTK::State& state = TwinAccess::realize_position(twin, q);
    const SimTK::Array_<SimTK::DecorativeGeometry> geometry =
        TwinAccess::generate_decorations(twin, state);
    REQUIRE(geometry.size() == 7);  // no default frames or spheres from Simbody
    std::vector<int> bodies;
    for (const SimTK::DecorativeGeometry& g : geometry) {
        const Inspector inspector = Inspector::of(g);
        CHECK(inspector.kind == "mesh");
        bodies.push_back(g.getBodyId());
        CHECK(cache.count(inspector.mesh) == 1);  // shaded once, found by the tessellator
    }
    std::sort(bodies.begin(), bodies.end());
    CHECK(bodies == std::vector<int>{0, 1, 2, 3, 4, 5, 6});

    // The twin still answers as before the decorations were added.
    for (int i = 0; i <= 6; ++i)
        CHECK((twin.calc_body_pose(q, i) - reference.calc_body_pose(q, i)).cwiseAbs().maxCoeff() ==
              0.0);
    CHECK(twin.calc_mass_matrix(q).isApprox(reference.calc_mass_matrix(q)));
}

TEST_CASE("Links without meshes become sticks along the DH path O(i-1) -> P -> O(i)",
          "[decorations]") {
    test::RandomStates random(5);
    for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
        const Robot robot = random.chain(3, convention);
        SimbodyTwin twin(robot);
        render::add_visual_meshes(twin, robot);
        const Eigen::VectorXd q = random.configuration(robot);
        const SimTK::State& state = TwinAccess::realize_position(twin, q);
        const auto sticks = render::make_link_sticks(robot, twin, state, 0.01);
        CHECK(!sticks.empty());
        // Every stick's ends lie on the chain: each cylinder's end points are frame origins or
        // DH corners; check the chain's frame origins are all touched by some stick end.
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        std::vector<Eigen::Vector3d> ends;
        for (const SimTK::DecorativeGeometry& g : sticks) {
            const Inspector c = Inspector::of(g);
            if (c.kind != "cylinder") continue;
            const SimTK::Transform& X = g.getTransform();
            for (const double side : {-1.0, 1.0}) {
                const SimTK::Vec3 p = X * SimTK::Vec3(0, side * c.half_height, 0);
                ends.emplace_back(p[0], p[1], p[2]);
            }
        }
        for (int i = 1; i <= 3; ++i) {
            const Eigen::Vector3d o = poses.M_0[i].p;
            double nearest = 1e9;
            for (const Eigen::Vector3d& e : ends) nearest = std::min(nearest, (e - o).norm());
            CAPTURE(i, static_cast<int>(convention));
            // A frame that coincides with the previous one needs no stick end of its own.
            const double step = (poses.M_0[i].to_matrix() - poses.M_0[i - 1].to_matrix())
                                    .topRightCorner<3, 1>()
                                    .norm();
            if (step > 1e-9) CHECK(nearest < 1e-9);
        }
    }
}

TEST_CASE("The floor grid spans the scene's footprint at z0 = 0", "[decorations]") {
    Bounds scene;
    scene.add(Eigen::Vector3d(-0.4, -1.2, 0.0));
    scene.add(Eigen::Vector3d(0.6, 0.7, 2.0));
    const auto floor = render::make_floor_grid(scene);
    REQUIRE(!floor.empty());
    int lines = 0;
    double x_lo = 1e9, x_hi = -1e9;
    for (const SimTK::DecorativeGeometry& g : floor) {
        const Inspector line = Inspector::of(g);
        if (line.kind != "line") continue;
        ++lines;
        CHECK(line.p1[2] == 0.0);
        CHECK(line.p2[2] == 0.0);
        x_lo = std::min({x_lo, line.p1[0], line.p2[0]});
        x_hi = std::max({x_hi, line.p1[0], line.p2[0]});
    }
    CHECK(lines > 10);
    CHECK(x_lo < -0.4);
    CHECK(x_hi > 0.6);
    CHECK(render::make_floor_grid(Bounds()).empty());
}
