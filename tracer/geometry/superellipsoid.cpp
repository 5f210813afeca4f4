// superellipsoid { <e, n> }: (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1 inside [-1, 1]^3.
// Written as g(p) = G(G(|x|, |y|, 2/e), |z|, 2/n) - 1 with G(a, b, k) = (a^k + b^k)^(1/k)
// (POV-Ray 3.7 source/backend/shape/super.cpp, evaluate_superellipsoid). For e, n <= 2
// G is a norm, so g is convex along any line: the line holds one inside span at most, found
// exactly by a search for a point with g < 0 (or the proof that the minimum is >= 0) and
// one bracketed root on each side of it. For e or n > 2 the line is first cut where
// POV-Ray cuts it (the planes x, y, z = 0, x = +-y, x = +-z, y = +-z), and each piece is
// searched the same way; POV-Ray's own solver instead steps a secant through the pieces
// and keeps only sign changes at their ends.
#include <algorithm>
#include <cmath>

#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

namespace {

inline double gnorm(double a, double b, double k) {
    const double m = std::max(a, b);
    if (!(m > 0.0)) return 0.0;
    const double r = std::min(a, b) / m;
    return m * std::pow(1.0 + std::pow(r, k), 1.0 / k);
}

struct Line {
    const SuperellipsoidShape& s;
    Vec3 o, d;
    double g(double t) const {
        const Vec3 p = o + t * d;
        return gnorm(gnorm(std::abs(p.x), std::abs(p.y), s.k_xy), std::abs(p.z), s.k_z) - 1.0;
    }
};

// The root of g in [a, b] where g(a), g(b) differ in sign (Illinois regula falsi, ending in
// bisection to the last ulp).
double root(const Line& L, double a, double b, double ga, double gb) {
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        double m = (a * gb - b * ga) / (gb - ga);
        if (!(m > a && m < b)) m = 0.5 * (a + b);
        if (!(m > a && m < b)) break;
        const double gm = L.g(m);
        if (gm == 0.0) return m;
        if ((gm < 0.0) == (ga < 0.0)) {
            a = m;
            ga = gm;
            if (side == -1) gb *= 0.5;
            side = -1;
        } else {
            b = m;
            gb = gm;
            if (side == 1) ga *= 0.5;
            side = 1;
        }
        if (b - a <= 4e-16 * std::max(std::abs(a), std::abs(b))) break;
    }
    return 0.5 * (a + b);
}

// For convex g: a lower bound of g on [a, b] from the golden-section points a < x1 < x2 < b.
// g lies above the line through (a, x1) on [x1, b] and above the line through (x2, b) on
// [a, x2] (a convex function is above its chords' extensions), so min g is at least the
// minimum of those lines where they apply.
double convex_lower_bound(double a, double x1, double x2, double b, double ga, double g1, double g2, double gb) {
    const double s1 = (g1 - ga) / (x1 - a), s2 = (gb - g2) / (b - x2);
    auto l1 = [&](double t) { return g1 + s1 * (t - x1); };
    auto l2 = [&](double t) { return g2 + s2 * (t - x2); };
    double lb = std::min(std::min(l2(a), l2(x1)), std::min(l1(x2), l1(b)));
    lb = std::min(lb, std::max(l1(x1), l2(x1)));
    lb = std::min(lb, std::max(l1(x2), l2(x2)));
    if (s1 != s2) {
        const double tx = (g2 - s2 * x2 - g1 + s1 * x1) / (s1 - s2);
        if (tx > x1 && tx < x2) lb = std::min(lb, l1(tx));
    }
    return lb;
}

// g >= 0 at a and b (the box or a cutting plane outside); g taken as unimodal on [a, b]
// (convex for e, n <= 2, and then `convex` lets a positive lower bound end the search).
// Finds the inside span [r0, r1] if there is one.
bool piece_span(const Line& L, double a, double b, double ga, double gb, double& r0, double& r1,
                bool convex = false) {
    // golden-section search for the minimum, stopping at the first point inside
    constexpr double ig = 0.6180339887498949;
    double x1 = b - ig * (b - a), x2 = a + ig * (b - a);
    double g1 = L.g(x1), g2 = L.g(x2);
    double tin = 0.0, gin = 0.0;
    bool found = g1 < 0.0 || g2 < 0.0;
    if (found) {
        tin = g1 < g2 ? x1 : x2;
        gin = std::min(g1, g2);
    }
    for (int it = 0; it < 80 && !found; ++it) {
        if (g1 < g2) {
            b = x2;
            gb = g2;
            x2 = x1;
            g2 = g1;
            x1 = b - ig * (b - a);
            g1 = L.g(x1);
        } else {
            a = x1;
            ga = g1;
            x1 = x2;
            g1 = g2;
            x2 = a + ig * (b - a);
            g2 = L.g(x2);
        }
        if (g1 < 0.0 || g2 < 0.0) {
            found = true;
            tin = g1 < g2 ? x1 : x2;
            gin = std::min(g1, g2);
        }
        if (b - a <= 1e-15 * std::max(1.0, std::max(std::abs(a), std::abs(b)))) break;
        if (convex && !found && convex_lower_bound(a, x1, x2, b, ga, g1, g2, gb) > 0.0) return false;
    }
    if (!found) return false;
    r0 = root(L, a, tin, ga, gin);
    r1 = root(L, tin, b, gin, gb);
    return r0 < r1;
}

}  // namespace

SuperellipsoidShape make_superellipsoid(double e, double n) {
    SuperellipsoidShape s;
    s.k_xy = 2.0 / e;
    s.k_z = 2.0 / n;
    s.convex = e <= 2.0 && n <= 2.0;
    return s;
}

void SuperellipsoidShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    BoxShape box{Vec3(-1.0 - 1e-9), Vec3(1.0 + 1e-9)};
    double ta, tb;
    int fa, fb;
    if (!box_roots(box, o, d, ta, tb, fa, fb)) return;
    const Line L{*this, o, d};
    const Boundary bd{leaf, 0, false};
    if (convex) {
        double r0, r1;
        if (piece_span(L, ta, tb, std::max(0.0, L.g(ta)), std::max(0.0, L.g(tb)), r0, r1, true))
            out.spans.push_back(Span{r0, r1, bd, bd});
        return;
    }
    // cut at the planes where the pieces of |x|, |y|, |z| and their order change
    double cuts[12];
    int nc = 0;
    auto cut = [&](double num, double den) {
        if (den == 0.0) return;
        const double t = -num / den;
        if (t > ta && t < tb) cuts[nc++] = t;
    };
    cut(o.x, d.x);
    cut(o.y, d.y);
    cut(o.z, d.z);
    cut(o.x - o.y, d.x - d.y);
    cut(o.x + o.y, d.x + d.y);
    cut(o.x - o.z, d.x - d.z);
    cut(o.x + o.z, d.x + d.z);
    cut(o.y - o.z, d.y - d.z);
    cut(o.y + o.z, d.y + d.z);
    for (int i = 1; i < nc; ++i)  // insertion sort: at most 9 cuts
        for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
    double pts[14];
    int np = 0;
    pts[np++] = ta;
    for (int i = 0; i < nc; ++i)
        if (cuts[i] > pts[np - 1]) pts[np++] = cuts[i];
    pts[np++] = tb;
    // roots along the line: per piece, either a sign change at its ends or a dip inside
    double roots[32];
    int nr = 0;
    double gprev = std::max(0.0, L.g(pts[0]));
    for (int i = 0; i + 1 < np && nr < 30; ++i) {
        const double a = pts[i], b = pts[i + 1];
        const double gb = i + 2 == np ? std::max(0.0, L.g(b)) : L.g(b);
        const double ga = gprev;
        if ((ga < 0.0) != (gb < 0.0)) {
            roots[nr++] = root(L, a, b, ga, gb);
        } else if (ga >= 0.0 && gb >= 0.0) {
            double r0, r1;
            if (piece_span(L, a, b, ga, gb, r0, r1)) {
                roots[nr++] = r0;
                roots[nr++] = r1;
            }
        }
        gprev = gb;
    }
    // the line starts outside (the box): roots alternate entry, exit
    for (int i = 0; i + 1 < nr; i += 2) {
        if (!out.spans.empty() && roots[i] <= out.spans.back().t1) {
            out.spans.back().t1 = roots[i + 1];
            continue;
        }
        if (roots[i] < roots[i + 1]) out.spans.push_back(Span{roots[i], roots[i + 1], bd, bd});
    }
}

bool SuperellipsoidShape::inside(const Vec3& p) const {
    return gnorm(gnorm(std::abs(p.x), std::abs(p.y), k_xy), std::abs(p.z), k_z) < 1.0;
}

Vec3 SuperellipsoidShape::normal(const Vec3& p, int, Vec2&) const {
    // gradient of F = (|x|^kxy + |y|^kxy)^(kz/kxy) + |z|^kz, in a scaled form: the common
    // factor kz and the size of the terms drop out
    const double ax = std::abs(p.x), ay = std::abs(p.y), az = std::abs(p.z);
    const double m = std::max(ax, ay);
    Vec3 g(0.0);
    if (m > 0.0) {
        const double rx = ax / m, ry = ay / m;
        const double A = std::pow(rx, k_xy) + std::pow(ry, k_xy);  // (|x|^k + |y|^k) / m^k
        // d/dx = (kz/kxy) (m^k A)^(kz/kxy - 1) kxy |x|^(kxy-1) = kz m^(kz-1) A^(kz/kxy-1) rx^(kxy-1)
        const double f = std::pow(m, k_z - 1.0) * std::pow(A, k_z / k_xy - 1.0);
        g.x = rx > 0.0 ? std::copysign(f * std::pow(rx, k_xy - 1.0), p.x) : 0.0;
        g.y = ry > 0.0 ? std::copysign(f * std::pow(ry, k_xy - 1.0), p.y) : 0.0;
    }
    g.z = az > 0.0 ? std::copysign(std::pow(az, k_z - 1.0), p.z) : 0.0;
    if (!(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.z)) || g == Vec3(0.0)) {
        // on an edge of a very flat superellipsoid: the largest coordinate's axis
        g = Vec3(0.0);
        const int i = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
        g[i] = std::copysign(1.0, p[i]);
    }
    return g;
}

AABB SuperellipsoidShape::bounds() const { return AABB{Vec3(-1.0), Vec3(1.0)}; }
bool SuperellipsoidShape::solid() const { return true; }

}  // namespace pov::trace
