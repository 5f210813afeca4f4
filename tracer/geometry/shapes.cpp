// Dispatch over the closed set of shapes, the members of the simple shapes, and the kernels
// of sphere, box and plane.
#include "tracer/geometry/shapes.hpp"

#include <cmath>

#include "tracer/geometry/mesh.hpp"

namespace pov::trace {

void sphere_hits(const SphereShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out) {
    double t0, t1;
    if (sphere_roots(s, o, d, t0, t1))
        out.spans.push_back(Span{t0, t1, Boundary{leaf, 0, false}, Boundary{leaf, 0, false}});
}

void box_hits(const BoxShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out) {
    double tn, tf;
    int fn, ff;
    if (box_roots(s, o, d, tn, tf, fn, ff))
        out.spans.push_back(Span{tn, tf, Boundary{leaf, fn, false}, Boundary{leaf, ff, false}});
}

// The face a point lies on (nearest face plane), for normals recomputed from the point.
int box_face(const BoxShape& s, const Vec3& p) {
    int best = 0;
    double bd = kInf;
    for (int i = 0; i < 3; ++i) {
        const double dl = std::abs(p[i] - s.lo[i]), dh = std::abs(p[i] - s.hi[i]);
        if (dl < bd) {
            bd = dl;
            best = 2 * i;
        }
        if (dh < bd) {
            bd = dh;
            best = 2 * i + 1;
        }
    }
    return best;
}

void plane_hits(const PlaneShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out) {
    double t;
    bool leaving, inside_parallel;
    const Boundary b{leaf, 0, false};
    if (!plane_root(s, o, d, t, leaving, inside_parallel)) {
        if (inside_parallel) out.spans.push_back(Span{-kInf, kInf, Boundary{}, Boundary{}});
        return;
    }
    if (leaving) out.spans.push_back(Span{-kInf, t, Boundary{}, b});
    else out.spans.push_back(Span{t, kInf, b, Boundary{}});
}

// ---- members of the shapes whose kernels live elsewhere or are one-liners ----------------

void SphereShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    sphere_hits(*this, leaf, o, d, out);
}
bool SphereShape::inside(const Vec3& p) const {
    const Vec3 f = p - c;
    return glm::dot(f, f) < r * r;
}
Vec3 SphereShape::normal(const Vec3& p, int, Vec2&) const { return p - c; }
AABB SphereShape::bounds() const {
    const double a = std::abs(r);
    return AABB{c - Vec3(a), c + Vec3(a)};
}
bool SphereShape::solid() const { return true; }

void BoxShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    box_hits(*this, leaf, o, d, out);
}
bool BoxShape::inside(const Vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}
Vec3 BoxShape::normal(const Vec3& p, int part, Vec2&) const {
    Vec3 n(0.0);
    const int f = (part >= 0 && part < 6) ? part : box_face(*this, p);
    n[f / 2] = (f & 1) ? 1.0 : -1.0;
    return n;
}
AABB BoxShape::bounds() const { return AABB{lo, hi}; }
bool BoxShape::solid() const { return true; }

void PlaneShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& dir, double, double, Hits& out) const {
    plane_hits(*this, leaf, o, dir, out);
}
bool PlaneShape::inside(const Vec3& p) const { return glm::dot(n, p) < d; }
Vec3 PlaneShape::normal(const Vec3&, int, Vec2&) const { return n; }
AABB PlaneShape::bounds() const { return AABB::everything(); }
bool PlaneShape::solid() const { return true; }

void ConeShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    cone_hits(*this, leaf, o, d, wlo, whi, out);
}
bool ConeShape::inside(const Vec3& p) const {
    if (open || p.z < 0.0 || p.z > 1.0) return false;
    const double r = r0 + (r1 - r0) * p.z;
    return p.x * p.x + p.y * p.y <= r * r;
}
Vec3 ConeShape::normal(const Vec3& p, int part, Vec2&) const { return cone_normal(*this, p, part); }
AABB ConeShape::bounds() const {
    const double r = std::max(std::abs(r0), std::abs(r1));
    return AABB{Vec3(-r, -r, 0.0), Vec3(r, r, 1.0)};
}
bool ConeShape::solid() const { return !open; }

void TorusShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    torus_hits(*this, leaf, o, d, out);
}
bool TorusShape::inside(const Vec3& p) const {
    const double q = std::sqrt(p.x * p.x + p.z * p.z) - R;
    return q * q + p.y * p.y <= r * r;
}
Vec3 TorusShape::normal(const Vec3& p, int, Vec2&) const {
    const double rho = std::sqrt(p.x * p.x + p.z * p.z);
    if (rho == 0.0) return Vec3(0.0, p.y, 0.0);
    return p - Vec3(p.x, 0.0, p.z) * (R / rho);
}
AABB TorusShape::bounds() const {
    const double e = R + r;
    return AABB{Vec3(-e, -r, -e), Vec3(e, r, e)};
}
bool TorusShape::solid() const { return true; }

void DiscShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    disc_hits(*this, leaf, o, d, wlo, whi, out);
}
bool DiscShape::inside(const Vec3&) const { return false; }
Vec3 DiscShape::normal(const Vec3&, int, Vec2&) const { return n; }
AABB DiscShape::bounds() const {
    const double r = std::sqrt(r2);
    return AABB{c - Vec3(r), c + Vec3(r)};
}
bool DiscShape::solid() const { return false; }

void TriangleShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    triangle_hits(*this, leaf, o, d, wlo, whi, out);
}
bool TriangleShape::inside(const Vec3&) const { return false; }
Vec3 TriangleShape::normal(const Vec3& q, int, Vec2&) const { return triangle_normal(*this, q); }
Vec3 TriangleShape::geometric_normal(const Vec3&, int) const { return glm::cross(p[1] - p[0], p[2] - p[0]); }
AABB TriangleShape::bounds() const {
    AABB b;
    for (const Vec3& q : p) b.extend(q);
    return b;
}
bool TriangleShape::solid() const { return false; }

void PolygonShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& dir, double wlo, double whi, Hits& out) const {
    polygon_hits(*this, leaf, o, dir, wlo, whi, out);
}
bool PolygonShape::inside(const Vec3&) const { return false; }
Vec3 PolygonShape::normal(const Vec3&, int, Vec2&) const { return n; }
AABB PolygonShape::bounds() const {
    // stored projected; the plane is bounded by the outline's 2D box
    AABB bb;
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (const Vec2& q : {a[i], b[i]}) {
            Vec3 w(0.0);
            w[ax] = q.x;
            w[ay] = q.y;
            const int az = 3 - ax - ay;
            w[az] = (d - n[ax] * q.x - n[ay] * q.y) / n[az];
            bb.extend(w);
        }
    }
    return bb;
}
bool PolygonShape::solid() const { return false; }

void QuadricShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    quadric_hits(*this, leaf, o, d, out);
}
bool QuadricShape::inside(const Vec3& p) const { return glm::dot(p, A * p) + glm::dot(b, p) + c < 0.0; }
Vec3 QuadricShape::normal(const Vec3& p, int, Vec2&) const { return 2.0 * (A * p) + b; }
AABB QuadricShape::bounds() const { return box; }
bool QuadricShape::solid() const { return true; }

void MeshShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    mesh->hits(leaf, o, d, wlo, whi, out);
}
bool MeshShape::inside(const Vec3& p) const { return mesh->inside(p); }
Vec3 MeshShape::normal(const Vec3& p, int part, Vec2& uv) const { return mesh->normal(part, p, uv); }
Vec3 MeshShape::geometric_normal(const Vec3&, int part) const { return mesh->geometric_normal(part); }
AABB MeshShape::bounds() const { return mesh->bounds(); }
bool MeshShape::solid() const { return mesh->solid(); }

// ---- dispatch ----------------------------------------------------------------------------

namespace {
template <class V>
struct AllRenderShapes;
template <class... S>
struct AllRenderShapes<std::variant<S...>> {
    static constexpr bool value = (RenderShape<S> && ...);
};
static_assert(AllRenderShapes<Shape>::value, "every alternative of Shape needs the RenderShape members");
}  // namespace

void shape_hits(const Shape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi,
                Hits& out) {
    std::visit([&](const auto& x) { x.hits(leaf, o, d, wlo, whi, out); }, s);
}

bool shape_inside(const Shape& s, const Vec3& p) {
    return std::visit([&](const auto& x) { return x.inside(p); }, s);
}

Vec3 shape_normal(const Shape& s, const Vec3& p, int part, Vec2& uv) {
    return std::visit([&](const auto& x) { return x.normal(p, part, uv); }, s);
}

Vec3 shape_geometric_normal(const Shape& s, const Vec3& p, int part) {
    return std::visit(
        [&](const auto& x) {
            if constexpr (requires { x.geometric_normal(p, part); }) {
                return x.geometric_normal(p, part);
            } else {
                Vec2 uv;
                return x.normal(p, part, uv);
            }
        },
        s);
}

AABB shape_bounds(const Shape& s) {
    return std::visit([](const auto& x) { return x.bounds(); }, s);
}

bool shape_solid(const Shape& s) {
    return std::visit([](const auto& x) { return x.solid(); }, s);
}

}  // namespace pov::trace
