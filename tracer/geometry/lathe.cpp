// lathe: the curve (x(s), y(s)) of linear, quadratic, cubic (Catmull-Rom) or Bezier segments
// revolved about the y axis (docs/shapes.md). Along a line with d.y != 0, t = (y(s) - p.y) / d.y,
// and the line is on the surface where d.y^2 x(s)^2 = |p_xz d.y + (y(s) - p.y) d_xz|^2: a
// polynomial of twice the segment's degree in s, whose sign changes on [0, 1] (with the end
// values from the control points) are the crossings. A line (nearly) parallel to the xz plane
// meets y(s) = p.y instead, each at a circle of radius x(s). The crossings are sorted and the
// gaps classified by POV-Ray's even-odd inside test; each normal is oriented outwards there.
#include <algorithm>
#include <cmath>
#include <vector>

#include "tracer/geometry/bounding_cylinder.hpp"
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

namespace {
thread_local std::vector<Crossing> tl_lathe_crossings;

// a[0..3] * b[0..3] -> r[0..6]
void mul3(const double* a, const double* b, double* r) {
    for (int i = 0; i < 7; ++i) r[i] = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r[i + j] += a[i] * b[j];
}

Vec3 lathe_raw_normal(const LatheShape& s, const Vec3& p, int base) {
    const int k = std::clamp(base / 2, 0, int(s.segs.size()) - 1);
    const CurveSeg& c = s.segs[std::size_t(k)];
    const double rho = std::sqrt(p.x * p.x + p.z * p.z);
    const Vec2 t = c.tangent(nearest_parameter(c, Vec2(rho, p.y)));
    if (!(rho > 0.0)) return Vec3(0.0, -t.x, 0.0);
    return Vec3(t.y * p.x / rho, -t.x, t.y * p.z / rho);
}
}  // namespace

bool LatheShape::inside(const Vec3& p) const {
    if (!(p.y >= ymin && p.y <= ymax)) return false;
    const double r = std::sqrt(p.x * p.x + p.z * p.z);
    if (r > rmax) return false;
    bool in = false;
    for (const CurveSeg& c : segs) {
        if (p.y < c.lo.y || p.y > c.hi.y || c.hi.x < r) continue;  // no crossing beyond r there
        const double g[4] = {c.D.y - p.y, c.C.y, c.B.y, c.A.y};
        sign_changes_01(g, c.degree, c.p0.y - p.y, c.p1.y - p.y, [&](double s) {
            if (c.point(s).x >= r) in = !in;
        });
    }
    return in;
}

Vec3 LatheShape::normal(const Vec3& p, int part, Vec2&) const {
    const Vec3 n = lathe_raw_normal(*this, p, part & ~1);
    return (part & 1) ? -n : n;
}

void LatheShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    double lo, hi;
    if (!upright_cylinder_chord(o, d, ymin, ymax, rmax, lo, hi)) return;
    const double a2 = d.x * d.x + d.z * d.z;
    const double tc = 0.5 * (lo + hi);
    const Vec3 p = o + tc * d;
    std::vector<Crossing>& xs = tl_lathe_crossings;
    xs.clear();
    const int ns = int(segs.size());
    const double dl = glm::length(d);
    // the ends of the bounding cylinder, invisible: an open profile bounds its inside there
    // only by the height range, which is no surface (POV-Ray shows no cap)
    xs.push_back({lo - tc, -1});
    xs.push_back({hi - tc, -1});
    if (std::abs(d.y) > 1e-7 * dl) {
        const double u = p.x * d.y - p.y * d.x, v = p.z * d.y - p.y * d.z;
        const double ka = a2, kb = 2.0 * (u * d.x + v * d.z), kc = u * u + v * v, ky = d.y * d.y;
        for (int i = 0; i < ns; ++i) {
            const CurveSeg& c = segs[std::size_t(i)];
            const double X[4] = {c.D.x, c.C.x, c.B.x, c.A.x}, Y[4] = {c.D.y, c.C.y, c.B.y, c.A.y};
            double YY[7], XX[7], g[7];
            mul3(Y, Y, YY);
            mul3(X, X, XX);
            for (int k = 0; k < 7; ++k) g[k] = ka * YY[k] - ky * XX[k] + (k < 4 ? kb * Y[k] : 0.0);
            g[0] += kc;
            auto gend = [&](const Vec2& q) { return ka * q.y * q.y + kb * q.y + kc - ky * q.x * q.x; };
            sign_changes_01(g, 2 * c.degree, gend(c.p0), gend(c.p1), [&](double s) {
                const Vec2 q = c.point(s);
                double t = (q.y - p.y) / d.y;
                // s is ill-conditioned for lines close to horizontal (two roots close together,
                // amplified by 1 / d.y): Newton on (s, t) for rho(t)^2 = x(s)^2, y(t) = y(s)
                double u = s;
                for (int it = 0; it < 4; ++it) {
                    const Vec2 cq = c.at(u), ct = c.tangent(u);
                    const Vec3 r = p + t * d;
                    const double f1 = r.x * r.x + r.z * r.z - cq.x * cq.x, f2 = r.y - cq.y;
                    const double j11 = 2.0 * (r.x * d.x + r.z * d.z), j12 = -2.0 * cq.x * ct.x;
                    const double j21 = d.y, j22 = -ct.y;
                    const double det = j11 * j22 - j12 * j21;
                    if (!(std::abs(det) > 0.0)) break;
                    const double dt = (f1 * j22 - j12 * f2) / det, du = (j11 * f2 - j21 * f1) / det;
                    if (!std::isfinite(dt) || !std::isfinite(du) || std::abs(du) > 0.5) break;
                    t -= dt;
                    u -= du;
                }
                xs.push_back({t, 2 * i});
            });
        }
    } else if (a2 > 0.0) {
        const double pb = p.x * d.x + p.z * d.z, pc = p.x * p.x + p.z * p.z;
        for (int i = 0; i < ns; ++i) {
            const CurveSeg& c = segs[std::size_t(i)];
            const double g[4] = {c.D.y - p.y, c.C.y, c.B.y, c.A.y};
            sign_changes_01(g, c.degree, c.p0.y - p.y, c.p1.y - p.y, [&](double s) {
                const double r = c.point(s).x;
                const double disc = pb * pb - a2 * (pc - r * r);
                if (!(disc > 0.0)) return;
                const double h = std::sqrt(disc);
                xs.push_back({(-pb - h) / a2, 2 * i});
                xs.push_back({(-pb + h) / a2, 2 * i});
            });
        }
    }
    spans_from_crossings(
        xs.data(), int(xs.size()), leaf, p, d, tc, wlo, whi, true, false, [&](const Vec3& q) { return inside(q); },
        [&](const Crossing& c, bool entering) {
            if (c.part < 0) return -1;
            const Vec3 n = lathe_raw_normal(*this, p + c.t * d, c.part);
            const bool flip = (glm::dot(n, d) > 0.0) == entering;
            return c.part | (flip ? 1 : 0);
        },
        out);
}

AABB LatheShape::bounds() const { return AABB{Vec3(-rmax, ymin, -rmax), Vec3(rmax, ymax, rmax)}; }
bool LatheShape::solid() const { return true; }

}  // namespace pov::trace
