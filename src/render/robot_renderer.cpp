// SPDX-License-Identifier: MIT
#include "render/robot_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "math/input_error.hpp"
#include "math/units.hpp"
#include "render/decoration_tessellator.hpp"
#include "render/offscreen_gl.hpp"
#include "render/robot_decorations.hpp"
#include "simbody/conversions.hpp"
#include "simbody/simbody_twin.hpp"
#include "simbody/twin_internals.hpp"

namespace robomech {

using bridge::to_simtk;
using bridge::TwinAccess;
using render::DecorationTessellator;
using render::DrawList;
using render::Placement;

namespace {

constexpr int kMaxImageSize = 8192;
constexpr int kMaxSupersampling = 8;
constexpr double kFrameAxisFraction = 0.07;     // triad length: this times the robot's diagonal
constexpr double kStickRadiusFraction = 0.015;  // stick radius: this times the chain's length
constexpr double kReferenceRows = 960.0;

// A title's lines ('\n' between them); none for an empty title.
std::vector<std::string> split_title(const std::string& title) {
    std::vector<std::string> lines;
    for (std::size_t begin = 0; begin <= title.size() && !title.empty();) {
        const std::size_t end = std::min(title.find('\n', begin), title.size());
        lines.push_back(title.substr(begin, end - begin));
        begin = end + 1;
    }
    return lines;
}

// The first title line is larger; each line's baseline sits this far (in reference pixels of a
// kReferenceRows-high picture) below the previous one.
double title_line_scale(int line) { return line == 0 ? 1.2 : 0.9; }
double title_line_advance(int line) {
    return (line == 0 ? 24.0 : 12.0) + 18.0 * title_line_scale(line);
}

// The fraction of the picture's height the title takes, with a line's gap under it: what a
// fitted camera keeps free at the top (Camera::top_reserved), so nothing is drawn under the text.
// The title scales with the picture, so its band is the same fraction at any size.
double title_band_fraction(const std::string& title) {
    const std::vector<std::string> lines = split_title(title);
    if (lines.empty()) return 0.0;
    double bottom = 0.0;
    for (std::size_t line = 0; line < lines.size(); ++line)
        bottom += title_line_advance(static_cast<int>(line));
    return std::min(0.45, (bottom + 12.0) / kReferenceRows);
}
constexpr double kDetailFraction = 0.36;  // the inset's share of the picture's width and height

void check_range(const char* name, double value, double lo, double hi) {
    if (!(value >= lo && value <= hi))
        throw InputError(std::string("render option '") + name + "': expected a value in [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                         std::to_string(value));
}

void check_options(const RenderOptions& options) {
    check_range("width", options.width, 1, kMaxImageSize);
    check_range("height", options.height, 1, kMaxImageSize);
    check_range("supersampling", options.supersampling, 1, kMaxSupersampling);
    check_range("wrist_magnification", options.wrist_magnification, 1e-3, 1e3);
    for (int k = 0; k < 3; ++k) check_range("background", options.background[k], 0.0, 1.0);
    check_range("camera.field_of_view_deg", options.camera.field_of_view_deg, 1.0, 119.0);
    check_range("camera.margin", options.camera.margin, 0.0, 0.8);
    check_range("camera.top_reserved", options.camera.top_reserved, 0.0, 0.45);
    check_range("camera.azimuth_deg", options.camera.azimuth_deg, -1e6, 1e6);
    check_range("camera.elevation_deg", options.camera.elevation_deg, -90.0, 90.0);
}

void append(DrawList& to, const DrawList& from) {
    to.triangles.insert(to.triangles.end(), from.triangles.begin(), from.triangles.end());
    to.greyed_triangles.insert(to.greyed_triangles.end(), from.greyed_triangles.begin(),
                               from.greyed_triangles.end());
    to.transparent_triangles.insert(to.transparent_triangles.end(),
                                    from.transparent_triangles.begin(),
                                    from.transparent_triangles.end());
    for (const render::LineBatch& batch : from.lines) {
        render::LineBatch& target = to.line_batch(batch.width_px);
        target.vertices.insert(target.vertices.end(), batch.vertices.begin(), batch.vertices.end());
    }
    to.points.insert(to.points.end(), from.points.begin(), from.points.end());
    to.texts.insert(to.texts.end(), from.texts.begin(), from.texts.end());
    to.fit_bounds.add(from.fit_bounds);
    to.other_bounds.add(from.other_bounds);
}

Placement placed(const SimTK::Transform& X_GD, bool greyed = false) {
    Placement p;
    p.X_GD = X_GD;
    p.greyed = greyed;
    return p;
}

}  // namespace

// A frame triad of one robot, placed: `X_GB` is its body's pose in the picture (robot offset
// included), X_BD the triad in the body (the tool frame's X_BT, else identity).
struct Triad {
    int body = 0;
    SimTK::Transform X_GB, X_BD;
    std::string name;
    double L = 0.0;
    SimTK::Vec3 origin() const { return (X_GB * X_BD).p(); }
};

// One robot tessellated (meshes, sticks), its triads placed but not yet drawn.
struct RobotPart {
    DrawList list;
    std::vector<Triad> triads;
    bool greyed = false;
    bool labelled = true;
};

struct RobotRenderer::Impl {
    explicit Impl(const Robot& r) : robot(r), twin(r) {
        mesh_cache = render::add_visual_meshes(twin, robot);
        max_buffer_size = gl.max_size();
    }

    DrawList tessellate(const Scene& scene, const RenderOptions& options,
                        std::optional<SceneDetail>& detail) const;
    RobotPart tessellate_robot(const SceneRobot& request, const RenderOptions& options) const;

    Robot robot;
    SimbodyTwin twin;
    std::map<const void*, render::ShadedMesh> mesh_cache;
    mutable render::OffscreenGl gl;
    int max_buffer_size = 0;
};

namespace {

// Where three or more triads share an origin: a detail around them, large enough for the
// longest triad and its labels, captioned with the names of the frames it holds.
std::optional<SceneDetail> find_crowded_frames(const std::vector<RobotPart>& parts) {
    for (const RobotPart& part : parts)
        for (const Triad& triad : part.triads) {
            int sharing = 0;
            double longest = 0.0;
            for (const Triad& other : part.triads)
                if ((other.origin() - triad.origin()).norm() < 1e-6) {
                    ++sharing;
                    longest = std::max(longest, other.L);
                }
            if (sharing < 3) continue;
            SceneDetail detail;
            detail.centre_in_0 = bridge::from_simtk(triad.origin());
            detail.radius = 1.45 * longest;
            std::string names;
            for (const Triad& other : part.triads)
                if ((other.origin() - triad.origin()).norm() < detail.radius)
                    names += (names.empty() ? "" : " ") + other.name;
            detail.caption = "frames " + names;
            return detail;
        }
    return std::nullopt;
}

// Draws the triads, each axis tip labelled "x3"; axes of triads sharing an origin that point the
// same way share one label at the longest one's tip ("z3, y4"). Labels of triads inside the
// detail appear in the inset only.
void draw_triads(const RobotPart& part, const std::optional<SceneDetail>& detail,
                 DecorationTessellator& tessellator) {
    const auto same_origin = [&](const Triad& a, const Triad& b) {
        return (a.origin() - b.origin()).norm() < 1e-6;
    };
    const auto axis_in_G = [](const Triad& t, int axis) {
        return (t.X_GB.R() * t.X_BD.R()).col(axis).asVec3();
    };
    const char letters[3] = {'x', 'y', 'z'};
    for (std::size_t k = 0; k < part.triads.size(); ++k) {
        const Triad& triad = part.triads[k];
        const bool inside =
            detail &&
            (bridge::from_simtk(triad.origin()) - detail->centre_in_0).norm() < detail->radius;
        Placement p = placed(triad.X_GB * triad.X_BD, part.greyed);
        p.xray = true;
        tessellator.add(render::make_frame_triad(triad.body, SimTK::Transform(), triad.L), p);
        if (!part.labelled) continue;
        for (int axis = 0; axis < 3; ++axis) {
            // The axes pointing this way at this origin; the longest (first among equals) owns
            // the label.
            std::string text;
            bool owner = true;
            for (std::size_t j = 0; j < part.triads.size(); ++j) {
                const Triad& other = part.triads[j];
                if (!same_origin(triad, other)) continue;
                for (int b = 0; b < 3; ++b) {
                    if (~axis_in_G(triad, axis) * axis_in_G(other, b) < 1.0 - 1e-9) continue;
                    if (other.L > triad.L || (other.L == triad.L && j < k)) owner = false;
                    text += (text.empty() ? "" : ", ") + std::string(1, letters[b]) + other.name;
                }
            }
            if (!owner) continue;
            const SimTK::DecorativeText label =
                render::make_axis_label(triad.body, triad.X_BD, triad.L, axis, text);
            Placement q = placed(triad.X_GB * label.getTransform(), part.greyed);
            q.text_view = inside ? render::TextView::DetailOnly : render::TextView::Everywhere;
            tessellator.add(label, q);
        }
    }
}

}  // namespace

RobotPart RobotRenderer::Impl::tessellate_robot(const SceneRobot& request,
                                                const RenderOptions& options) const {
    const int n = robot.dof();
    for (const int frame : request.frames)
        if (frame < 0 || frame > n)
            throw std::invalid_argument("frame " + std::to_string(frame) + " outside 0.." +
                                        std::to_string(n));
    const SimTK::State& state = TwinAccess::realize_position(twin, request.q);
    const SimTK::Transform offset(to_simtk(request.offset_in_0));
    const auto X_GB = [&](int body) {
        return TwinAccess::body(twin, body).getBodyTransform(state);
    };

    // The twin's own decorations: the meshes on its bodies, the wrist's magnified.
    RobotPart part;
    part.greyed = request.greyed;
    part.labelled = request.label_frames;
    DecorationTessellator tessellator(part.list, &mesh_cache);
    const double m = options.wrist_magnification;
    for (const SimTK::DecorativeGeometry& g : TwinAccess::generate_decorations(twin, state)) {
        const int body = g.getBodyId();
        SimTK::Transform X_BD = g.getTransform();
        Placement p = placed(SimTK::Transform(), request.greyed);
        if (body >= options.first_wrist_link && m != 1.0) {
            X_BD.updP() *= m;
            p.extra_scale = SimTK::Vec3(m);
        }
        p.X_GD = offset * X_GB(body) * X_BD;
        tessellator.add(g, p);
    }

    // Sticks for links without meshes, sized by the chain's length at this configuration.
    double chain_length = 0.0;
    for (int i = 1; i <= n; ++i) chain_length += (X_GB(i).p() - X_GB(i - 1).p()).norm();
    const double stick_radius = std::max(kStickRadiusFraction * chain_length, 0.004);
    for (const SimTK::DecorativeGeometry& g :
         render::make_link_sticks(robot, twin, state, stick_radius))
        tessellator.add(g, placed(offset * g.getTransform(), request.greyed));

    // Triads on the twin's bodies; those sharing an origin get shorter one after the other so
    // that their axes and labels stay apart.
    const Bounds robot_bounds = part.list.fit_bounds;
    const double diagonal = robot_bounds.empty() ? 1.0 : (robot_bounds.hi - robot_bounds.lo).norm();
    const double L0 =
        request.frame_axis_length > 0 ? request.frame_axis_length : kFrameAxisFraction * diagonal;
    for (const int frame : request.frames)
        part.triads.push_back(
            {frame, offset * X_GB(frame), SimTK::Transform(), std::to_string(frame), 0.0});
    if (request.tool_frame)
        part.triads.push_back({n, offset * X_GB(n), TwinAccess::X_BT(twin), "t", 0.0});
    for (std::size_t k = 0; k < part.triads.size(); ++k) {
        int earlier = 0;
        for (std::size_t j = 0; j < k; ++j)
            if ((part.triads[j].origin() - part.triads[k].origin()).norm() < 1e-6) ++earlier;
        part.triads[k].L = L0 * std::pow(0.8, earlier);
    }

    if (!request.label.empty() && !robot_bounds.empty()) {
        const Eigen::Vector3d c = robot_bounds.centre();
        SimTK::DecorativeText label(request.label);
        label.setScale(1.3).setColor(request.greyed ? SimTK::Vec3(0.45) : SimTK::Vec3(0.1));
        tessellator.add(label, placed(SimTK::Transform(SimTK::Vec3(
                                   c.x(), c.y(), robot_bounds.hi.z() + 0.06 * diagonal))));
    }
    return part;
}

DrawList RobotRenderer::Impl::tessellate(const Scene& scene, const RenderOptions& options,
                                         std::optional<SceneDetail>& detail) const {
    std::vector<RobotPart> parts;
    for (const SceneRobot& request : scene.robots)
        parts.push_back(tessellate_robot(request, options));
    detail = scene.detail;
    if (!detail && scene.auto_detail) detail = find_crowded_frames(parts);

    DrawList list;
    DecorationTessellator tessellator(list, &mesh_cache);
    for (const RobotPart& part : parts) {
        append(list, part.list);
        draw_triads(part, detail, tessellator);
    }
    for (const SceneArrow& arrow : scene.arrows) {
        const double length = arrow.vector_in_0.norm();
        if (length <= 0) continue;
        const double tip =
            std::min(length, std::max(std::min(0.2 * length, 0.1), 3.0 * arrow.shaft_radius));
        const Eigen::Vector3d end = arrow.origin_in_0 + arrow.vector_in_0;
        tessellator.add(SimTK::DecorativeArrow(to_simtk(arrow.origin_in_0), to_simtk(end), tip)
                            .setLineThickness(arrow.shaft_radius / 0.004)
                            .setColor(to_simtk(arrow.colour)),
                        placed(SimTK::Transform()));
        if (!arrow.label.empty()) {
            const Eigen::Vector3d at =
                end + 0.08 * arrow.vector_in_0 + Eigen::Vector3d(0, 0, 3.0 * arrow.shaft_radius);
            tessellator.add(SimTK::DecorativeText(arrow.label).setColor(to_simtk(arrow.colour)),
                            placed(SimTK::Transform(to_simtk(at))));
        }
    }
    for (const ScenePolyline& line : scene.polylines)
        for (std::size_t k = 1; k < line.points_in_0.size(); ++k)
            tessellator.add(SimTK::DecorativeLine(to_simtk(line.points_in_0[k - 1]),
                                                  to_simtk(line.points_in_0[k]))
                                .setLineThickness(line.width_px)
                                .setColor(to_simtk(line.colour)),
                            placed(SimTK::Transform()));
    for (const SceneText& text : scene.texts)
        tessellator.add(SimTK::DecorativeText(text.text)
                            .setScale(text.height_px / 18.0)
                            .setColor(to_simtk(text.colour)),
                        placed(SimTK::Transform(to_simtk(text.position_in_0))));
    if (detail) list.callouts.push_back({detail->centre_in_0, detail->radius});
    return list;
}

void RenderedImage::write_png(const std::string& path) const { robomech::write_png(path, image); }

RobotRenderer::RobotRenderer(const Robot& robot) : impl_(std::make_unique<Impl>(robot)) {}
RobotRenderer::~RobotRenderer() = default;
RobotRenderer::RobotRenderer(RobotRenderer&&) noexcept = default;
RobotRenderer& RobotRenderer::operator=(RobotRenderer&&) noexcept = default;

const Robot& RobotRenderer::robot() const { return impl_->robot; }

Bounds RobotRenderer::compute_scene_bounds(const Scene& scene, const RenderOptions& options) const {
    check_options(options);
    std::optional<SceneDetail> detail;
    return impl_->tessellate(scene, options, detail).fit_bounds;
}

Image RobotRenderer::render_tiled(const std::vector<Scene>& scenes, int columns,
                                  const RenderOptions& options) const {
    if (scenes.empty() || columns < 1)
        throw std::invalid_argument("render_tiled needs scenes and at least one column");
    RenderOptions shared = options;
    shared.camera = fit_camera(scenes, options);
    std::vector<Image> images;
    for (const Scene& scene : scenes) images.push_back(render(scene, shared).image);
    const int gap = std::max(2, static_cast<int>(std::lround(6 * options.height / kReferenceRows)));
    return make_tiled_image(images, columns, gap, Eigen::Vector3d::Constant(0.75));
}

Camera fit_camera_to_scenes(const Bounds& bounds, const std::vector<Scene>& scenes,
                            const RenderOptions& options) {
    if (options.camera.distance > 0.0) return options.camera;
    Camera camera = options.camera;
    for (const Scene& scene : scenes)
        camera.top_reserved = std::max(camera.top_reserved, title_band_fraction(scene.title));
    const Bounds fitted =
        bounds.empty() ? Bounds{Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 2)} : bounds;
    return make_camera_view(camera, fitted, Bounds(), options.width, options.height).camera;
}

Camera RobotRenderer::fit_camera(const std::vector<Scene>& scenes,
                                 const RenderOptions& options) const {
    if (options.camera.distance > 0.0) return options.camera;
    Bounds all;
    for (const Scene& scene : scenes) all.add(compute_scene_bounds(scene, options));
    return fit_camera_to_scenes(all, scenes, options);
}

namespace {

// The floor grid under `floor_under` (or, when that is empty, under everything fitted); it takes
// no part in the camera's fit.
void add_floor_grid(DecorationTessellator& tessellator, const Bounds& floor_under) {
    for (const SimTK::DecorativeGeometry& g : render::make_floor_grid(floor_under)) {
        Placement p = placed(g.getTransform());
        p.fit = false;
        tessellator.add(g, p);
    }
}

// The title, line by line at the top left: the first line larger. Returns the pixel row of its
// last line's baseline (0 without a title).
double add_title(DecorationTessellator& tessellator, DrawList& list, const std::string& title,
                 double px) {
    double title_bottom = 0.0;  // pixels
    const std::vector<std::string> title_lines = split_title(title);
    for (std::size_t line = 0; line < title_lines.size(); ++line) {
        title_bottom += title_line_advance(static_cast<int>(line)) * px;
        Placement p = placed(SimTK::Transform(SimTK::Vec3(24 * px, title_bottom, 0)));
        p.text_view = render::TextView::MainOnly;
        tessellator.add(SimTK::DecorativeText(title_lines[line])
                            .setIsScreenText(true)
                            .setScale(title_line_scale(static_cast<int>(line))),
                        p);
        list.texts.back().centred = false;
    }
    return title_bottom;
}

// The inset's view: the main view's point of view, closer, clipped in front of the region.
CameraView make_detail_view(const Camera& main_camera, const SceneDetail& detail,
                            const DrawList& list, int w, int h) {
    Camera camera = main_camera;
    camera.target_in_0 = detail.centre_in_0;
    const double half_fov = 0.5 * camera.field_of_view_deg * kPi / 180;
    camera.distance = 1.05 * detail.radius / std::sin(std::min(half_fov, half_fov * w / h));
    Bounds region;
    region.add(detail.centre_in_0 - Eigen::Vector3d::Constant(detail.radius));
    region.add(detail.centre_in_0 + Eigen::Vector3d::Constant(detail.radius));
    Bounds all = list.fit_bounds;
    all.add(list.other_bounds);
    CameraView inset = make_camera_view(camera, region, all, w, h);
    inset.set_clipping_planes(
        std::max(camera.distance - 1.5 * detail.radius, 1e-3 * inset.far_plane), inset.far_plane);
    return inset;
}

// Pastes `small` into `image` with its top-left corner at (x0, y0), inside a dark border.
void paste_with_border(const Image& small, int x0, int y0, int border, Image& image) {
    const int w = small.width, h = small.height;
    for (int r = -border; r < h + border; ++r)
        for (int c = -border; c < w + border; ++c) {
            const int X = x0 + c, Y = y0 + r;
            if (X < 0 || Y < 0 || X >= image.width || Y >= image.height) continue;
            const bool edge = r < 0 || c < 0 || r >= h || c >= w;
            image.set_pixel(X, Y,
                            edge ? std::array<std::uint8_t, 3>{90, 90, 96} : small.pixel(c, r));
        }
}

// The detail inset, drawn and pasted at the top right of `out`, below the title.
void draw_detail_inset(render::OffscreenGl& gl, DrawList& list, const SceneDetail& detail,
                       const RenderOptions& options, render::OffscreenGl::Settings settings,
                       double px, double title_bottom, RenderedImage& out) {
    const int w = std::max(16, static_cast<int>(std::lround(kDetailFraction * options.width)));
    const int h = std::max(16, static_cast<int>(std::lround(kDetailFraction * options.height)));
    const CameraView inset = make_detail_view(out.camera.camera, detail, list, w, h);
    DecorationTessellator caption_tessellator(list);
    Placement p = placed(SimTK::Transform(SimTK::Vec3(10 * px, (10 + 15) * px, 0)));
    p.text_view = render::TextView::DetailOnly;
    caption_tessellator.add(
        SimTK::DecorativeText(detail.caption).setIsScreenText(true).setScale(0.85), p);
    list.texts.back().centred = false;
    settings.detail_view = true;
    const Image small = gl.draw(list, inset, settings);
    const int border = std::max(1, static_cast<int>(std::lround(2 * px)));
    const int x0 = options.width - w - static_cast<int>(std::lround(12 * px));
    const int y0 = static_cast<int>(std::lround(title_bottom + 16 * px));
    paste_with_border(small, x0, y0, border, out.image);
    out.detail_camera = inset;
    out.detail_corner_px = Eigen::Vector2i(x0, y0);
}

}  // namespace

RenderedImage RobotRenderer::render(const Scene& scene, const RenderOptions& options) const {
    check_options(options);
    std::optional<SceneDetail> detail;
    DrawList list = impl_->tessellate(scene, options, detail);
    if (list.fit_bounds.empty()) {  // nothing to fit: a 2 m cube on the floor
        list.fit_bounds.add(Eigen::Vector3d(-1, -1, 0));
        list.fit_bounds.add(Eigen::Vector3d(1, 1, 2));
    }
    DecorationTessellator tessellator(list);
    if (scene.floor_grid)
        add_floor_grid(tessellator,
                       scene.floor_under.empty() ? list.fit_bounds : scene.floor_under);
    const double px = options.height / kReferenceRows;
    const double title_bottom = add_title(tessellator, list, scene.title, px);

    RenderedImage out;
    Camera camera = options.camera;  // a fitted camera leaves the title's band free
    if (camera.distance <= 0.0)
        camera.top_reserved = std::max(camera.top_reserved, title_band_fraction(scene.title));
    out.camera =
        make_camera_view(camera, list.fit_bounds, list.other_bounds, options.width, options.height);
    if (std::max(options.width, options.height) > impl_->max_buffer_size)
        throw InputError("render options 'width' x 'height': OSMesa draws at most " +
                         std::to_string(impl_->max_buffer_size) + " pixels across");
    render::OffscreenGl::Settings settings;
    settings.supersampling = options.supersampling;
    settings.background = options.background;
    settings.label_scale = px;
    out.image = impl_->gl.draw(list, out.camera, settings);
    if (detail)
        draw_detail_inset(impl_->gl, list, *detail, options, settings, px, title_bottom, out);
    return out;
}

}  // namespace robomech
