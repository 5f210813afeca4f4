// Infinitely thin primitives: disc, triangle, smooth triangle, polygon. They bound no
// volume, so they only produce sheets (POV-Ray: their inside test is false).
#include <cmath>

#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

void disc_hits(const DiscShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi,
               Hits& out) {
    const double dn = glm::dot(s.n, d);
    if (dn == 0.0) return;
    const double t = glm::dot(s.n, s.c - o) / dn;
    if (!(t >= wlo && t <= whi)) return;
    const Vec3 q = o + t * d - s.c;
    const double r2 = glm::dot(q, q);
    if (r2 <= s.r2 && r2 >= s.h2) out.sheets.push_back(Sheet{t, Boundary{leaf, 0, false}});
}

// Moller & Trumbore 1997; edges inclusive so rays through a shared mesh edge hit at least
// one of the two triangles.
bool triangle_intersect(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& o, const Vec3& d,
                        double& t, double& u, double& v) {
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const Vec3 pv = glm::cross(d, e2);
    const double det = glm::dot(e1, pv);
    if (det == 0.0 || !std::isfinite(det)) return false;
    const double inv = 1.0 / det;
    const Vec3 tv = o - p0;
    u = glm::dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) return false;
    const Vec3 qv = glm::cross(tv, e1);
    v = glm::dot(d, qv) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    t = glm::dot(e2, qv) * inv;
    return true;
}

void triangle_hits(const TriangleShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo,
                   double whi, Hits& out) {
    double t, u, v;
    if (triangle_intersect(s.p[0], s.p[1], s.p[2], o, d, t, u, v) && t >= wlo && t <= whi)
        out.sheets.push_back(Sheet{t, Boundary{leaf, 0, false}});
}

// Barycentric coordinates of a point (assumed in the triangle's plane).
static Vec3 barycentric(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
    const Vec3 n = glm::cross(b - a, c - a);
    const double nn = glm::dot(n, n);
    if (nn == 0.0) return Vec3(1.0, 0.0, 0.0);
    const double wb = glm::dot(glm::cross(p - a, c - a), n) / nn;
    const double wc = glm::dot(glm::cross(b - a, p - a), n) / nn;
    return Vec3(1.0 - wb - wc, wb, wc);
}

Vec3 triangle_normal(const TriangleShape& s, const Vec3& p) {
    const Vec3 g = glm::cross(s.p[1] - s.p[0], s.p[2] - s.p[0]);
    if (!s.smooth) return g;
    const Vec3 w = barycentric(s.p[0], s.p[1], s.p[2], p);
    Vec3 n = w.x * s.n[0] + w.y * s.n[1] + w.z * s.n[2];
    if (glm::dot(n, n) == 0.0) return g;
    return n;
}

// Even-odd rule over all edges of all outlines, in the plane's dominant 2D projection.
void polygon_hits(const PolygonShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi,
                  Hits& out) {
    const double dn = glm::dot(s.n, d);
    if (dn == 0.0) return;
    const double t = (s.d - glm::dot(s.n, o)) / dn;
    if (!(t >= wlo && t <= whi)) return;
    const Vec3 q = o + t * d;
    const double x = q[s.ax], y = q[s.ay];
    bool in = false;
    for (std::size_t i = 0; i < s.a.size(); ++i) {
        const Vec2& a = s.a[i];
        const Vec2& b = s.b[i];
        if ((a.y > y) != (b.y > y)) {
            const double xc = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (x < xc) in = !in;
        }
    }
    if (in) out.sheets.push_back(Sheet{t, Boundary{leaf, 0, false}});
}

}  // namespace pov::trace
