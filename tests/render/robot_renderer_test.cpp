// SPDX-License-Identifier: MIT
// Pictures of the robot: size and content, our FK projected through the renderer's camera lands
// on the robot Simbody drew, a known scene of one box matches its projected area, and the
// options that change what is drawn (greying, wrist magnification, frames, detail, errors).
#include "render/robot_renderer.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "io/robot_file.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "math/input_error.hpp"
#include "math/units.hpp"
#include "render/decoration_tessellator.hpp"
#include "render/offscreen_gl.hpp"
#include "render/picture_checks.hpp"
#include "support/random_states.hpp"
#include "support/run_program.hpp"

using namespace robomech;
using Catch::Matchers::Contains;

namespace {

constexpr double kDeg = kPi / 180.0;
constexpr int kBackgroundTolerance = 12;  // 0-255 per channel: what counts as "not background"

Eigen::VectorXd make_qin() {
    Eigen::VectorXd q(6);
    q << -90 * kDeg, 0.10, 0.40, 60 * kDeg, 50 * kDeg, 20 * kDeg;
    return q;
}

RenderOptions small_options() {
    RenderOptions options;
    options.width = 320;
    options.height = 240;
    options.supersampling = 2;
    return options;
}

const RobotRenderer& course_renderer() {
    static const RobotRenderer renderer(load_default_robot());
    return renderer;
}

bool is_background(const Image& image, const Eigen::Vector2d& uv) {
    const auto white = to_rgb8(Eigen::Vector3d::Ones());
    const auto p = image.pixel(static_cast<int>(uv.x()), static_cast<int>(uv.y()));
    for (int k = 0; k < 3; ++k)
        if (std::abs(p[k] - white[k]) > kBackgroundTolerance) return false;
    return true;
}

// True when a pixel within `radius` pixels of uv is not background.
bool robot_near(const Image& image, const Eigen::Vector2d& uv, int radius) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const Eigen::Vector2d p = uv + Eigen::Vector2d(dx, dy);
            if (p.x() < 0 || p.y() < 0 || p.x() >= image.width || p.y() >= image.height) continue;
            if (!is_background(image, p)) return true;
        }
    return false;
}

// Area of the convex hull of points (pixels), by the monotone chain.
double convex_hull_area(std::vector<Eigen::Vector2d> p) {
    std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b) {
        return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    std::vector<Eigen::Vector2d> hull(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
        hull[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
        hull[k++] = p[i - 1];
    }
    hull.resize(k - 1);
    double area = 0.0;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const auto& a = hull[i];
        const auto& b = hull[(i + 1) % hull.size()];
        area += a.x() * b.y() - b.x() * a.y();
    }
    return 0.5 * std::abs(area);
}

}  // namespace

TEST_CASE("A rendered picture has the requested size and shows the robot", "[renderer]") {
    Scene scene;
    scene.add_robot(make_qin());
    const RenderedImage picture = course_renderer().render(scene, small_options());
    CHECK(picture.image.width == 320);
    CHECK(picture.image.height == 240);
    const int drawn =
        count_pixels_unlike(picture.image, to_rgb8(Eigen::Vector3d::Ones()), kBackgroundTolerance);
    CHECK(drawn > 320 * 240 / 10);  // robot and floor
    CHECK(drawn < 320 * 240);       // and some background

    const std::string folder = test::make_temporary_folder("render-png");
    picture.write_png(folder + "/robot.png");
    const Image back = read_png(folder + "/robot.png");
    CHECK(back.width == 320);
    const bool same = back.rgb == picture.image.rgb;
    CHECK(same);
    std::filesystem::remove_all(folder);
}

TEST_CASE("Our FK's points, projected by the renderer's camera, land on the robot Simbody drew",
          "[renderer]") {
    const Robot robot = load_default_robot();
    test::RandomStates random(2027);
    std::vector<Eigen::VectorXd> configurations = {make_qin(), Eigen::VectorXd::Zero(6)};
    for (int k = 0; k < 3; ++k) configurations.push_back(random.configuration(robot));
    RenderOptions options = small_options();
    for (const Eigen::VectorXd& q : configurations) {
        CAPTURE(q.transpose());
        Scene scene;
        scene.floor_grid = false;
        scene.add_robot(q);
        const RenderedImage picture = course_renderer().render(scene, options);
        const ChainPoses poses = compute_forward_kinematics(robot, q);
        const Eigen::Vector2d tcp = picture.camera.project_to_pixel(poses.M_0_t.p);
        CAPTURE(tcp.transpose());
        REQUIRE(tcp.x() >= 0);
        REQUIRE(tcp.y() >= 0);
        REQUIRE(tcp.x() < 320);
        REQUIRE(tcp.y() < 240);
        // The TCP lies between the gripper's fingers: a finger or the palm is within a pixel.
        CHECK(robot_near(picture.image, tcp, 1));
        // The wrist centre (origin of frame 6) is inside the solid wrist: on the robot exactly.
        CHECK_FALSE(is_background(picture.image, picture.camera.project_to_pixel(poses.M_0[6].p)));
        // Halfway up the column (link 1), and a point 0.5 m above its top is not on the robot.
        CHECK_FALSE(is_background(picture.image,
                                  picture.camera.project_to_pixel(Eigen::Vector3d(0, 0, 1.6))));
        const Eigen::Vector2d above = picture.camera.project_to_pixel(Eigen::Vector3d(0, 0, 2.6));
        if (above.y() >= 0) CHECK(is_background(picture.image, above));
    }
}

TEST_CASE("A known scene, one box, covers its projected area and renders the same twice",
          "[renderer]") {
    render::DrawList list;
    render::DecorationTessellator tessellator(list);
    render::Placement placement;
    placement.X_GD = SimTK::Transform(SimTK::Rotation(0.3, SimTK::ZAxis), SimTK::Vec3(0.1, 0, 0.5));
    tessellator.add(
        SimTK::DecorativeBrick(SimTK::Vec3(0.4, 0.25, 0.5)).setColor(SimTK::Vec3(0.2, 0.4, 0.8)),
        placement);
    Camera camera;
    camera.margin = 0.3;
    const CameraView view = make_camera_view(camera, list.fit_bounds, Bounds(), 200, 150);
    render::OffscreenGl gl;
    render::OffscreenGl::Settings settings;  // one sample per pixel: crisp edges
    const Image first = gl.draw(list, view, settings);
    const Image second = gl.draw(list, view, settings);
    const bool identical = first.rgb == second.rgb;
    CHECK(identical);

    std::vector<Eigen::Vector2d> corners;
    for (int c = 0; c < 8; ++c) {
        const SimTK::Vec3 local(c & 1 ? 0.4 : -0.4, c & 2 ? 0.25 : -0.25, c & 4 ? 0.5 : -0.5);
        const SimTK::Vec3 p = placement.X_GD * local;
        corners.push_back(view.project_to_pixel(Eigen::Vector3d(p[0], p[1], p[2])));
    }
    const double area = convex_hull_area(corners);
    const int drawn = count_pixels_unlike(first, to_rgb8(Eigen::Vector3d::Ones()), 0);
    CAPTURE(area, drawn);
    CHECK(area > 2000.0);                         // a sizeable box
    CHECK(std::abs(drawn - area) < 0.02 * area);  // edges rasterised within 2%
    // Anti-aliased, the count of pixels touched grows by at most the outline.
    settings.supersampling = 3;
    const int smooth =
        count_pixels_unlike(gl.draw(list, view, settings), to_rgb8(Eigen::Vector3d::Ones()), 0);
    CHECK(smooth >= drawn);
    CHECK(smooth < drawn + 0.15 * area);
}

TEST_CASE("Greyed robots are grey, the wrist magnification enlarges the wrist only", "[renderer]") {
    const RenderOptions options = small_options();
    Scene scene;
    scene.floor_grid = false;
    scene.add_robot(make_qin()).greyed = true;
    const Image grey = course_renderer().render(scene, options).image;
    int coloured = 0;
    for (std::size_t i = 0; i < grey.rgb.size(); i += 3)
        if (std::max({grey.rgb[i], grey.rgb[i + 1], grey.rgb[i + 2]}) -
                std::min({grey.rgb[i], grey.rgb[i + 1], grey.rgb[i + 2]}) >
            8)
            ++coloured;
    CHECK(coloured == 0);

    scene.robots.front().greyed = false;
    RenderOptions fixed = options;
    const RenderedImage normal = course_renderer().render(scene, fixed);
    fixed.camera = normal.camera.camera;  // the same view for both
    fixed.wrist_magnification = 3.0;
    const RenderedImage big = course_renderer().render(scene, fixed);
    const auto white = to_rgb8(Eigen::Vector3d::Ones());
    CHECK(count_pixels_unlike(big.image, white, kBackgroundTolerance) >
          count_pixels_unlike(normal.image, white, kBackgroundTolerance) + 50);
    // The column is not part of the wrist: its pixels are unchanged.
    const Eigen::Vector2d column = normal.camera.project_to_pixel(Eigen::Vector3d(0, 0, 1.6));
    CHECK(big.image.pixel(int(column.x()), int(column.y())) ==
          normal.image.pixel(int(column.x()), int(column.y())));
}

TEST_CASE("Frames, an enlarged detail for the wrist's shared origin, labels, paths, arrows",
          "[renderer]") {
    const RenderOptions options = small_options();
    Scene plain;
    plain.add_robot(make_qin());
    CHECK_FALSE(course_renderer().render(plain, options).detail_camera);

    Scene frames;
    frames.title = "frames";
    frames.add_robot(make_qin()).show_all_frames();
    const RenderedImage picture = course_renderer().render(frames, options);
    REQUIRE(picture.detail_camera);  // frames 3-6 share the wrist centre
    const Eigen::Vector2d wrist =
        picture.detail_camera->project_to_pixel(Eigen::Vector3d(0, -0.9, 0.9));
    CHECK(wrist.x() == Approx(picture.detail_camera->width / 2.0).margin(1.0));
    CHECK(wrist.y() == Approx(picture.detail_camera->height / 2.0).margin(1.0));
    CHECK(picture.detail_corner_px.x() + picture.detail_camera->width <= options.width);

    // Bounds grow with what a scene adds.
    Scene more;
    more.add_robot(make_qin());
    more.add_arrow(Eigen::Vector3d(0, -0.9, 0.9), Eigen::Vector3d(0, 0, 1.5),
                   Eigen::Vector3d(0.8, 0.1, 0.1))
        .label = "v";
    more.add_polyline({Eigen::Vector3d(0, -0.9, 0.9), Eigen::Vector3d(2, 0, 0.9)},
                      Eigen::Vector3d(0, 0, 0));
    const Bounds bounds = course_renderer().compute_scene_bounds(more, options);
    CHECK(bounds.hi.z() >= 2.4 - 1e-9);
    CHECK(bounds.hi.x() >= 2.0 - 1e-9);
    CHECK(course_renderer().render(more, options).image.width == 320);

    // Two robots side by side span both places.
    Scene pair;
    pair.add_robot(make_qin());
    pair.add_robot(make_qin()).offset_in_0 = Eigen::Vector3d(3, 0, 0);
    const Bounds both = course_renderer().compute_scene_bounds(pair, options);
    CHECK(both.hi.x() - both.lo.x() > 3.0);
}

TEST_CASE("Bad options, frames and meshes are reported", "[renderer]") {
    Scene scene;
    scene.add_robot(make_qin());
    RenderOptions options = small_options();
    options.width = 0;
    CHECK_THROWS_WITH(course_renderer().render(scene, options), Contains("'width'"));
    options = small_options();
    options.supersampling = 9;
    CHECK_THROWS_AS(course_renderer().render(scene, options), InputError);
    Scene wrong_frame;
    wrong_frame.add_robot(make_qin()).show_frames({7});
    CHECK_THROWS_AS(course_renderer().render(wrong_frame, small_options()), std::invalid_argument);
    Scene wrong_q;
    wrong_q.add_robot(Eigen::VectorXd::Zero(3));
    CHECK_THROWS_AS(course_renderer().render(wrong_q, small_options()), std::invalid_argument);

    const std::string folder = test::make_temporary_folder("render-bad-mesh");
    const std::string garbage = folder + "/column.obj";
    std::ofstream(garbage) << "this is not a mesh\n";
    Robot robot = load_default_robot();
    robot.links[0].visuals.front().file = garbage;
    CHECK_THROWS_WITH(RobotRenderer(robot), Contains("mesh file '" + garbage + "'"));
    robot.links[0].visuals.front().file = folder + "/missing.stl";
    CHECK_THROWS_WITH(RobotRenderer(robot), Contains(folder + "/missing.stl"));
    std::filesystem::remove_all(folder);
}

TEST_CASE("Solutions side by side: one camera for every tile, robots spread along the screen",
          "[renderer]") {
    const RenderOptions options = small_options();
    Scene first, second;
    first.add_robot(make_qin());
    Eigen::VectorXd q = make_qin();
    q[0] = 0.0;
    second.add_robot(q).greyed = true;
    const Image tiled = course_renderer().render_tiled({first, second, first}, 2, options);
    const int gap = 2;  // 6 px on a 960-row picture, at least 2
    REQUIRE(tiled.width == 2 * 320 + 3 * gap);
    REQUIRE(tiled.height == 2 * 240 + 3 * gap);
    // The same scene through the same camera: tiles 1 and 3 are identical.
    bool same = true;
    for (int r = 0; r < 240 && same; ++r)
        for (int c = 0; c < 320 && same; ++c)
            same = tiled.pixel(gap + c, gap + r) == tiled.pixel(gap + c, 2 * gap + 240 + r);
    CHECK(same);

    Scene row;
    for (int k = 0; k < 3; ++k) row.add_robot(make_qin());
    row.arrange_robots_side_by_side(2.0, 140.0);
    const Eigen::Vector3d right(std::cos(140 * kDeg), std::sin(140 * kDeg), 0.0);
    CHECK(row.robots[0].offset_in_0.isApprox(-2.0 * right));
    CHECK(row.robots[1].offset_in_0.norm() < 1e-15);
    CHECK(row.robots[2].offset_in_0.isApprox(2.0 * right));
    // Seen from azimuth 140°, the third robot is to the right of the first.
    const RenderedImage picture = course_renderer().render(row, options);
    CHECK(picture.camera.project_to_pixel(2.0 * right).x() >
          picture.camera.project_to_pixel(-2.0 * right).x() + 50);
}

TEST_CASE("A title's lines get a band of their own: the fitted robot stays below them",
          "[renderer]") {
    const RenderOptions options = small_options();
    // A short title at the left, so that right of column 100 its band holds only what is fitted.
    const auto band_is_clear = [](const Image& image, int rows) {
        for (int r = 0; r < rows; ++r)
            for (int c = 100; c < image.width; ++c)
                if (!is_background(image, Eigen::Vector2d(c + 0.5, r + 0.5))) return false;
        return true;
    };
    // Four lines: 24 + 1.2·18 px, then 3 × (12 + 0.9·18) px on a 960-row picture; at 240 rows
    // the last line's baseline is at 32.5 px.
    const int band_rows = 32;
    Scene scene;
    scene.floor_grid = false;
    scene.add_robot(make_qin());
    const RenderedImage untitled = course_renderer().render(scene, options);
    CHECK_FALSE(band_is_clear(untitled.image, band_rows));  // the column's top reaches up there

    scene.title = "A\nB\nC\nD";
    const RenderedImage titled = course_renderer().render(scene, options);
    CHECK(band_is_clear(titled.image, band_rows));
    const Bounds bounds = course_renderer().compute_scene_bounds(scene, options);
    for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? bounds.hi.x() : bounds.lo.x(),
                                     c & 2 ? bounds.hi.y() : bounds.lo.y(),
                                     c & 4 ? bounds.hi.z() : bounds.lo.z());
        CHECK(titled.camera.project_to_pixel(corner).y() > 32.5);
    }
    // One camera for several scenes keeps the tallest title's band free in every tile.
    Scene untitled_scene = scene;
    untitled_scene.title.clear();
    const Camera shared = course_renderer().fit_camera({untitled_scene, scene}, options);
    CHECK(shared.top_reserved > 32.5 / 240);
    const Image tiled = course_renderer().render_tiled({untitled_scene, scene}, 2, options);
    CHECK(band_is_clear(test::crop_image(tiled, 2, 2, 320, 240), band_rows));
}
