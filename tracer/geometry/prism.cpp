// prism: closed outlines of linear, quadratic, cubic (Catmull-Rom) or Bezier segments in the
// xz plane, swept linearly between two heights or conically from the apex at the origin
// (docs/shapes.md). A wall crossing is a sign change along each segment of the line's side
// function (linear sweep: the 2-D cross product with the ray's direction; conic sweep: the
// plane through the apex and the ray), whose values at the segment ends come from the control
// points themselves, so neighbouring segments agree at their joint. The crossings and the
// caps are sorted and the gaps classified by the inside test; each crossing's normal is
// oriented outwards there.
#include <algorithm>
#include <cmath>
#include <vector>

#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

double nearest_parameter(const CurveSeg& c, const Vec2& q) {
    double best = 0.0, bd = kInf;
    for (int k = 0; k <= 16; ++k) {
        const double s = k / 16.0;
        const Vec2 e = c.at(s) - q;
        const double dd = glm::dot(e, e);
        if (dd < bd) {
            bd = dd;
            best = s;
        }
    }
    double s = best;
    for (int it = 0; it < 8; ++it) {
        const Vec2 e = c.at(s) - q, t = c.tangent(s), t2 = 6.0 * c.A * s + 2.0 * c.B;
        const double f = glm::dot(e, t), df = glm::dot(t, t) + glm::dot(e, t2);
        if (!(df > 0.0)) break;
        const double sn = std::clamp(s - f / df, 0.0, 1.0);
        if (std::abs(sn - s) < 1e-15) break;
        s = sn;
    }
    return s;
}

namespace {
thread_local std::vector<Crossing> tl_prism_crossings;
}  // namespace

bool PrismShape::in_outline(double x, double z) const {
    if (x < lo.x || x > hi.x || z < lo.y || z > hi.y) return false;
    bool in = false;
    for (const CurveSeg& c : segs) {
        if (z < c.lo.y || z > c.hi.y || c.hi.x <= x) continue;  // no crossing right of x there
        const double g[4] = {c.D.y - z, c.C.y, c.B.y, c.A.y};
        sign_changes_01(g, c.degree, c.p0.y - z, c.p1.y - z, [&](double s) {
            if (c.point(s).x > x) in = !in;
        });
    }
    return in;
}

bool PrismShape::inside(const Vec3& p) const {
    if (open || !(p.y >= h1 && p.y < h2)) return false;
    if (conic) {
        if (!(std::abs(p.y) > 1e-10)) return false;
        return in_outline(p.x / p.y, p.z / p.y);
    }
    return in_outline(p.x, p.z);
}

// The un-oriented normal of part (2 * segment, or 2 * nseg / 2 * (nseg + 1) for the caps).
static Vec3 prism_raw_normal(const PrismShape& s, const Vec3& p, int base) {
    const int ns = int(s.segs.size());
    const int k = base / 2;
    if (k == ns) return Vec3(0.0, -1.0, 0.0);
    if (k >= ns + 1) return Vec3(0.0, 1.0, 0.0);
    const CurveSeg& c = s.segs[std::size_t(std::clamp(k, 0, ns - 1))];
    if (!s.conic) {
        const Vec2 t = c.tangent(nearest_parameter(c, Vec2(p.x, p.z)));
        return Vec3(t.y, 0.0, -t.x);
    }
    const double y = std::abs(p.y) > 1e-300 ? p.y : 1e-300;
    const double u = nearest_parameter(c, Vec2(p.x / y, p.z / y));
    const Vec2 q = c.at(u), t = c.tangent(u);
    return glm::cross(Vec3(q.x, 1.0, q.y), Vec3(t.x, 0.0, t.y));
}

Vec3 PrismShape::normal(const Vec3& p, int part, Vec2&) const {
    const Vec3 n = prism_raw_normal(*this, p, part & ~1);
    return (part & 1) ? -n : n;
}

void PrismShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    AABB b = bounds();
    for (int i = 0; i < 3; ++i) {  // room for the invisible ends beyond the caps and walls
        const double e = 1e-7 * (1.0 + b.hi[i] - b.lo[i]);
        b.lo[i] -= e;
        b.hi[i] += e;
    }
    double lo_t = -kInf, hi_t = kInf;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0) {
            if (o[i] < b.lo[i] || o[i] > b.hi[i]) return;
            continue;
        }
        double s0 = (b.lo[i] - o[i]) / d[i], s1 = (b.hi[i] - o[i]) / d[i];
        if (s0 > s1) std::swap(s0, s1);
        lo_t = std::max(lo_t, s0);
        hi_t = std::min(hi_t, s1);
    }
    if (!(lo_t <= hi_t) || !std::isfinite(lo_t) || !std::isfinite(hi_t)) return;
    const double tc = 0.5 * (lo_t + hi_t);
    const Vec3 p = o + tc * d;
    std::vector<Crossing>& xs = tl_prism_crossings;
    xs.clear();
    auto in_height = [&](double t) {
        const double y = p.y + t * d.y;
        return y >= h1 && y <= h2;
    };
    const int ns = int(segs.size());
    xs.push_back({lo_t - tc, -1});  // the box's ends: nothing is inside beyond them
    xs.push_back({hi_t - tc, -1});
    if (!conic) {
        if (d.x != 0.0 || d.z != 0.0) {
            const double k0 = p.x * d.z - p.z * d.x;
            const bool use_x = std::abs(d.x) > std::abs(d.z);
            for (int i = 0; i < ns; ++i) {
                const CurveSeg& c = segs[std::size_t(i)];
                const double g[4] = {c.D.x * d.z - c.D.y * d.x - k0, c.C.x * d.z - c.C.y * d.x,
                                     c.B.x * d.z - c.B.y * d.x, c.A.x * d.z - c.A.y * d.x};
                const double g0 = c.p0.x * d.z - c.p0.y * d.x - k0, g1 = c.p1.x * d.z - c.p1.y * d.x - k0;
                sign_changes_01(g, c.degree, g0, g1, [&](double s) {
                    const Vec2 q = c.point(s);
                    const double t = use_x ? (q.x - p.x) / d.x : (q.y - p.z) / d.z;
                    if (in_height(t)) xs.push_back({t, 2 * i});
                });
            }
        }
    } else {
        const Vec3 N = glm::cross(p, d);
        for (int i = 0; i < ns; ++i) {
            const CurveSeg& c = segs[std::size_t(i)];
            const double g[4] = {N.x * c.D.x + N.y + N.z * c.D.y, N.x * c.C.x + N.z * c.C.y, N.x * c.B.x + N.z * c.B.y,
                                 N.x * c.A.x + N.z * c.A.y};
            const double g0 = N.x * c.p0.x + N.y + N.z * c.p0.y, g1 = N.x * c.p1.x + N.y + N.z * c.p1.y;
            sign_changes_01(g, c.degree, g0, g1, [&](double s) {
                const Vec2 q = c.point(s);
                const Vec3 W(q.x, 1.0, q.y);
                const Vec3 dw = glm::cross(d, W);
                const double den = glm::dot(dw, dw);
                if (!(den > 0.0)) return;
                const double t = -glm::dot(glm::cross(p, W), dw) / den;
                const double y = p.y + t * d.y;
                if (y > 0.0 && in_height(t)) xs.push_back({t, 2 * i});
            });
        }
    }
    if (d.y != 0.0) {
        for (int cap = 0; cap < 2; ++cap) {
            const double h = cap == 0 ? h1 : h2;
            const double t = (h - p.y) / d.y;
            const Vec3 q = p + t * d;
            bool in;
            if (conic) in = std::abs(h) > 1e-10 && in_outline(q.x / h, q.z / h);
            else in = in_outline(q.x, q.z);
            if (in && !open) xs.push_back({t, 2 * (ns + cap)});
        }
    }
    spans_from_crossings(
        xs.data(), int(xs.size()), leaf, p, d, tc, wlo, whi, !open, false,
        [&](const Vec3& q) {
            if (!(q.y >= h1 && q.y < h2)) return false;
            if (conic) return std::abs(q.y) > 1e-10 && in_outline(q.x / q.y, q.z / q.y);
            return in_outline(q.x, q.z);
        },
        [&](const Crossing& c, bool entering) {
            if (c.part < 0) return -1;
            const Vec3 n = prism_raw_normal(*this, p + c.t * d, c.part);
            // outward: against the ray where it enters, along it where it leaves
            const bool flip = (glm::dot(n, d) > 0.0) == entering;
            return c.part | (flip ? 1 : 0);
        },
        out);
}

AABB PrismShape::bounds() const {
    if (!conic) return AABB{Vec3(lo.x, h1, lo.y), Vec3(hi.x, h2, hi.y)};
    AABB b;
    for (double h : {h1, h2})
        for (double x : {lo.x, hi.x})
            for (double z : {lo.y, hi.y}) b.extend(Vec3(x * h, h, z * h));
    return b;
}
bool PrismShape::solid() const { return !open; }

}  // namespace pov::trace
