// Glyph prisms for `text` (see text.hpp). POV-Ray 3.7 (source/backend/shape/truetype.cpp,
// GlyphIntersect / Inside_Glyph) finds the same surfaces; here the inside test is exact for
// points on a horizontal line through a vertex (half-open crossing rule on monotone pieces),
// and spans come from inside tests between crossings instead of trusting their count.
#include "tracer/geometry/text.hpp"

#include <algorithm>
#include <cmath>

namespace pov::trace {
namespace {

using font::Segment;

// Roots of a s^2 + b s + c = 0 (stable form); returns the count.
int solve_quadratic(double a, double b, double c, double r[2]) {
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(c)});
    if (scale == 0.0) return 0;
    if (std::abs(a) <= 1e-14 * scale) {
        if (b == 0.0) return 0;
        r[0] = -c / b;
        return 1;
    }
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return 0;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    if (q == 0.0) {
        r[0] = 0.0;
        return 1;
    }
    r[0] = q / a;
    r[1] = c / q;
    if (r[0] > r[1]) std::swap(r[0], r[1]);
    return 2;
}

Vec2 bez(const Segment& s, double u) {
    const double v = 1.0 - u;
    return v * v * s.p0 + 2.0 * u * v * s.p1 + u * u * s.p2;
}
Vec2 bez_tangent(const Segment& s, double u) { return 2.0 * ((1.0 - u) * (s.p1 - s.p0) + u * (s.p2 - s.p1)); }

// Crossings of the horizontal line through y, right of x, by the y-monotone piece
// [u0, u1] of a curve (half-open in y: the lower end counts, the upper does not).
int piece_crossing(const Segment& s, double u0, double u1, double x, double y) {
    const double ya = bez(s, u0).y, yb = bez(s, u1).y;
    const bool up = ya < yb;
    const double lo = up ? ya : yb, hi = up ? yb : ya;
    if (!(y >= lo && y < hi)) return 0;
    // the root of B_y(u) = y in [u0, u1]: bisection-safe Newton-free solve
    const double a = s.p0.y - 2.0 * s.p1.y + s.p2.y, b = 2.0 * (s.p1.y - s.p0.y), c = s.p0.y - y;
    double r[2];
    const int n = solve_quadratic(a, b, c, r);
    double u = -1.0, best = kInf;
    const double mid = 0.5 * (u0 + u1);
    for (int i = 0; i < n; ++i) {
        const double dist = std::abs(r[i] - mid);
        if (dist < best) {
            best = dist;
            u = r[i];
        }
    }
    if (u < 0.0) {
        // rounding lost the root: the piece is monotone, bisect
        double l = u0, h = u1;
        for (int i = 0; i < 60; ++i) {
            const double m = 0.5 * (l + h);
            if ((bez(s, m).y < y) == up) l = m;
            else h = m;
        }
        u = 0.5 * (l + h);
    }
    u = std::clamp(u, u0, u1);
    return bez(s, u).x > x ? 1 : 0;
}

}  // namespace

GlyphGeometry make_glyph(std::shared_ptr<const font::GlyphOutline> outline, double depth) {
    GlyphGeometry g;
    g.depth = depth;
    for (const Segment& s : outline->segments) {
        g.box.extend(Vec3(s.p0, 0.0));
        g.box.extend(Vec3(s.p1, 0.0));
        g.box.extend(Vec3(s.p2, 0.0));
    }
    if (g.box.empty()) g.box = AABB{Vec3(0.0), Vec3(0.0)};
    g.box.lo.z = std::min(0.0, depth);
    g.box.hi.z = std::max(0.0, depth);
    g.outline = std::move(outline);
    return g;
}

bool glyph_inside_2d(const font::GlyphOutline& g, double x, double y) {
    int crossings = 0;
    for (const Segment& s : g.segments) {
        if (!s.curve) {
            const bool up = s.p0.y < s.p2.y;
            const Vec2 lo = up ? s.p0 : s.p2, hi = up ? s.p2 : s.p0;
            if (!(y >= lo.y && y < hi.y)) continue;
            const double xc = lo.x + (y - lo.y) / (hi.y - lo.y) * (hi.x - lo.x);
            if (xc > x) ++crossings;
            continue;
        }
        const double ymin = std::min({s.p0.y, s.p1.y, s.p2.y}), ymax = std::max({s.p0.y, s.p1.y, s.p2.y});
        if (y < ymin || y >= ymax) continue;
        // split at the y extremum into monotone pieces
        const double den = s.p0.y - 2.0 * s.p1.y + s.p2.y;
        const double ue = den != 0.0 ? (s.p0.y - s.p1.y) / den : -1.0;
        if (ue > 0.0 && ue < 1.0) {
            crossings += piece_crossing(s, 0.0, ue, x, y);
            crossings += piece_crossing(s, ue, 1.0, x, y);
        } else {
            crossings += piece_crossing(s, 0.0, 1.0, x, y);
        }
    }
    return (crossings & 1) != 0;
}

bool glyph_inside(const GlyphGeometry& g, const Vec3& p) {
    const double z0 = std::min(0.0, g.depth), z1 = std::max(0.0, g.depth);
    return p.z >= z0 && p.z <= z1 && glyph_inside_2d(*g.outline, p.x, p.y);
}

void glyph_spans(const GlyphGeometry& g, const Vec3& o, const Vec3& d, std::vector<GlyphSpan>& out) {
    out.clear();
    thread_local std::vector<GlyphCrossing> hits;
    hits.clear();
    const font::GlyphOutline& gl = *g.outline;
    const double z0 = std::min(0.0, g.depth), z1 = std::max(0.0, g.depth);
    // caps
    if (d.z != 0.0) {
        for (int cap = 0; cap < 2; ++cap) {
            const double zc = cap == 0 ? 0.0 : g.depth;
            const double t = (zc - o.z) / d.z;
            const Vec3 p = o + t * d;
            if (glyph_inside_2d(gl, p.x, p.y)) hits.push_back({t, cap});
        }
    }
    // walls: the ray's xy line n.(q - o) = 0 with n = (dy, -dx)
    const Vec2 n(d.y, -d.x);
    const double dd = d.x * d.x + d.y * d.y;
    if (dd > 0.0) {
        const Vec2 o2(o.x, o.y), d2(d.x, d.y);
        constexpr double kEnd = 1e-9;
        for (std::size_t k = 0; k < gl.segments.size(); ++k) {
            const Segment& s = gl.segments[k];
            double r[2];
            int m;
            if (!s.curve) {
                const double den = glm::dot(n, s.p2 - s.p0);
                if (den == 0.0) continue;  // parallel: the wall is met edge-on (its ends count)
                r[0] = -glm::dot(n, s.p0 - o2) / den;
                m = 1;
            } else {
                const Vec2 A = s.p0 - 2.0 * s.p1 + s.p2, B = 2.0 * (s.p1 - s.p0);
                m = solve_quadratic(glm::dot(n, A), glm::dot(n, B), glm::dot(n, s.p0 - o2), r);
            }
            for (int i = 0; i < m; ++i) {
                if (!(r[i] >= -kEnd && r[i] <= 1.0 + kEnd)) continue;
                const double u = std::clamp(r[i], 0.0, 1.0);
                const Vec2 q = s.curve ? bez(s, u) : s.p0 + u * (s.p2 - s.p0);
                const double t = glm::dot(q - o2, d2) / dd;
                const double z = o.z + t * d.z;
                if (z >= z0 && z <= z1) hits.push_back({t, int(2 + 2 * k)});
            }
        }
    }
    if (hits.size() < 2) return;
    std::sort(hits.begin(), hits.end(), [](const GlyphCrossing& a, const GlyphCrossing& b) { return a.t < b.t; });
    // classify the gaps between consecutive distinct crossings by an inside test
    bool open = false;
    GlyphSpan cur{};
    for (std::size_t i = 0; i + 1 < hits.size(); ++i) {
        const double ta = hits[i].t, tb = hits[i + 1].t;
        if (!(tb > ta)) continue;
        const bool in = glyph_inside(g, o + (0.5 * (ta + tb)) * d);
        if (in && !open) {
            cur.a = hits[i];
            open = true;
        } else if (!in && open) {
            cur.b = hits[i];
            out.push_back(cur);
            open = false;
        }
    }
    if (open) {
        cur.b = hits.back();
        out.push_back(cur);
    }
    // orient the wall normals: out of the prism, i.e. against d at an entry, along d at an exit
    auto orient = [&](GlyphCrossing& c, bool entry) {
        if (c.part < 2) return;
        const Vec3 p = o + c.t * d;
        const Vec3 nn = glyph_normal(g, p, c.part);
        const double dn = glm::dot(nn, d);
        if ((entry && dn > 0.0) || (!entry && dn < 0.0)) c.part ^= 1;
    };
    for (GlyphSpan& s : out) {
        orient(s.a, true);
        orient(s.b, false);
    }
}

Vec3 glyph_normal(const GlyphGeometry& g, const Vec3& p, int part) {
    if (part == 0) return Vec3(0.0, 0.0, g.depth >= 0.0 ? -1.0 : 1.0);
    if (part == 1) return Vec3(0.0, 0.0, g.depth >= 0.0 ? 1.0 : -1.0);
    const std::size_t k = std::size_t((part - 2) / 2);
    const bool neg = ((part - 2) & 1) != 0;
    const auto& segs = g.outline->segments;
    if (k >= segs.size()) return Vec3(0.0, 0.0, -1.0);
    const Segment& s = segs[k];
    Vec2 tan;
    if (!s.curve) {
        tan = s.p2 - s.p0;
    } else {
        // the curve parameter of p: the root of either coordinate equation closest to p
        double best = kInf, ub = 0.5;
        for (int axis = 0; axis < 2; ++axis) {
            const double a = s.p0[axis] - 2.0 * s.p1[axis] + s.p2[axis], b = 2.0 * (s.p1[axis] - s.p0[axis]),
                         c = s.p0[axis] - p[axis];
            double r[2];
            const int m = solve_quadratic(a, b, c, r);
            for (int i = 0; i < m; ++i) {
                const double u = std::clamp(r[i], 0.0, 1.0);
                const Vec2 q = bez(s, u);
                const double dist = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
                if (dist < best) {
                    best = dist;
                    ub = u;
                }
            }
        }
        tan = bez_tangent(s, ub);
        if (tan == Vec2(0.0)) tan = s.p2 - s.p0;
    }
    Vec3 nn(tan.y, -tan.x, 0.0);
    return neg ? -nn : nn;
}

void GlyphShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    thread_local std::vector<GlyphSpan> spans;
    glyph_spans(g, o, d, spans);
    for (const GlyphSpan& s : spans)
        out.spans.push_back(Span{s.a.t, s.b.t, Boundary{leaf, s.a.part, false}, Boundary{leaf, s.b.part, false}});
}

Vec3 GlyphShape::normal(const Vec3& p, int part, Vec2&) const { return glyph_normal(g, p, part); }

}  // namespace pov::trace
