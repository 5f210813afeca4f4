#pragma once
// The render form of every primitive, in its own object space. Each shape offers all
// crossings along a line (volume spans or surface sheets), an inside test and a normal.
// Lines are o + t d with d not necessarily unit: t is the world ray's parameter, because
// the ray is carried into object space by the affine inverse without renormalising.
#include <cmath>
#include <concepts>
#include <memory>
#include <utility>
#include <variant>
#include <vector>

#include "tracer/geometry/crossings.hpp"
#include "tracer/geometry/spans.hpp"
#include "tracer/geometry/text.hpp"

namespace pov::fn { class Program; }

namespace pov::trace {

// Every render shape has the members below (the RenderShape concept checks them, so a shape
// added to the variant without one of them does not compile):
//   hits(leaf, o, d, wlo, whi, out)  appends the spans/sheets along the whole line; sheets may
//                                    be restricted to [wlo, whi] (they influence nothing else)
//   inside(p)                        POV-Ray's inside test (thin surfaces: false)
//   normal(p, part, uv)              outward object-space normal (not normalised); uv filled
//                                    where the shape has texture coordinates
//   bounds()                         object-space bounds (may be infinite)
//   solid()                          whether it encloses a volume (else it only makes sheets)
// and optionally geometric_normal(p, part) when the shading normal is interpolated.
#define POV_RENDER_SHAPE_MEMBERS                                                                        \
    void hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const; \
    bool inside(const Vec3& p) const;                                                                    \
    Vec3 normal(const Vec3& p, int part, Vec2& uv) const;                                                \
    AABB bounds() const;                                                                                 \
    bool solid() const;

struct SphereShape { Vec3 c{0.0}; double r = 1.0; POV_RENDER_SHAPE_MEMBERS };
struct BoxShape { Vec3 lo{-1.0}, hi{1.0}; POV_RENDER_SHAPE_MEMBERS };
// Half-space n.p < d.
struct PlaneShape { Vec3 n{0.0, 1.0, 0.0}; double d = 0.0; POV_RENDER_SHAPE_MEMBERS };
// Canonical frustum: 0 <= z <= 1, radius r0 + (r1 - r0) z (a cylinder has r0 = r1 = 1).
// The map from the written base/cap/radii is folded into the leaf transform.
// Parts: 0 side, 1 base cap (z = 0), 2 top cap (z = 1).
struct ConeShape { double r0 = 1.0, r1 = 1.0; bool open = false; POV_RENDER_SHAPE_MEMBERS };
// Around the y axis in the xz-plane.
struct TorusShape { double R = 1.0, r = 0.25; POV_RENDER_SHAPE_MEMBERS };
struct DiscShape { Vec3 c{0.0}, n{0.0, 1.0, 0.0}; double r2 = 1.0, h2 = 0.0; POV_RENDER_SHAPE_MEMBERS };
// One triangle; `smooth` interpolates n[] by barycentrics.
struct TriangleShape {
    Vec3 p[3];
    Vec3 n[3];
    bool smooth = false;
    POV_RENDER_SHAPE_MEMBERS
    Vec3 geometric_normal(const Vec3& p, int part) const;
};
struct PolygonShape {
    Vec3 n{0.0, 0.0, 1.0};  // unit plane normal (Newell)
    double d = 0.0;         // plane n.p = d
    int ax = 0, ay = 1;     // projection axes for the 2D even-odd test
    std::vector<Vec2> a, b; // edges, projected
    POV_RENDER_SHAPE_MEMBERS
};
// p^T A p + b.p + c < 0 inside (A symmetric). `box`: object-space bounds (infinite unless
// the quadric is an ellipsoid).
struct QuadricShape {
    glm::dmat3 A{1.0};
    Vec3 b{0.0};
    double c = -1.0;
    AABB box = AABB::everything();
    POV_RENDER_SHAPE_MEMBERS
};
// Algebraic surface sum c x^i y^j z^k < 0 inside (poly.cpp); order <= kMaxPolyDegree.
struct PolyTerm3 { int i = 0, j = 0, k = 0; double c = 0.0; };
struct PolyShape {
    int order = 2;
    std::vector<PolyTerm3> terms;
    POV_RENDER_SHAPE_MEMBERS
    void line(const Vec3& o, const Vec3& d, double* c) const;  // P(o + s d), c[0..order]
    double value(const Vec3& p) const;
};
// superellipsoid { <e, n> } in [-1, 1]^3 (superellipsoid.cpp): k_xy = 2/e, k_z = 2/n.
struct SuperellipsoidShape {
    double k_xy = 1.0, k_z = 1.0;
    bool convex = true;  // e, n <= 2
    POV_RENDER_SHAPE_MEMBERS
};
SuperellipsoidShape make_superellipsoid(double e, double n);
// sor (sor.cpp): r^2 = A y^3 + B y^2 + C y + D on [y0[i], y0[i+1]] per segment; parts:
// segment index, then base cap, top cap.
struct SorShape {
    struct Seg { double A, B, C, D; };
    std::vector<Seg> segs;
    std::vector<double> y0;  // segment boundaries, increasing (segs.size() + 1)
    double ymin = 0.0, ymax = 1.0, rmax = 1.0, base_r2 = 0.0, cap_r2 = 0.0;
    bool open = false;
    POV_RENDER_SHAPE_MEMBERS
    double radius2(double y) const;
};
SorShape make_sor(const std::vector<Vec2>& points, bool open);
// isosurface (isosurface.cpp): f = program(p) - threshold, inside where f <= 0 within the
// container (box lo..hi, or sphere c, r). Spans: every sign change of f along the chord,
// found by POV-Ray's Lipschitz bisection with max_gradient; parts: 0 the function's surface,
// 1 the container's wall (not drawn when `open`).
struct IsosurfaceStats;  // the gradients seen, for POV-Ray's end-of-render max_gradient advice
struct IsosurfaceShape {
    std::shared_ptr<const fn::Program> f;
    double threshold = 0.0, accuracy = 0.001, max_gradient = 1.1;
    bool sphere = false, open = false;
    Vec3 lo{-1.0}, hi{1.0}, c{0.0};
    double r = 1.0;
    std::shared_ptr<IsosurfaceStats> stats;
    int max_trace = 1;               // roots of the lone query (POV-Ray's max_trace)
    bool all_intersections = false;  // the lone query finds up to 10
    bool lone = false;               // alone (not in CSG): POV-Ray's first-roots query
    POV_RENDER_SHAPE_MEMBERS
    double value(const Vec3& p) const;  // f(p) - threshold, NaN read as outside
    void first_hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double t1, double t2, Hits& out) const;
};
// height_field (height_field.cpp) in POV-Ray's grid units: x in [0, w-1], z in [0, h-1] (z = 0
// is the image's bottom row), heights 0..65535 (the map to the unit box is the leaf frame).
// Inside: below the surface max(height, water) over the footprint, unbounded below, as POV-Ray.
struct HeightFieldData {
    int w = 0, h = 0;                 // vertices per row / column
    std::vector<double> height;       // h rows of w
    double water = 0.0;               // the floor of the box: max(min height, water_level) - 0.001
    double top = 0.0;                 // max height + 0.001
    bool smooth = false;
    std::vector<Vec3> vertex_normals; // smooth: per vertex, in grid units (POV-Ray's 16-bit values)
    static constexpr int kBlock = 8;  // cells per block side of the culling grid
    int bw = 0, bh = 0;               // blocks per row / column
    std::vector<double> bmin, bmax;   // height range of each block's vertices
    double at(int x, int z) const { return height[std::size_t(z) * std::size_t(w) + std::size_t(x)]; }
};
struct HeightFieldShape {
    std::shared_ptr<const HeightFieldData> data;
    // the leaf's normal map (grid units -> world) and its inverse, set when the scene is
    // built: smooth normals are normalised in world space as POV-Ray does
    glm::dmat3 to_world{1.0}, from_world{1.0};
    POV_RENDER_SHAPE_MEMBERS
};
// `rows`: heights as POV-Ray computes them from the image, top image row first.
std::shared_ptr<const HeightFieldData> make_height_field(int w, int h, const std::vector<double>& rows, double water_level,
                                                         bool smooth);

// blob (blob.cpp): components with POV-Ray's field s (1 - q/r^2)^2 where q < r^2, q the squared
// distance in the component's own frame (sphere: to its centre; cylinder: to its axis, plus
// hemispheres at both ends). Inside: field > threshold (exactly; POV-Ray: > threshold - 1e-6).
struct BlobElement {
    enum Kind { Sphere, Cylinder, BaseCap, ApexCap } kind = Sphere;
    glm::dmat3 m{1.0};   // blob space -> element space (linear part)
    Vec3 m_t{0.0};       // ... translation
    double r2 = 1.0, len = 0.0;
    double c0 = 0.0, c1 = 0.0, c2 = 0.0;  // field = c0 q^2 + c1 q + c2 inside the element
    double field(const Vec3& p) const;
};
struct BlobShape {
    std::shared_ptr<const std::vector<BlobElement>> elements;
    double threshold = 1.0;
    AABB box;
    POV_RENDER_SHAPE_MEMBERS
    double field(const Vec3& p) const;
};

// prism (prism.cpp): closed outlines in the xz plane swept from height h1 to h2 (linear sweep),
// or scaled by y from the apex at the origin (conic sweep: the outline at y = 1); even-odd over
// all segments, as POV-Ray. Parts: 2 * segment (+1: flip the normal), caps -2/-4 (base/top)
// encoded as 2 * (nseg + 0/1).
struct PrismShape {
    std::vector<CurveSeg> segs;
    double h1 = 0.0, h2 = 1.0;
    bool conic = false, open = false;
    Vec2 lo{0.0}, hi{0.0};  // bounds of the outline
    POV_RENDER_SHAPE_MEMBERS
    bool in_outline(double x, double z) const;
};

// lathe (lathe.cpp): the curve (x(s), y(s)) revolved about y; inside by the even-odd rule on
// a horizontal ray to +radius, as POV-Ray. Parts: 2 * segment (+1: flip the normal).
struct LatheShape {
    std::vector<CurveSeg> segs;
    double ymin = 0.0, ymax = 1.0, rmax = 1.0;
    POV_RENDER_SHAPE_MEMBERS
};

// julia_fractal (julia.cpp): the points whose orbit under z -> f(z) + c (quaternion or
// hypercomplex algebra, w from the slice) stays within the escape radius for max_iteration
// steps. Crossings are found by POV-Ray's march (distance estimate, at least `step`, then
// bisection to 1e-8) over the whole chord of the bounding sphere; inside is the orbit test.
struct JuliaShape {
    Vec4 c{1.0, 0.0, 0.0, 0.0};
    bool hypercomplex = false;
    int func = 15;                 // JuliaFunc (scene/object.hpp)
    Vec2 exponent{0.0};
    int max_iteration = 20;
    double step = 0.05;
    Vec4 slice{0.0, 0.0, 0.0, 1.0};
    double slice_dist = 0.0;
    double exit_value = 4.0, radius2 = 4.0;
    // Not part of a CSG or clipped: POV-Ray's query, the first crossing from the ray's origin
    // only (so a ray leaving the surface never meets it again: no self-shadowing, as POV-Ray).
    bool lone = false;
    POV_RENDER_SHAPE_MEMBERS
    // The orbit of p: true when it stays bounded; `stack` gets the iterates (4 per step) and
    // `steps` the number of complete steps.
    bool iterate(const Vec3& p, double* stack, int& steps) const;
};

// parametric (parametric.cpp): POV-Ray's subdivision of the uv rectangle with max_gradient
// bounds; the nearest crossing only, a sheet (no inside). Parts encode the hit's uv.
struct ParametricData;
struct ParametricShape {
    std::shared_ptr<const ParametricData> data;
    POV_RENDER_SHAPE_MEMBERS
};

// sphere_sweep (sphere_sweep.cpp): the union of the spheres of centre c(u) and radius r(u),
// u in [0, 1], of each segment (polynomials of degree 1 or 3 in u). Crossings: the end spheres
// of each segment and the envelope (the spheres at the roots in u of the line's envelope
// polynomial, degree 2 or 10), each kept where the inside state changes (tested between
// them), so spans are exact. Parts: the segment index.
struct SweepSegment {
    Vec3 C[4] = {Vec3(0.0), Vec3(0.0), Vec3(0.0), Vec3(0.0)};  // c(u) = C[0] + C[1] u + C[2] u^2 + C[3] u^3
    double R[4] = {0.0, 0.0, 0.0, 0.0};
    int degree = 1;     // 1 or 3
    AABB box;           // holds every sphere of the segment
    Vec3 center(double u) const { return C[0] + u * (C[1] + u * (C[2] + u * C[3])); }
    double radius(double u) const { return R[0] + u * (R[1] + u * (R[2] + u * R[3])); }
    // G(u) = |p - c(u)|^2 - r(u)^2, its least value on [0, 1] and where
    double least(const Vec3& p, double& u_at) const;
};
struct SphereSweepShape {
    std::shared_ptr<const std::vector<SweepSegment>> segs;
    AABB box;
    POV_RENDER_SHAPE_MEMBERS
};
// kind: 0 linear, 1 uniform cubic B-spline, 2 Catmull-Rom (POV-Ray's cubic_spline).
SphereSweepShape make_sphere_sweep(int kind, const std::vector<Vec3>& centers, const std::vector<double>& radii);

// ovus (ovus.cpp): bottom sphere (origin, rb), top sphere (<0, rb, 0>, rt) and, for bottom_y < y
// < top_y, the inner part of the spindle torus (rho + h)^2 + (y - v)^2 < rc^2 (rho the distance
// to the y axis), as POV-Ray's inside test; crossings of the three surfaces kept where the
// inside state changes. Parts: 0 bottom sphere, 1 top sphere, 2 torus.
struct OvusShape {
    double rb = 1.0, rt = 0.5;
    double rc = 2.0, h = 0.0, v = 0.0, bottom_y = 0.0, top_y = 0.0;
    POV_RENDER_SHAPE_MEMBERS
    Vec2 uv(const Vec3& p) const;  // POV-Ray's uv_mapping coordinates
};
OvusShape make_ovus(double bottom, double top);

class MeshAccel;  // mesh.hpp
struct MeshShape {
    std::shared_ptr<const MeshAccel> mesh;
    POV_RENDER_SHAPE_MEMBERS
    Vec3 geometric_normal(const Vec3& p, int part) const;
};

using Shape = std::variant<SphereShape, BoxShape, PlaneShape, ConeShape, TorusShape, DiscShape,
                           TriangleShape, PolygonShape, MeshShape, QuadricShape, PolyShape,
                           SuperellipsoidShape, SorShape, GlyphShape, IsosurfaceShape, HeightFieldShape, BlobShape,
                           PrismShape, LatheShape, JuliaShape, ParametricShape, SphereSweepShape, OvusShape>;

template <class S>
concept RenderShape = requires(const S& s, const Leaf* leaf, const Vec3& v, double t, Hits& out, Vec2& uv, int part) {
    s.hits(leaf, v, v, t, t, out);
    { s.inside(v) } -> std::same_as<bool>;
    { s.normal(v, part, uv) } -> std::same_as<Vec3>;
    { s.bounds() } -> std::same_as<AABB>;
    { s.solid() } -> std::same_as<bool>;
};

// The dispatch over the variant (shapes.cpp): each calls the alternative's member.
// Appends this shape's spans/sheets for the whole line. Sheets may be restricted to
// [wlo, whi] (they never influence anything outside their own t).
void shape_hits(const Shape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi,
                Hits& out);
// POV-Ray's inside test (sphere strict, box/torus inclusive; thin surfaces: false).
bool shape_inside(const Shape& s, const Vec3& p);
// Object-space normal at p on `part`, pointing out of the primitive (not normalised).
// uv is filled where the shape has texture coordinates (meshes).
Vec3 shape_normal(const Shape& s, const Vec3& p, int part, Vec2& uv);
// The geometric (unsmoothed) normal; equals shape_normal except for smooth triangles/meshes.
Vec3 shape_geometric_normal(const Shape& s, const Vec3& p, int part);
// Object-space bounds (may be infinite).
AABB shape_bounds(const Shape& s);
// Whether the shape encloses a volume (else it only produces sheets).
bool shape_solid(const Shape& s);

// The roots behind sphere_hits / box_hits / plane_hits, inline so that the lone-primitive
// fast path of the ray queries gets bit-identical crossings without building span lists.
// Sphere: the ray is re-centred on its closest approach to the centre and the half chord
// comes from the geometric discriminant r^2 - |l|^2 (Ray Tracing Gems ch. 7), which keeps
// full precision for grazing rays and for spheres far from the ray origin.
inline bool sphere_roots(const SphereShape& s, const Vec3& o, const Vec3& d, double& t0, double& t1) {
    const double a = glm::dot(d, d);
    if (!(a > 0.0)) return false;
    const Vec3 f = o - s.c;
    double tc = -glm::dot(f, d) / a;
    Vec3 l = f + tc * d;
    // one refinement: f . d loses digits when the origin is far away compared to r
    tc -= glm::dot(l, d) / a;
    l = f + tc * d;
    const double disc = s.r * s.r - glm::dot(l, l);
    if (!(disc > 0.0)) return false;
    const double h = std::sqrt(disc / a);
    t0 = tc - h;
    t1 = tc + h;
    return true;
}

// Box: slabs, with zero direction components handled exactly (no 0 * inf).
// Faces: 2*axis for the low side, 2*axis+1 for the high side.
inline bool box_roots(const BoxShape& s, const Vec3& o, const Vec3& d, double& tn, double& tf, int& fn, int& ff) {
    tn = -kInf;
    tf = kInf;
    fn = -1;
    ff = -1;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0) {
            if (o[i] < s.lo[i] || o[i] > s.hi[i]) return false;
            continue;
        }
        double t1 = (s.lo[i] - o[i]) / d[i], t2 = (s.hi[i] - o[i]) / d[i];
        int f1 = 2 * i, f2 = 2 * i + 1;
        if (t1 > t2) {
            std::swap(t1, t2);
            std::swap(f1, f2);
        }
        if (t1 > tn) {
            tn = t1;
            fn = f1;
        }
        if (t2 < tf) {
            tf = t2;
            ff = f2;
        }
    }
    return fn >= 0 && tn < tf;  // fn < 0: zero direction
}

// Plane (half-space n.p < d): the one crossing t, and whether the ray leaves the inside
// there (dn > 0). False when the ray is parallel (no crossing).
inline bool plane_root(const PlaneShape& s, const Vec3& o, const Vec3& d, double& t, bool& leaving,
                       bool& inside_parallel) {
    const double side = glm::dot(s.n, o) - s.d;
    const double dn = glm::dot(s.n, d);
    inside_parallel = dn == 0.0 && side < 0.0;
    if (dn == 0.0) return false;
    t = -side / dn;
    leaving = dn > 0.0;
    return true;
}

// Per-shape kernels (one source file per family).
void sphere_hits(const SphereShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out);
void box_hits(const BoxShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out);
int box_face(const BoxShape& s, const Vec3& p);
void plane_hits(const PlaneShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out);
void cone_hits(const ConeShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi,
               Hits& out);
Vec3 cone_normal(const ConeShape& s, const Vec3& p, int part);
void torus_hits(const TorusShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out);
void disc_hits(const DiscShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi,
               Hits& out);
// Moller-Trumbore with inclusive edges; returns false on a miss. u, v barycentrics of p1, p2.
bool triangle_intersect(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& o, const Vec3& d,
                        double& t, double& u, double& v);
void triangle_hits(const TriangleShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo,
                   double whi, Hits& out);
Vec3 triangle_normal(const TriangleShape& s, const Vec3& p);
void quadric_hits(const QuadricShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out);
QuadricShape make_quadric(const Vec3& squares, const Vec3& mixed, const Vec3& linear, double constant);
void polygon_hits(const PolygonShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi,
                  Hits& out);

}  // namespace pov::trace
