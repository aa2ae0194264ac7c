// make_meshes.cpp - generates the visual meshes of the robomech course robot
// (a cylindrical R-P-P arm with a spherical R-R-R wrist; its numbers: robots/cylindrical.yaml).
//
// Every mesh is modelled in its own link's standard-DH frame (placement identity), in metres.
// The files are Wavefront OBJ with per-vertex normals ("vn", faces "f v//n"), outward-facing
// counter-clockwise triangles, smooth normals on curved surfaces and flat normals on caps and
// box faces. Each part is a union of closed primitives, one OBJ group ("g") per primitive.
//
// HOW TO REGENERATE (from the repository root):
//     g++ -std=c++17 -O2 meshes/generator/make_meshes.cpp -o /tmp/make_meshes
//     /tmp/make_meshes meshes
//     /tmp/make_meshes --check meshes/*.obj      # parse the files back and verify them
//
// To change a dimension, edit the named constant in namespace `dim` below and regenerate.
// Standard library only, C++17.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

// ================================================================================================
// Dimensions (metres). Frames are the standard-DH link frames at q = 0, see meshes/README.md.
// ================================================================================================
namespace dim {
// Tessellation (segments around a full circle).
constexpr int SEG_LARGE = 64;  // pedestal, column, carriage collars
constexpr int SEG_SMALL = 48;  // wrist parts
constexpr int SEG_HEX = 6;     // hexagonal bolt heads

// --- base_pedestal.obj (link 0, frame 0: z up, origin on the floor on the column axis) ---
constexpr double FOOT_SIDE = 0.80;          // square foot plate, side length (x and y)
constexpr double FOOT_T = 0.03;             // foot plate thickness, z in [0, FOOT_T]
constexpr double PEDESTAL_R = 0.30;         // pedestal drum radius
constexpr double PEDESTAL_TOP = 0.15;       // drum top height (the column collar starts here)
constexpr double PEDESTAL_CHAMFER = 0.02;   // height of the chamfer ring at the drum top
constexpr double PEDESTAL_TOP_R = 0.28;     // drum radius at its very top (after the chamfer)
constexpr double BOLT_R = 0.025;            // hex bolt heads at the four plate corners
constexpr double BOLT_H = 0.02;
constexpr double BOLT_INSET = 0.06;         // bolt axis distance from the plate edges
constexpr double MARK_X0 = 0.31;            // +x0 index mark on the foot plate: x range,
constexpr double MARK_X1 = 0.39;
constexpr double MARK_HALF_W = 0.008;       //   half width in y,
constexpr double MARK_H = 0.005;            //   height above the plate

// --- column.obj (link 1, frame 1: z up, rotates about z by q1) ---
constexpr double COLUMN_R = 0.08;           // column radius
constexpr double COLUMN_BOTTOM = 0.15;      // = PEDESTAL_TOP
constexpr double COLUMN_TOP = 2.05;         // overall top of the column (top of the cap)
constexpr double COLLAR_R = 0.14;           // bottom collar disc
constexpr double COLLAR_TOP = 0.22;         // collar z in [COLUMN_BOTTOM, COLLAR_TOP]
constexpr double CAP_R = 0.10;              // top cap: disc of radius CAP_R ...
constexpr double CAP_DISC_T = 0.025;        //   ... and thickness CAP_DISC_T,
constexpr double CAP_CHAMFER_T = 0.015;     //   then a chamfer ring up to COLUMN_TOP
constexpr double CAP_TOP_R = 0.07;          //   ending at radius CAP_TOP_R
constexpr double RIB_INNER = 0.07;          // key rib along +x1 (makes q1 visible):
constexpr double RIB_OUTER = 0.11;          //   x in [RIB_INNER, RIB_OUTER],
constexpr double RIB_HALF_W = 0.015;        //   y in [-RIB_HALF_W, RIB_HALF_W],
                                            //   z from COLLAR_TOP to the cap's underside
constexpr double CAP_BOTTOM = COLUMN_TOP - CAP_CHAMFER_T - CAP_DISC_T;

// --- carriage.obj (link 2, frame 2: x2 tangential, y2 up (column axis), z2 radial) ---
constexpr double CAR_HALF_X = 0.15;         // body: x in [-CAR_HALF_X, CAR_HALF_X]
constexpr double CAR_HALF_Y = 0.18;         //       y in [-CAR_HALF_Y, CAR_HALF_Y] (vertical)
constexpr double CAR_Z_BACK = -0.15;        //       z in [CAR_Z_BACK, CAR_Z_FRONT] (radial)
constexpr double CAR_Z_FRONT = 0.22;
constexpr double CAR_COLLAR_R = 0.13;       // sleeve collars around the column (axis y2),
constexpr double CAR_COLLAR_T = 0.03;       //   above and below the body
constexpr double CAR_BUSH_HALF = 0.07;      // square guide bushing for the radial arm,
constexpr double CAR_BUSH_T = 0.03;         //   on the front face, z in [FRONT, FRONT + T]

// --- radial_arm.obj (link 3, frame 3: same axes as frame 2, origin at the wrist centre) ---
constexpr double ARM_FRONT_Z = -0.10;       // front end of the arm (the wrist centre is z = 0)
constexpr double ARM_LENGTH = 1.45;         // arm extends backward to ARM_FRONT_Z - ARM_LENGTH
constexpr double ARM_HALF = 0.045;          // bar cross-section 0.09 x 0.09 (x, y)
constexpr double ARM_PLATE_HALF = 0.06;     // front end plate 0.12 x 0.12 ...
constexpr double ARM_PLATE_T = 0.02;        //   ... z in [ARM_FRONT_Z - T, ARM_FRONT_Z]

// --- wrist_roll.obj (link 4, frame 4: y4 = joint 4 axis (along the arm), z4 = joint 5 axis) ---
constexpr double ROLL_R = 0.05;             // roll housing, a cylinder along y4
constexpr double ROLL_Y0 = -0.10;           //   y in [ROLL_Y0, ROLL_Y1] (toward the arm)
constexpr double ROLL_Y1 = -0.02;
constexpr double FORK_Z_IN = 0.045;         // fork plates at |z| in [FORK_Z_IN, FORK_Z_OUT]
constexpr double FORK_Z_OUT = 0.06;
constexpr double FORK_HALF_X = 0.035;       //   x in [-FORK_HALF_X, FORK_HALF_X]
constexpr double FORK_Y0 = -0.05;           //   y from FORK_Y0 to 0, rounded off at the top by
                                            //   a boss of radius FORK_HALF_X on the z4 axis
constexpr double FORK_BRIDGE_Y1 = -0.04;    // bridge joining the plates, y in [FORK_Y0, this]

// --- wrist_pitch.obj (link 5, frame 5: y5 = joint 5 axis, z5 = joint 6 axis) ---
constexpr double HUB_R = 0.035;             // hub between the fork plates, along y5
constexpr double HUB_HALF_L = 0.04;         //   y in [-HUB_HALF_L, HUB_HALF_L]
constexpr double STEM_R = 0.03;             // stem toward the flange, along +z5
constexpr double STEM_Z1 = 0.05;            //   z in [0, STEM_Z1]

// --- flange_gripper.obj (link 6, frame 6: z6 = joint 6 axis, TCP at z6 = 0.10) ---
constexpr double FLANGE_R = 0.04;           // flange disc
constexpr double FLANGE_Z0 = 0.05;          //   z in [FLANGE_Z0, FLANGE_Z1]
constexpr double FLANGE_Z1 = 0.065;
constexpr double FMARK_X1 = 0.05;           // q6 marker bump on the +x6 side of the flange,
constexpr double FMARK_X0 = 0.036;          //   x in [FMARK_X0, FMARK_X1] (starts inside the disc)
constexpr double FMARK_HALF_Y = 0.006;
constexpr double FMARK_INSET = 0.0025;      //   z in [FLANGE_Z0 + inset, FLANGE_Z1 - inset]
constexpr double PALM_HALF_X = 0.04;        // gripper palm box
constexpr double PALM_HALF_Y = 0.015;
constexpr double PALM_Z1 = 0.085;           //   z in [FLANGE_Z1, PALM_Z1]
constexpr double FINGER_X = 0.025;          // finger centres at x = +-FINGER_X
constexpr double FINGER_SX = 0.012;         // finger size (x, y, z)
constexpr double FINGER_SY = 0.02;
constexpr double FINGER_SZ = 0.04;          //   z in [PALM_Z1, PALM_Z1 + FINGER_SZ]
constexpr double TCP_Z = 0.10;              // tool centre point (documentation / check only)
}  // namespace dim

// ================================================================================================
// Small geometry
// ================================================================================================
struct V3 {
    double x = 0, y = 0, z = 0;
};
static V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
static V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
static V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
static double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static V3 cross(V3 a, V3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
static double norm(V3 a) { return std::sqrt(dot(a, a)); }
static V3 normalized(V3 a) { return (1.0 / norm(a)) * a; }

constexpr double kPi = 3.14159265358979323846;

struct Corner {
    V3 p, n;  // position, unit normal
};
struct Tri {
    Corner c[3];  // counter-clockwise seen from outside
};
struct Primitive {
    std::string name;
    std::vector<Tri> tris;
};
struct Part {
    std::string file;     // e.g. "column.obj"
    std::string header;   // comment lines (without '#')
    std::vector<Primitive> prims;
};

enum class Axis { X, Y, Z };

// A local frame (u, v, w) with w along `axis`, obtained from the world axes by a cyclic
// permutation (a proper rotation, so counter-clockwise winding is preserved).
static V3 to_world(Axis a, V3 l) {
    switch (a) {
        case Axis::Z: return {l.x, l.y, l.z};
        case Axis::X: return {l.z, l.x, l.y};  // u -> y, v -> z, w -> x
        case Axis::Y: return {l.y, l.z, l.x};  // u -> z, v -> x, w -> y
    }
    return l;
}
static V3 to_local(Axis a, V3 w) {
    switch (a) {
        case Axis::Z: return {w.x, w.y, w.z};
        case Axis::X: return {w.y, w.z, w.x};
        case Axis::Y: return {w.z, w.x, w.y};
    }
    return w;
}

static void add_tri(Primitive& pr, Corner a, Corner b, Corner c) { pr.tris.push_back({{a, b, c}}); }
// Quad a-b-c-d (counter-clockwise seen from outside), flat normal n.
static void add_quad(Primitive& pr, V3 a, V3 b, V3 c, V3 d, V3 n) {
    add_tri(pr, {a, n}, {b, n}, {c, n});
    add_tri(pr, {a, n}, {c, n}, {d, n});
}

// ================================================================================================
// Primitives
// ================================================================================================

// Axis-aligned box [lo, hi]; flat normals (4 own vertices per face).
static Primitive box(const std::string& name, V3 lo, V3 hi) {
    Primitive pr{name, {}};
    for (Axis ax : {Axis::X, Axis::Y, Axis::Z}) {
        const V3 l0 = to_local(ax, lo), l1 = to_local(ax, hi);
        auto W = [&](double u, double v, double w) { return to_world(ax, {u, v, w}); };
        // +w face, counter-clockwise seen from +w
        add_quad(pr, W(l0.x, l0.y, l1.z), W(l1.x, l0.y, l1.z), W(l1.x, l1.y, l1.z),
                 W(l0.x, l1.y, l1.z), to_world(ax, {0, 0, 1}));
        // -w face, reversed order
        add_quad(pr, W(l0.x, l0.y, l0.z), W(l0.x, l1.y, l0.z), W(l1.x, l1.y, l0.z),
                 W(l1.x, l0.y, l0.z), to_world(ax, {0, 0, -1}));
    }
    return pr;
}

static Primitive box_centred(const std::string& name, V3 centre, V3 size) {
    const V3 h = 0.5 * size;
    return box(name, centre - h, centre + h);
}

// Truncated cone (frustum) along `axis`, through the point `centre` (its coordinate along the
// axis is ignored), from axis coordinate a to b (a < b), radius ra at a and rb at b.
// A zero radius at one end makes a cone with an apex. Smooth side normals, flat caps.
static Primitive frustum(const std::string& name, Axis axis, V3 centre, double a, double b,
                         double ra, double rb, int segments) {
    Primitive pr{name, {}};
    const V3 c = to_local(axis, centre);
    const double slope = (ra - rb) / (b - a);  // normal's w component before normalising
    auto P = [&](int k, double w, double r) {
        const double t = 2.0 * kPi * k / segments;
        return to_world(axis, {c.x + r * std::cos(t), c.y + r * std::sin(t), w});
    };
    auto N = [&](double t) {
        return to_world(axis, normalized(V3{std::cos(t), std::sin(t), slope}));
    };
    const V3 n_bottom = to_world(axis, {0, 0, -1}), n_top = to_world(axis, {0, 0, 1});
    const V3 centre_a = to_world(axis, {c.x, c.y, a}), centre_b = to_world(axis, {c.x, c.y, b});
    for (int k = 0; k < segments; ++k) {
        const double t0 = 2.0 * kPi * k / segments, t1 = 2.0 * kPi * (k + 1) / segments;
        const double tm = 0.5 * (t0 + t1);
        const V3 b0 = P(k, a, ra), b1 = P(k + 1, a, ra), u0 = P(k, b, rb), u1 = P(k + 1, b, rb);
        // side
        if (rb == 0.0) {
            add_tri(pr, {b0, N(t0)}, {b1, N(t1)}, {u0, N(tm)});
        } else if (ra == 0.0) {
            add_tri(pr, {b0, N(tm)}, {u1, N(t1)}, {u0, N(t0)});
        } else {
            add_tri(pr, {b0, N(t0)}, {b1, N(t1)}, {u1, N(t1)});
            add_tri(pr, {b0, N(t0)}, {u1, N(t1)}, {u0, N(t0)});
        }
        // caps (fans around the axis point)
        if (ra > 0.0) add_tri(pr, {centre_a, n_bottom}, {b1, n_bottom}, {b0, n_bottom});
        if (rb > 0.0) add_tri(pr, {centre_b, n_top}, {u0, n_top}, {u1, n_top});
    }
    return pr;
}

static Primitive cylinder(const std::string& name, Axis axis, V3 centre, double a, double b,
                          double r, int segments) {
    return frustum(name, axis, centre, a, b, r, r, segments);
}

// ================================================================================================
// The parts
// ================================================================================================
static std::vector<Part> make_parts() {
    using namespace dim;
    std::vector<Part> parts;

    {  // link 0
        Part p{"base_pedestal.obj",
               "robomech course robot - link 0 (fixed base): pedestal and foot plate\n"
               "frame 0: z up, origin on the floor on the column axis; units m",
               {}};
        const double h = 0.5 * FOOT_SIDE;
        p.prims.push_back(box("foot_plate", {-h, -h, 0.0}, {h, h, FOOT_T}));
        p.prims.push_back(cylinder("pedestal_drum", Axis::Z, {}, FOOT_T,
                                   PEDESTAL_TOP - PEDESTAL_CHAMFER, PEDESTAL_R, SEG_LARGE));
        p.prims.push_back(frustum("pedestal_chamfer", Axis::Z, {}, PEDESTAL_TOP - PEDESTAL_CHAMFER,
                                  PEDESTAL_TOP, PEDESTAL_R, PEDESTAL_TOP_R, SEG_LARGE));
        const double b = h - BOLT_INSET;
        int i = 0;
        for (double sx : {1.0, -1.0})
            for (double sy : {1.0, -1.0})
                p.prims.push_back(cylinder("bolt_" + std::to_string(i++), Axis::Z, {sx * b, sy * b, 0},
                                           FOOT_T, FOOT_T + BOLT_H, BOLT_R, SEG_HEX));
        p.prims.push_back(box("x0_index_mark", {MARK_X0, -MARK_HALF_W, FOOT_T},
                              {MARK_X1, MARK_HALF_W, FOOT_T + MARK_H}));
        parts.push_back(p);
    }
    {  // link 1
        Part p{"column.obj",
               "robomech course robot - link 1: rotating column (joint 1 about z1)\n"
               "frame 1: z up (= z0), origin on the floor on the column axis; key rib on +x1; units m",
               {}};
        p.prims.push_back(cylinder("collar", Axis::Z, {}, COLUMN_BOTTOM, COLLAR_TOP, COLLAR_R, SEG_LARGE));
        p.prims.push_back(cylinder("shaft", Axis::Z, {}, COLLAR_TOP, CAP_BOTTOM, COLUMN_R, SEG_LARGE));
        p.prims.push_back(cylinder("cap_disc", Axis::Z, {}, CAP_BOTTOM, CAP_BOTTOM + CAP_DISC_T, CAP_R,
                                   SEG_LARGE));
        p.prims.push_back(frustum("cap_chamfer", Axis::Z, {}, CAP_BOTTOM + CAP_DISC_T, COLUMN_TOP, CAP_R,
                                  CAP_TOP_R, SEG_LARGE));
        p.prims.push_back(box("key_rib_plus_x", {RIB_INNER, -RIB_HALF_W, COLLAR_TOP},
                              {RIB_OUTER, RIB_HALF_W, CAP_BOTTOM}));
        parts.push_back(p);
    }
    {  // link 2
        Part p{"carriage.obj",
               "robomech course robot - link 2: vertical carriage sliding on the column (joint 2)\n"
               "frame 2: x2 tangential (= y1), y2 up (= z1, the column axis), z2 radial (= x1, toward\n"
               "the arm); origin on the column axis at height 0.8 + q2; units m",
               {}};
        p.prims.push_back(box("body", {-CAR_HALF_X, -CAR_HALF_Y, CAR_Z_BACK},
                              {CAR_HALF_X, CAR_HALF_Y, CAR_Z_FRONT}));
        p.prims.push_back(cylinder("collar_top", Axis::Y, {}, CAR_HALF_Y, CAR_HALF_Y + CAR_COLLAR_T,
                                   CAR_COLLAR_R, SEG_LARGE));
        p.prims.push_back(cylinder("collar_bottom", Axis::Y, {}, -CAR_HALF_Y - CAR_COLLAR_T, -CAR_HALF_Y,
                                   CAR_COLLAR_R, SEG_LARGE));
        p.prims.push_back(box("arm_bushing", {-CAR_BUSH_HALF, -CAR_BUSH_HALF, CAR_Z_FRONT},
                              {CAR_BUSH_HALF, CAR_BUSH_HALF, CAR_Z_FRONT + CAR_BUSH_T}));
        parts.push_back(p);
    }
    {  // link 3
        Part p{"radial_arm.obj",
               "robomech course robot - link 3: radial arm sliding through the carriage (joint 3)\n"
               "frame 3: axes as frame 2 (x3 tangential, y3 up, z3 radial outward); origin at the\n"
               "arm's front end = wrist centre, radius 0.5 + q3; the arm extends along -z3; units m",
               {}};
        const double z_back = ARM_FRONT_Z - ARM_LENGTH, z_plate = ARM_FRONT_Z - ARM_PLATE_T;
        p.prims.push_back(box("bar", {-ARM_HALF, -ARM_HALF, z_back}, {ARM_HALF, ARM_HALF, z_plate}));
        p.prims.push_back(box("end_plate", {-ARM_PLATE_HALF, -ARM_PLATE_HALF, z_plate},
                              {ARM_PLATE_HALF, ARM_PLATE_HALF, ARM_FRONT_Z}));
        parts.push_back(p);
    }
    {  // link 4
        Part p{"wrist_roll.obj",
               "robomech course robot - link 4: wrist roll housing and fork\n"
               "frame 4: origin at the wrist centre; y4 = joint 4 axis (along the arm, outward),\n"
               "z4 = joint 5 axis (held by the fork plates); units m",
               {}};
        p.prims.push_back(cylinder("roll_housing", Axis::Y, {}, ROLL_Y0, ROLL_Y1, ROLL_R, SEG_SMALL));
        p.prims.push_back(box("fork_bridge", {-FORK_HALF_X, FORK_Y0, -FORK_Z_OUT},
                              {FORK_HALF_X, FORK_BRIDGE_Y1, FORK_Z_OUT}));
        p.prims.push_back(box("fork_plate_plus_z", {-FORK_HALF_X, FORK_Y0, FORK_Z_IN},
                              {FORK_HALF_X, 0.0, FORK_Z_OUT}));
        p.prims.push_back(box("fork_plate_minus_z", {-FORK_HALF_X, FORK_Y0, -FORK_Z_OUT},
                              {FORK_HALF_X, 0.0, -FORK_Z_IN}));
        p.prims.push_back(cylinder("fork_boss_plus_z", Axis::Z, {}, FORK_Z_IN, FORK_Z_OUT, FORK_HALF_X,
                                   SEG_SMALL));
        p.prims.push_back(cylinder("fork_boss_minus_z", Axis::Z, {}, -FORK_Z_OUT, -FORK_Z_IN, FORK_HALF_X,
                                   SEG_SMALL));
        parts.push_back(p);
    }
    {  // link 5
        Part p{"wrist_pitch.obj",
               "robomech course robot - link 5: wrist pitch hub and stem\n"
               "frame 5: origin at the wrist centre; y5 = joint 5 axis, z5 = joint 6 axis; units m",
               {}};
        p.prims.push_back(cylinder("hub", Axis::Y, {}, -HUB_HALF_L, HUB_HALF_L, HUB_R, SEG_SMALL));
        p.prims.push_back(cylinder("stem", Axis::Z, {}, 0.0, STEM_Z1, STEM_R, SEG_SMALL));
        parts.push_back(p);
    }
    {  // link 6
        Part p{"flange_gripper.obj",
               "robomech course robot - link 6: tool flange and two-finger gripper\n"
               "frame 6: origin at the wrist centre; z6 = joint 6 axis; TCP at z6 = 0.10 between the\n"
               "fingertips; marker bump on the +x6 side of the flange; units m",
               {}};
        p.prims.push_back(cylinder("flange", Axis::Z, {}, FLANGE_Z0, FLANGE_Z1, FLANGE_R, SEG_SMALL));
        p.prims.push_back(box("q6_marker_plus_x", {FMARK_X0, -FMARK_HALF_Y, FLANGE_Z0 + FMARK_INSET},
                              {FMARK_X1, FMARK_HALF_Y, FLANGE_Z1 - FMARK_INSET}));
        p.prims.push_back(box("palm", {-PALM_HALF_X, -PALM_HALF_Y, FLANGE_Z1},
                              {PALM_HALF_X, PALM_HALF_Y, PALM_Z1}));
        const double fz = PALM_Z1 + 0.5 * FINGER_SZ;
        p.prims.push_back(box_centred("finger_plus_x", {FINGER_X, 0, fz}, {FINGER_SX, FINGER_SY, FINGER_SZ}));
        p.prims.push_back(box_centred("finger_minus_x", {-FINGER_X, 0, fz}, {FINGER_SX, FINGER_SY, FINGER_SZ}));
        parts.push_back(p);
    }
    return parts;
}

// Intended bounding boxes, written out from the constants (used by --check).
struct BBox {
    V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    void add(V3 p) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
};
static std::map<std::string, BBox> expected_bboxes() {
    using namespace dim;
    std::map<std::string, BBox> m;
    const double h = 0.5 * FOOT_SIDE;
    m["base_pedestal.obj"] = {{-h, -h, 0.0}, {h, h, PEDESTAL_TOP}};
    m["column.obj"] = {{-COLLAR_R, -COLLAR_R, COLUMN_BOTTOM}, {COLLAR_R, COLLAR_R, COLUMN_TOP}};
    m["carriage.obj"] = {{-CAR_HALF_X, -CAR_HALF_Y - CAR_COLLAR_T, CAR_Z_BACK},
                         {CAR_HALF_X, CAR_HALF_Y + CAR_COLLAR_T, CAR_Z_FRONT + CAR_BUSH_T}};
    m["radial_arm.obj"] = {{-ARM_PLATE_HALF, -ARM_PLATE_HALF, ARM_FRONT_Z - ARM_LENGTH},
                           {ARM_PLATE_HALF, ARM_PLATE_HALF, ARM_FRONT_Z}};
    m["wrist_roll.obj"] = {{-ROLL_R, ROLL_Y0, -FORK_Z_OUT}, {ROLL_R, FORK_HALF_X, FORK_Z_OUT}};
    m["wrist_pitch.obj"] = {{-HUB_R, -HUB_HALF_L, -HUB_R}, {HUB_R, HUB_HALF_L, STEM_Z1}};
    m["flange_gripper.obj"] = {{-PALM_HALF_X, -FLANGE_R, FLANGE_Z0},
                               {FMARK_X1, FLANGE_R, PALM_Z1 + FINGER_SZ}};
    return m;
}

// ================================================================================================
// OBJ writer
// ================================================================================================
static double round6(double v) {
    double r = std::round(v * 1e6) / 1e6;
    return r == 0.0 ? 0.0 : r;  // no "-0.000000"
}
static std::string fmt3(V3 a) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f", round6(a.x), round6(a.y), round6(a.z));
    return buf;
}

static bool write_obj(const Part& part, const std::string& path) {
    std::vector<std::string> vs, ns;
    std::unordered_map<std::string, int> vmap, nmap;
    auto index = [](std::vector<std::string>& list, std::unordered_map<std::string, int>& map,
                    const std::string& key) {
        auto it = map.find(key);
        if (it != map.end()) return it->second;
        list.push_back(key);
        const int i = static_cast<int>(list.size());  // 1-based
        map.emplace(key, i);
        return i;
    };
    // faces per primitive as (v, n) index triples
    std::vector<std::vector<std::array<int, 6>>> faces(part.prims.size());
    size_t ntri = 0;
    for (size_t i = 0; i < part.prims.size(); ++i) {
        for (const Tri& t : part.prims[i].tris) {
            std::array<int, 6> f{};
            for (int k = 0; k < 3; ++k) {
                f[2 * k] = index(vs, vmap, fmt3(t.c[k].p));
                f[2 * k + 1] = index(ns, nmap, fmt3(normalized(t.c[k].n)));
            }
            faces[i].push_back(f);
            ++ntri;
        }
    }
    std::ofstream out(path, std::ios::binary);
    if (!out) {
        std::cerr << "cannot write " << path << "\n";
        return false;
    }
    std::istringstream hs(part.header);
    for (std::string line; std::getline(hs, line);) out << "# " << line << "\n";
    out << "# generated by meshes/generator/make_meshes.cpp - do not edit by hand, regenerate:\n"
           "#   g++ -std=c++17 -O2 meshes/generator/make_meshes.cpp -o /tmp/make_meshes && "
           "/tmp/make_meshes meshes\n";
    out << "# " << vs.size() << " vertices, " << ns.size() << " normals, " << ntri << " triangles, "
        << part.prims.size() << " primitives (one group each, each closed)\n";
    std::string oname = part.file.substr(0, part.file.rfind('.'));
    out << "o " << oname << "\n";
    for (const auto& v : vs) out << "v " << v << "\n";
    for (const auto& n : ns) out << "vn " << n << "\n";
    for (size_t i = 0; i < part.prims.size(); ++i) {
        out << "g " << part.prims[i].name << "\n";
        for (const auto& f : faces[i])
            out << "f " << f[0] << "//" << f[1] << " " << f[2] << "//" << f[3] << " " << f[4] << "//"
                << f[5] << "\n";
    }
    out.close();
    std::cout << "wrote " << path << ": " << vs.size() << " v, " << ns.size() << " vn, " << ntri
              << " triangles\n";
    return static_cast<bool>(out);
}

// ================================================================================================
// OBJ checker (--check)
// ================================================================================================
static std::string basename_of(const std::string& p) {
    const auto s = p.find_last_of("/\\");
    return s == std::string::npos ? p : p.substr(s + 1);
}

static bool check_obj(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::cout << "FAIL " << path << ": cannot open\n";
        return false;
    }
    std::vector<V3> vs, ns;
    struct Face {
        int v[3], n[3], group;
    };
    std::vector<Face> faces;
    std::vector<std::string> groups{"(default)"};
    int group = 0;
    int errors = 0;
    auto err = [&](const std::string& m) {
        if (errors < 20) std::cout << "  error: " << m << "\n";
        ++errors;
    };
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream ls(line);
        std::string tag;
        if (!(ls >> tag) || tag[0] == '#') continue;
        if (tag == "v" || tag == "vn") {
            V3 a;
            if (!(ls >> a.x >> a.y >> a.z)) err("line " + std::to_string(lineno) + ": bad " + tag);
            (tag == "v" ? vs : ns).push_back(a);
        } else if (tag == "g" || tag == "o") {
            std::string name;
            ls >> name;
            if (tag == "o" && faces.empty()) continue;  // object name before any face
            groups.push_back(name);
            group = static_cast<int>(groups.size()) - 1;
        } else if (tag == "f") {
            std::vector<std::pair<int, int>> c;
            for (std::string tok; ls >> tok;) {
                int vi = 0, ni = 0;
                const auto s1 = tok.find('/');
                try {
                    vi = std::stoi(tok.substr(0, s1));
                    if (s1 != std::string::npos) {
                        const auto s2 = tok.find('/', s1 + 1);
                        if (s2 != std::string::npos && s2 + 1 < tok.size()) ni = std::stoi(tok.substr(s2 + 1));
                    }
                } catch (...) {
                    err("line " + std::to_string(lineno) + ": bad face token " + tok);
                }
                if (vi < 0) vi = static_cast<int>(vs.size()) + 1 + vi;  // relative indices
                if (ni < 0) ni = static_cast<int>(ns.size()) + 1 + ni;
                c.push_back({vi, ni});
            }
            if (c.size() != 3) err("line " + std::to_string(lineno) + ": not a triangle");
            for (size_t k = 1; k + 1 < c.size(); ++k) {  // fan (triangles expected)
                Face f{{c[0].first, c[k].first, c[k + 1].first}, {c[0].second, c[k].second, c[k + 1].second},
                       group};
                faces.push_back(f);
            }
        }
    }
    // index validity
    for (const Face& f : faces)
        for (int k = 0; k < 3; ++k) {
            if (f.v[k] < 1 || f.v[k] > static_cast<int>(vs.size())) err("vertex index out of range");
            if (f.n[k] < 1 || f.n[k] > static_cast<int>(ns.size())) err("missing or invalid normal index");
        }
    if (errors) {
        std::cout << "FAIL " << path << ": " << errors << " error(s)\n";
        return false;
    }
    // normals unit length
    double worst_len = 0;
    for (const V3& n : ns) worst_len = std::max(worst_len, std::fabs(norm(n) - 1.0));
    if (worst_len > 1e-5) err("normal not unit length, |len-1| = " + std::to_string(worst_len));

    // per face: non-degenerate, vertex normals agree with the winding
    BBox bb;
    for (const V3& v : vs) bb.add(v);
    double min_dot = 1.0;
    for (const Face& f : faces) {
        const V3 a = vs[f.v[0] - 1], b = vs[f.v[1] - 1], c = vs[f.v[2] - 1];
        const V3 g = cross(b - a, c - a);
        if (norm(g) < 1e-14) {
            err("degenerate triangle");
            continue;
        }
        const V3 gn = normalized(g);
        for (int k = 0; k < 3; ++k) min_dot = std::min(min_dot, dot(gn, normalized(ns[f.n[k] - 1])));
    }
    if (min_dot <= 0.0) err("a vertex normal points against its triangle's winding");

    // per group: closed, consistently oriented, positive volume
    std::map<int, std::vector<const Face*>> by_group;
    for (const Face& f : faces) by_group[f.group].push_back(&f);
    std::cout << path << "\n";
    for (const auto& [gi, fl] : by_group) {
        // weld positions (1e-6 m grid) so that split vertices count as one
        std::map<std::tuple<long long, long long, long long>, int> weld;
        auto key = [&](int vi) {
            const V3 p = vs[vi - 1];
            auto q = [](double x) { return static_cast<long long>(std::llround(x * 1e6)); };
            auto k = std::make_tuple(q(p.x), q(p.y), q(p.z));
            auto it = weld.find(k);
            if (it != weld.end()) return it->second;
            const int id = static_cast<int>(weld.size());
            weld.emplace(k, id);
            return id;
        };
        std::map<std::pair<int, int>, int> directed;
        double vol = 0;
        for (const Face* f : fl) {
            int w[3];
            for (int k = 0; k < 3; ++k) w[k] = key(f->v[k]);
            for (int k = 0; k < 3; ++k) ++directed[{w[k], w[(k + 1) % 3]}];
            vol += dot(vs[f->v[0] - 1], cross(vs[f->v[1] - 1], vs[f->v[2] - 1])) / 6.0;
        }
        int open = 0, bad = 0;
        for (const auto& [e, cnt] : directed) {
            if (cnt != 1) ++bad;  // an edge used twice in the same direction
            auto r = directed.find({e.second, e.first});
            if (r == directed.end()) ++open;
            else if (r->second != 1) ++bad;
        }
        const bool ok = open == 0 && bad == 0 && vol > 0.0;
        std::printf("  group %-22s %5zu tris  closed:%s  oriented:%s  volume %.6e m^3\n",
                    groups[gi].c_str(), fl.size(), open == 0 ? "yes" : "NO", bad == 0 ? "yes" : "NO", vol);
        if (!ok) err("group " + groups[gi] + " is not a closed, outward-oriented solid");
    }
    // bounding box vs intended
    std::printf("  bbox  x [%.4f, %.4f]  y [%.4f, %.4f]  z [%.4f, %.4f]\n", bb.lo.x, bb.hi.x, bb.lo.y,
                bb.hi.y, bb.lo.z, bb.hi.z);
    const auto ex = expected_bboxes();
    const auto it = ex.find(basename_of(path));
    if (it != ex.end()) {
        const BBox& e = it->second;
        const double d = std::max({std::fabs(e.lo.x - bb.lo.x), std::fabs(e.lo.y - bb.lo.y),
                                   std::fabs(e.lo.z - bb.lo.z), std::fabs(e.hi.x - bb.hi.x),
                                   std::fabs(e.hi.y - bb.hi.y), std::fabs(e.hi.z - bb.hi.z)});
        if (d > 2e-6) err("bounding box differs from the intended one by " + std::to_string(d) + " m");
        else std::printf("  bbox matches the intended dimensions (max deviation %.1e m)\n", d);
    } else {
        std::cout << "  (no intended bounding box known for this file name)\n";
    }
    in.clear();
    in.seekg(0, std::ios::end);
    const long long bytes = static_cast<long long>(in.tellg());
    if (bytes >= 1024 * 1024) err("file is not smaller than 1 MiB");
    std::printf("  %zu v, %zu vn, %zu f (triangles), %zu groups, %lld bytes, max |n|-1 = %.1e\n",
                vs.size(), ns.size(), faces.size(), by_group.size(), bytes, worst_len);
    std::cout << (errors ? "FAIL " : "OK   ") << path << "\n";
    return errors == 0;
}

// ================================================================================================
int main(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == "--check") {
        if (argc < 3) {
            std::cerr << "usage: make_meshes --check FILE.obj...\n";
            return 2;
        }
        bool all = true;
        for (int i = 2; i < argc; ++i) all = check_obj(argv[i]) && all;
        return all ? 0 : 1;
    }
    if (argc != 2 || argv[1][0] == '-') {
        std::cerr << "usage: make_meshes OUTPUT_DIR        write the course robot's OBJ meshes\n"
                     "       make_meshes --check FILE...   verify OBJ files\n";
        return 2;
    }
    std::string dir = argv[1];
    if (!dir.empty() && dir.back() != '/') dir += '/';
    bool ok = true;
    for (const Part& p : make_parts()) ok = write_obj(p, dir + p.file) && ok;
    return ok ? 0 : 1;
}
