// SPDX-License-Identifier: MIT
// Internal to the renderer: Simbody's DecorativeGeometry, placed in the picture, turned into the
// triangles, lines, points and labels of a DrawList. This is the renderer's implementation of
// SimTK::DecorativeGeometryImplementation, the visitor Simbody's own Visualizer implements.
// Meaning given here to what Simbody leaves to the renderer:
//   DecorativeFrame   three arrows x red, y green, z blue (or all in the geometry's colour),
//                     shaft radius 2.8% of the axis length;
//   DecorativeArrow   a shaft of radius 4 mm x line thickness (default thickness 2), a cone head
//                     of the arrow's tip length and 2.5 x the shaft radius;
//   DecorativeLine    a line of `line thickness` pixels (default 1) of the final image;
//   DecorativeText    a label facing the camera, on top of everything, cap height 18 px x scale
//                     on a 960-row image; screen text: the transform's x, y are pixels;
//   DecorativeMesh    smooth normals across shared vertices, except across edges sharper than
//                     40° (so a mesh that shares every vertex still shows a box's edges).
// Includes Simbody: only for files compiled with -UNDEBUG. Tested in
// tests/render/decoration_tessellator_test.cpp.
#pragma once

#include <Simbody.h>

#include <map>

#include "render/draw_list.hpp"

namespace robomech::render {

// Where one decoration goes in the picture.
struct Placement {
    SimTK::Transform X_GD;  // the geometry's frame D in frame 0 of the picture (m)
    SimTK::Vec3 extra_scale = SimTK::Vec3(1);   // times the geometry's scale factors
    bool greyed = false;                        // pale grey instead of its colour
    bool fit = true;                            // the camera is fitted to it (false: the floor)
    bool xray = false;                          // seen faded through whatever hides it (frames)
    TextView text_view = TextView::Everywhere;  // the views its labels appear in
};

// A mesh as shading triangles in its own frame: three positions and three normals per triangle.
struct ShadedMesh {
    std::vector<Eigen::Vector3f> positions;
    std::vector<Eigen::Vector3f> normals;
};

// Fan-triangulates each face; a corner's normal is the area-weighted mean of the normals of the
// faces around its vertex that lie within `crease_angle_deg` of its own face.
ShadedMesh make_shaded_mesh(const SimTK::PolygonalMesh& mesh, double crease_angle_deg = 40.0);

// The pale grey a greyed robot is drawn in, from its own colour (keeps a little of the shading).
Eigen::Vector3f make_greyed_colour(const Eigen::Vector3f& colour);

class DecorationTessellator : public SimTK::DecorativeGeometryImplementation {
public:
    // `cache`, when given, holds the shaded form of meshes keyed by &mesh.getImpl(); meshes not
    // in it are shaded on the fly.
    explicit DecorationTessellator(DrawList& out,
                                   const std::map<const void*, ShadedMesh>* cache = nullptr);

    void add(const SimTK::DecorativeGeometry& geometry, const Placement& placement);

    void implementPointGeometry(const SimTK::DecorativePoint&) override;
    void implementLineGeometry(const SimTK::DecorativeLine&) override;
    void implementBrickGeometry(const SimTK::DecorativeBrick&) override;
    void implementCylinderGeometry(const SimTK::DecorativeCylinder&) override;
    void implementCircleGeometry(const SimTK::DecorativeCircle&) override;
    void implementSphereGeometry(const SimTK::DecorativeSphere&) override;
    void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid&) override;
    void implementFrameGeometry(const SimTK::DecorativeFrame&) override;
    void implementTextGeometry(const SimTK::DecorativeText&) override;
    void implementMeshGeometry(const SimTK::DecorativeMesh&) override;
    void implementMeshFileGeometry(const SimTK::DecorativeMeshFile&) override;
    void implementTorusGeometry(const SimTK::DecorativeTorus&) override;
    void implementArrowGeometry(const SimTK::DecorativeArrow&) override;
    void implementConeGeometry(const SimTK::DecorativeCone&) override;

private:
    // The current geometry's local frame to frame 0, including its scale factors.
    Eigen::Vector3f to_ground(const Eigen::Vector3d& p_D) const;
    Eigen::Vector3f normal_to_ground(const Eigen::Vector3d& n_D) const;
    Eigen::Vector4f colour_of(const SimTK::DecorativeGeometry& g,
                              const Eigen::Vector3f& fallback) const;
    int resolution_of(const SimTK::DecorativeGeometry& g, int segments) const;
    // One local triangle (p in D, n in D), with the representation of the current geometry.
    void emit_triangle(const Eigen::Vector3d p[3], const Eigen::Vector3d n[3],
                       const Eigen::Vector4f& colour);
    void emit_line(const Eigen::Vector3d& a_D, const Eigen::Vector3d& b_D,
                   const Eigen::Vector4f& colour, float width_px);
    // A solid of revolution about the local axis from `base` along `axis`: radius r0 at the base,
    // r1 at the top, optional discs closing each end.
    void emit_frustum(const Eigen::Vector3d& base, const Eigen::Vector3d& axis, double length,
                      double r0, double r1, int segments, bool cap_base, bool cap_top,
                      const Eigen::Vector4f& colour);
    void emit_ellipsoid(const Eigen::Vector3d& radii, int segments, const Eigen::Vector4f& colour);
    void emit_arrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double shaft_radius,
                    double head_length, double head_radius, int segments,
                    const Eigen::Vector4f& colour);
    void emit_shaded_mesh(const ShadedMesh& mesh, const Eigen::Vector4f& colour);
    void emit_mesh(const SimTK::PolygonalMesh& mesh, const Eigen::Vector4f& colour);

    DrawList& out_;
    const std::map<const void*, ShadedMesh>* cache_;
    Placement placement_;
    SimTK::Vec3 scale_ = SimTK::Vec3(1);
    int representation_ = SimTK::DecorativeGeometry::DrawSurface;
};

}  // namespace robomech::render
