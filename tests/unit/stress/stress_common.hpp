#pragma once
#include <algorithm>
// Shared pieces of the numerical stress suite (tests/unit/stress) and of the figures tool
// (tests/stress/report.cpp): random numbers, placements, the closed test solids with an
// independent ground-truth inside predicate in long double, and small helpers.
//
// Ground truth never uses the code under test: object coordinates of a world point are
// recomputed in long double from the scene's forward matrix (inverted here by cofactors),
// and each solid's inside test is its defining inequality evaluated in long double.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "scene/scene.hpp"
#include "tracer/geometry/render_scene.hpp"

namespace stress {

using pov::Vec3;
using LD = long double;
struct V3L {
    LD x = 0, y = 0, z = 0;
};
inline V3L to_l(const Vec3& v) { return {LD(v.x), LD(v.y), LD(v.z)}; }
inline LD dotl(const V3L& a, const V3L& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// ---------------------------------------------------------------- random numbers
struct Rng {
    std::mt19937_64 g;
    explicit Rng(uint64_t seed) : g(seed) {}
    double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(g); }
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
    double log_uniform(double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); }
    Vec3 unit() {  // uniform on the sphere
        for (;;) {
            const Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            const double l2 = glm::dot(v, v);
            if (l2 > 1e-6 && l2 <= 1.0) return v / std::sqrt(l2);
        }
    }
    Vec3 in_cube(double h) { return Vec3(uniform(-h, h), uniform(-h, h), uniform(-h, h)); }
};

// ---------------------------------------------------------------- placements
// World placement of an object-space solid: uniform scale s, a rotation, then a translation
// by `offset` (the solid's centre sits |offset| from the origin).
struct Placement {
    double scale = 1.0;
    Vec3 axis{0.0, 0.0, 1.0};
    double degrees = 0.0;
    Vec3 offset{0.0};
    pov::Transform transform() const {
        return pov::Transform::scale(Vec3(scale))
            .then(pov::Transform::axis_rotate(axis, degrees))
            .then(pov::Transform::translate(offset));
    }
};

inline Placement random_placement(Rng& rng, double distance, double scale) {
    Placement p;
    p.scale = scale;
    p.axis = rng.unit();
    p.degrees = rng.uniform(0.0, 360.0);
    p.offset = distance * rng.unit();
    return p;
}

// world -> object in long double, from the forward matrix the scene holds.
struct InverseL {
    LD m[3][3];  // inverse linear part, row-major: obj_i = sum_j m[i][j] (w_j - t_j)
    LD t[3];
    explicit InverseL(const pov::Transform& tr) {
        LD a[3][3];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) a[r][c] = LD(tr.m[c][r]);  // glm is column-major: m[col][row]
        for (int i = 0; i < 3; ++i) t[i] = LD(tr.m[3][i]);
        const LD det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
                m[r][c] = (a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1]) / det;
            }
    }
    V3L point(const Vec3& w) const {
        const LD d[3] = {LD(w.x) - t[0], LD(w.y) - t[1], LD(w.z) - t[2]};
        V3L o;
        o.x = m[0][0] * d[0] + m[0][1] * d[1] + m[0][2] * d[2];
        o.y = m[1][0] * d[0] + m[1][1] * d[1] + m[1][2] * d[2];
        o.z = m[2][0] * d[0] + m[2][1] * d[1] + m[2][2] * d[2];
        return o;
    }
};

// ---------------------------------------------------------------- test solids
// Object space, centred at the origin, size about 1. `inside(p, m)`: p lies inside the solid
// shrunk by m (m < 0: grown), in long double.
struct SolidCase {
    std::string name;
    std::function<pov::Object()> make;
    std::function<bool(const V3L&, LD)> inside;
    double half = 1.0;  // object-space bounding cube half size (for sampling)
    bool convex = true;
    // When set, the placement is baked into the object's own coordinates (a mesh whose
    // vertices are far from the origin, as in Embree's watertightness test) and the object
    // gets no transform.
    bool bake = false;
};

inline pov::Object obj(pov::Geometry g) {
    pov::Object o;
    o.geometry = std::move(g);
    return o;
}
inline pov::Object csg(pov::CsgOp op, std::vector<pov::Object> ch) {
    pov::Csg c;
    c.op = op;
    c.children = std::move(ch);
    return obj(std::move(c));
}
inline pov::Object cylinder(Vec3 a, Vec3 b, double r) { return obj(pov::Cylinder{a, b, r, false}); }
inline pov::Object box(Vec3 a, Vec3 b) { return obj(pov::Box{a, b}); }

// A UV-tessellated unit sphere (vertices on the sphere, outward winding): a convex polyhedron.
struct UvSphere {
    std::shared_ptr<pov::MeshData> mesh;
    std::vector<std::array<LD, 4>> planes;  // n.p <= d inside (n, d in long double)
};
inline const UvSphere& uv_sphere() {
    static const UvSphere s = [] {
        UvSphere u;
        auto m = std::make_shared<pov::MeshData>();
        const int nu = 48, nv = 24;
        const double pi = 3.14159265358979323846;
        m->vertices.push_back(Vec3(0, -1, 0));
        for (int j = 1; j < nv; ++j) {
            const double th = pi * j / nv - pi / 2;
            for (int i = 0; i < nu; ++i) {
                const double ph = 2 * pi * i / nu;
                m->vertices.push_back(Vec3(std::cos(th) * std::cos(ph), std::sin(th), std::cos(th) * std::sin(ph)));
            }
        }
        m->vertices.push_back(Vec3(0, 1, 0));
        const int top = int(m->vertices.size()) - 1;
        auto ring = [&](int j, int i) { return 1 + (j - 1) * nu + (i % nu); };
        auto face = [&](int a, int b, int c) {
            pov::MeshData::Face f;
            f.v[0] = a, f.v[1] = b, f.v[2] = c;
            m->faces.push_back(f);
        };
        for (int i = 0; i < nu; ++i) {
            face(0, ring(1, i), ring(1, i + 1));
            face(top, ring(nv - 1, i + 1), ring(nv - 1, i));
            for (int j = 1; j + 1 < nv; ++j) {
                face(ring(j, i), ring(j + 1, i), ring(j + 1, i + 1));
                face(ring(j, i), ring(j + 1, i + 1), ring(j, i + 1));
            }
        }
        m->has_inside_vector = true;
        m->inside_vector = Vec3(0.123, 0.987, 0.456);
        // outward plane of every face, in long double (sign fixed by the centre being inside)
        for (const auto& f : m->faces) {
            const V3L a = to_l(m->vertices[std::size_t(f.v[0])]), b = to_l(m->vertices[std::size_t(f.v[1])]),
                      c = to_l(m->vertices[std::size_t(f.v[2])]);
            const V3L e1{b.x - a.x, b.y - a.y, b.z - a.z}, e2{c.x - a.x, c.y - a.y, c.z - a.z};
            V3L n{e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
            const LD len = std::sqrt(dotl(n, n));
            n = {n.x / len, n.y / len, n.z / len};
            LD d = dotl(n, a);
            if (d < 0) n = {-n.x, -n.y, -n.z}, d = -d;
            u.planes.push_back({n.x, n.y, n.z, d});
        }
        u.mesh = m;
        return u;
    }();
    return s;
}

inline std::vector<SolidCase> closed_solids() {
    using pov::CsgOp;
    std::vector<SolidCase> v;
    auto sq = [](LD a) { return a * a; };
    v.push_back({"sphere", [] { return obj(pov::Sphere{Vec3(0), 1.0}); },
                 [=](const V3L& p, LD m) { return m < 1 && dotl(p, p) < sq(1 - m); }});
    v.push_back({"box", [] { return box(Vec3(-1), Vec3(1)); },
                 [](const V3L& p, LD m) {
                     return std::abs(p.x) < 1 - m && std::abs(p.y) < 1 - m && std::abs(p.z) < 1 - m;
                 }});
    v.push_back({"torus", [] { return obj(pov::Torus{0.8, 0.3, false}); },
                 [=](const V3L& p, LD m) {
                     const LD q = std::sqrt(p.x * p.x + p.z * p.z) - 0.8L;
                     return m < 0.3L && q * q + p.y * p.y < sq(0.3L - m);
                 }, 1.0, false});
    // a text glyph: the lens between the quadratic curves y = +-(1 - x^2) / 2, extruded over
    // z in [0, 2] (the placement replaces the object's transform; curve slopes are at most 1, so a vertical gap g is a distance >= g / sqrt 2)
    v.push_back({"glyph_lens",
                 [] {
                     auto g = std::make_shared<pov::font::GlyphOutline>();
                     g->segments.push_back({pov::Vec2(-1, 0), pov::Vec2(0, 1), pov::Vec2(1, 0), true});
                     g->segments.push_back({pov::Vec2(1, 0), pov::Vec2(0, -1), pov::Vec2(-1, 0), true});
                     g->contours = 1;
                     return obj(pov::Glyph{g, 2.0});
                 },
                 [](const V3L& p, LD m) {
                     return p.z > m && p.z < 2 - m && (1 - p.x * p.x) / 2 - std::abs(p.y) > m * std::sqrt(2.0L);
                 }});
    // blob of one sphere component (r 1.5, strength 1, threshold 0.25): the ball of radius
    // 1.5 sqrt(1 - sqrt(0.25)) (docs/shapes.md); its spans come from a quartic
    v.push_back({"blob_sphere",
                 [] {
                     pov::Blob b;
                     pov::BlobComponent c;
                     c.radius = 1.5;
                     b.components.push_back(c);
                     b.threshold = 0.25;
                     return obj(b);
                 },
                 [=](const V3L& p, LD m) {
                     const LD d = 1.5L * std::sqrt(0.5L);
                     return m < d && dotl(p, p) < sq(d - m);
                 }, 1.1});
    // prism (linear spline, two segments joined at every corner) and lathe (a linear profile of
    // a cylinder): the box and the cylinder again, through the crossings-and-inside method
    v.push_back({"prism_square",
                 [] {
                     pov::Prism pr;
                     pr.h1 = -1;
                     pr.h2 = 1;
                     pr.points = {{-1, -1}, {0, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
                     return obj(pr);
                 },
                 [](const V3L& p, LD m) {
                     return std::abs(p.x) < 1 - m && std::abs(p.y) < 1 - m && std::abs(p.z) < 1 - m;
                 }});
    v.push_back({"lathe_cylinder",
                 [] {
                     pov::Lathe l;
                     l.points = {{0, -1}, {1, -1}, {1, 1}, {0, 1}};
                     return obj(l);
                 },
                 [=](const V3L& p, LD m) { return std::abs(p.y) < 1 - m && m < 1 && p.x * p.x + p.z * p.z < sq(1 - m); }});
    // sphere_sweep: a linear sweep of two equal spheres, the capsule around x in [-1, 1] of
    // radius 0.8 (docs/shapes.md: end spheres and the degree-2 envelope, classified by its
    // inside test)
    v.push_back({"sphere_sweep_capsule",
                 [] {
                     pov::SphereSweep s;
                     s.centers = {Vec3(-1, 0, 0), Vec3(1, 0, 0)};
                     s.radii = {0.8, 0.8};
                     return obj(s);
                 },
                 [=](const V3L& p, LD m) {
                     const LD x = std::max(-1.0L, std::min(1.0L, p.x));
                     return m < 0.8L && (p.x - x) * (p.x - x) + p.y * p.y + p.z * p.z < sq(0.8L - m);
                 }, 1.8});
    v.push_back({"cylinder", [] { return cylinder(Vec3(0, -1, 0), Vec3(0, 1, 0), 1.0); },
                 [=](const V3L& p, LD m) { return std::abs(p.y) < 1 - m && m < 1 && p.x * p.x + p.z * p.z < sq(1 - m); }});
    // cone: radius 1 at y = -1 to 0.2 at y = 1 (slope 0.4: distance to the side ~ radial gap / 1.08)
    v.push_back({"cone",
                 [] {
                     return obj(pov::Cone{Vec3(0, -1, 0), 1.0, Vec3(0, 1, 0), 0.2, false});
                 },
                 [=](const V3L& p, LD m) {
                     const LD r = 0.6L - 0.4L * p.y;
                     return std::abs(p.y) < 1 - m && r - 1.1L * m > 0 && p.x * p.x + p.z * p.z < sq(r - 1.1L * m);
                 }});
    v.push_back({"mesh_sphere", [] { return obj(pov::Mesh{uv_sphere().mesh}); },
                 [](const V3L& p, LD m) {
                     // every vertex is on the unit sphere; every face plane is >= 0.99 from the centre
                     const LD r2 = dotl(p, p);
                     if (m >= 0 && (m >= 1 || r2 >= (1 - m) * (1 - m))) return false;
                     if (m < 0.99L && r2 < (0.99L - m) * (0.99L - m)) return true;
                     for (const auto& pl : uv_sphere().planes)
                         if (!(pl[0] * p.x + pl[1] * p.y + pl[2] * p.z < pl[3] - m)) return false;
                     return true;
                 }});
    v.push_back({"sphere_minus_cylinder",
                 [] {
                     return csg(CsgOp::Difference, {obj(pov::Sphere{Vec3(0), 1.0}),
                                                    cylinder(Vec3(-2, 0, 0), Vec3(2, 0, 0), 0.4)});
                 },
                 [=](const V3L& p, LD m) {
                     return m < 1 && dotl(p, p) < sq(1 - m) && p.y * p.y + p.z * p.z > sq(0.4L + m);
                 }, 1.0, false});
    // three boxes that share faces, merged: together the box [-1,1] x [-1,1] x [-1,1]
    v.push_back({"boxes_sharing_faces",
                 [] {
                     return csg(CsgOp::Merge, {box(Vec3(-1, -1, -1), Vec3(0, 1, 1)), box(Vec3(0, -1, -1), Vec3(1, 0, 1)),
                                               box(Vec3(0, 0, -1), Vec3(1, 1, 1))});
                 },
                 [](const V3L& p, LD m) {
                     return std::abs(p.x) < 1 - m && std::abs(p.y) < 1 - m && std::abs(p.z) < 1 - m;
                 }});
    v.push_back({"three_cylinders",
                 [] {
                     return csg(CsgOp::Intersection, {cylinder(Vec3(-2, 0, 0), Vec3(2, 0, 0), 1.0),
                                                      cylinder(Vec3(0, -2, 0), Vec3(0, 2, 0), 1.0),
                                                      cylinder(Vec3(0, 0, -2), Vec3(0, 0, 2), 1.0)});
                 },
                 [=](const V3L& p, LD m) {
                     const LD r = sq(1 - m);
                     return m < 1 && p.y * p.y + p.z * p.z < r && p.x * p.x + p.z * p.z < r && p.x * p.x + p.y * p.y < r;
                 }});
    // the same truth as mesh_sphere, found by name (a solid inserted before it must not shift it)
    const auto mesh_inside =
        std::find_if(v.begin(), v.end(), [](const SolidCase& c) { return c.name == "mesh_sphere"; })->inside;
    v.push_back({"mesh_sphere_baked", [] { return obj(pov::Mesh{uv_sphere().mesh}); }, mesh_inside, 1.0, true, true});
    return v;
}

// The mesh sphere with its vertices moved by `t` (the baked variant).
inline pov::Object baked_mesh(const pov::Transform& t) {
    auto m = std::make_shared<pov::MeshData>(*uv_sphere().mesh);
    for (Vec3& p : m->vertices) p = t.point(p);
    m->inside_vector = t.vector(m->inside_vector);
    return obj(pov::Mesh{m});
}

// The solids of item 1 at the offsets and scales.
inline const std::vector<double>& kOffsets() {
    static const std::vector<double> v{1.0, 1e3, 1e6};
    return v;
}
inline const std::vector<double>& kScales() {
    static const std::vector<double> v{1e-3, 1.0, 1e3};
    return v;
}

// Runs f(thread_index, begin, end) over [0, n) on `threads` threads.
inline void parallel_for(std::size_t n, int threads, const std::function<void(int, std::size_t, std::size_t)>& f) {
    if (threads <= 1) {
        f(0, 0, n);
        return;
    }
    std::vector<std::thread> ts;
    for (int k = 0; k < threads; ++k)
        ts.emplace_back([&, k] { f(k, n * std::size_t(k) / std::size_t(threads), n * std::size_t(k + 1) / std::size_t(threads)); });
    for (auto& t : ts) t.join();
}

inline pov::Scene one_object_scene(pov::Object o) {
    pov::Scene sc;
    sc.objects.push_back(std::move(o));
    return sc;
}

}  // namespace stress
