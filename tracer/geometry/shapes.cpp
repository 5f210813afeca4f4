// Dispatch over the closed set of shapes, plus the quadric-free kernels (sphere, box, plane).
#include "tracer/geometry/shapes.hpp"

#include <cmath>

#include "tracer/geometry/mesh.hpp"

namespace pov::trace {

namespace {
template <class... F>
struct Overload : F... {
    using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;
}  // namespace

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

void shape_hits(const Shape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi,
                Hits& out) {
    std::visit(Overload{
                   [&](const SphereShape& x) { sphere_hits(x, leaf, o, d, out); },
                   [&](const BoxShape& x) { box_hits(x, leaf, o, d, out); },
                   [&](const PlaneShape& x) { plane_hits(x, leaf, o, d, out); },
                   [&](const ConeShape& x) { cone_hits(x, leaf, o, d, wlo, whi, out); },
                   [&](const TorusShape& x) { torus_hits(x, leaf, o, d, out); },
                   [&](const DiscShape& x) { disc_hits(x, leaf, o, d, wlo, whi, out); },
                   [&](const TriangleShape& x) { triangle_hits(x, leaf, o, d, wlo, whi, out); },
                   [&](const PolygonShape& x) { polygon_hits(x, leaf, o, d, wlo, whi, out); },
                   [&](const MeshShape& x) { x.mesh->hits(leaf, o, d, wlo, whi, out); },
                   [&](const QuadricShape& x) { quadric_hits(x, leaf, o, d, out); },
                   [&](const GlyphShape& x) { x.hits(leaf, o, d, wlo, whi, out); },
               },
               s);
}

bool shape_inside(const Shape& s, const Vec3& p) {
    return std::visit(Overload{
                          [&](const SphereShape& x) {
                              const Vec3 f = p - x.c;
                              return glm::dot(f, f) < x.r * x.r;
                          },
                          [&](const BoxShape& x) {
                              return p.x >= x.lo.x && p.x <= x.hi.x && p.y >= x.lo.y && p.y <= x.hi.y &&
                                     p.z >= x.lo.z && p.z <= x.hi.z;
                          },
                          [&](const PlaneShape& x) { return glm::dot(x.n, p) < x.d; },
                          [&](const ConeShape& x) {
                              if (x.open || p.z < 0.0 || p.z > 1.0) return false;
                              const double r = x.r0 + (x.r1 - x.r0) * p.z;
                              return p.x * p.x + p.y * p.y <= r * r;
                          },
                          [&](const TorusShape& x) {
                              const double q = std::sqrt(p.x * p.x + p.z * p.z) - x.R;
                              return q * q + p.y * p.y <= x.r * x.r;
                          },
                          [&](const DiscShape&) { return false; },
                          [&](const TriangleShape&) { return false; },
                          [&](const PolygonShape&) { return false; },
                          [&](const MeshShape& x) { return x.mesh->inside(p); },
                          [&](const QuadricShape& x) { return glm::dot(p, x.A * p) + glm::dot(x.b, p) + x.c < 0.0; },
                          [&](const GlyphShape& x) { return x.inside(p); },
                      },
                      s);
}

Vec3 shape_geometric_normal(const Shape& s, const Vec3& p, int part) {
    if (const auto* t = std::get_if<TriangleShape>(&s))
        return glm::cross(t->p[1] - t->p[0], t->p[2] - t->p[0]);
    if (const auto* m = std::get_if<MeshShape>(&s)) return m->mesh->geometric_normal(part);
    Vec2 uv;
    return shape_normal(s, p, part, uv);
}

Vec3 shape_normal(const Shape& s, const Vec3& p, int part, Vec2& uv) {
    return std::visit(Overload{
                          [&](const SphereShape& x) { return p - x.c; },
                          [&](const BoxShape& x) {
                              Vec3 n(0.0);
                              const int f = (part >= 0 && part < 6) ? part : box_face(x, p);
                              n[f / 2] = (f & 1) ? 1.0 : -1.0;
                              return n;
                          },
                          [&](const PlaneShape& x) { return x.n; },
                          [&](const ConeShape& x) { return cone_normal(x, p, part); },
                          [&](const TorusShape& x) {
                              const double rho = std::sqrt(p.x * p.x + p.z * p.z);
                              if (rho == 0.0) return Vec3(0.0, p.y, 0.0);
                              return p - Vec3(p.x, 0.0, p.z) * (x.R / rho);
                          },
                          [&](const DiscShape& x) { return x.n; },
                          [&](const TriangleShape& x) { return triangle_normal(x, p); },
                          [&](const PolygonShape& x) { return x.n; },
                          [&](const MeshShape& x) { return x.mesh->normal(part, p, uv); },
                          [&](const QuadricShape& x) { return 2.0 * (x.A * p) + x.b; },
                          [&](const GlyphShape& x) { return x.normal(p, part, uv); },
                      },
                      s);
}

AABB shape_bounds(const Shape& s) {
    return std::visit(Overload{
                          [&](const SphereShape& x) {
                              const double r = std::abs(x.r);
                              return AABB{x.c - Vec3(r), x.c + Vec3(r)};
                          },
                          [&](const BoxShape& x) { return AABB{x.lo, x.hi}; },
                          [&](const PlaneShape&) { return AABB::everything(); },
                          [&](const ConeShape& x) {
                              const double r = std::max(std::abs(x.r0), std::abs(x.r1));
                              return AABB{Vec3(-r, -r, 0.0), Vec3(r, r, 1.0)};
                          },
                          [&](const TorusShape& x) {
                              const double e = x.R + x.r;
                              return AABB{Vec3(-e, -x.r, -e), Vec3(e, x.r, e)};
                          },
                          [&](const DiscShape& x) {
                              const double r = std::sqrt(x.r2);
                              return AABB{x.c - Vec3(r), x.c + Vec3(r)};
                          },
                          [&](const TriangleShape& x) {
                              AABB b;
                              for (const Vec3& q : x.p) b.extend(q);
                              return b;
                          },
                          [&](const PolygonShape& x) {
                              // stored projected; the plane is bounded by the outline's 2D box
                              AABB b;
                              for (std::size_t i = 0; i < x.a.size(); ++i) {
                                  for (const Vec2& q : {x.a[i], x.b[i]}) {
                                      Vec3 w(0.0);
                                      w[x.ax] = q.x;
                                      w[x.ay] = q.y;
                                      const int az = 3 - x.ax - x.ay;
                                      w[az] = (x.d - x.n[x.ax] * q.x - x.n[x.ay] * q.y) / x.n[az];
                                      b.extend(w);
                                  }
                              }
                              return b;
                          },
                          [&](const MeshShape& x) { return x.mesh->bounds(); },
                          [&](const QuadricShape& x) { return x.box; },
                          [&](const GlyphShape& x) { return x.bounds(); },
                      },
                      s);
}

bool shape_solid(const Shape& s) {
    return std::visit(Overload{
                          [](const SphereShape&) { return true; },
                          [](const BoxShape&) { return true; },
                          [](const PlaneShape&) { return true; },
                          [](const ConeShape& x) { return !x.open; },
                          [](const TorusShape&) { return true; },
                          [](const DiscShape&) { return false; },
                          [](const TriangleShape&) { return false; },
                          [](const PolygonShape&) { return false; },
                          [](const MeshShape& x) { return x.mesh->solid(); },
                          [](const QuadricShape&) { return true; },
                          [](const GlyphShape&) { return true; },
                      },
                      s);
}

}  // namespace pov::trace
