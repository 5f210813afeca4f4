// Algebraic surfaces: POV-Ray's poly, cubic, quartic and polynomial. The surface is
// P(x, y, z) = sum c x^i y^j z^k = 0, negative inside. Along a line P becomes a univariate
// polynomial of degree <= order whose real roots split the line into inside and outside
// spans; every root on the whole line is found (within Cauchy's bound), so CSG sees exact
// spans and no root is skipped where POV-Ray's solver would miss one.
#include <algorithm>
#include <cmath>

#include "tracer/geometry/polynomial.hpp"
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

namespace {

constexpr int kN = kMaxPolyDegree + 1;

// Coefficients in t of (a + b t)^n for n = 0..order.
void line_powers(double a, double b, int order, double (*out)[kN]) {
    for (int n = 0; n <= order; ++n)
        for (int m = 0; m <= order; ++m) out[n][m] = 0.0;
    out[0][0] = 1.0;
    for (int n = 1; n <= order; ++n)
        for (int m = 0; m <= n; ++m) out[n][m] = out[n - 1][m] * a + (m > 0 ? out[n - 1][m - 1] * b : 0.0);
}

}  // namespace

// P(o + s d) as c[0] + c[1] s + ... + c[order] s^order.
void PolyShape::line(const Vec3& o, const Vec3& d, double* c) const {
    double X[kN][kN], Y[kN][kN], Z[kN][kN];
    line_powers(o.x, d.x, order, X);
    line_powers(o.y, d.y, order, Y);
    line_powers(o.z, d.z, order, Z);
    for (int m = 0; m <= order; ++m) c[m] = 0.0;
    for (const PolyTerm3& t : terms) {
        double xy[kN] = {};
        for (int a = 0; a <= t.i; ++a)
            for (int b = 0; b <= t.j; ++b) xy[a + b] += X[t.i][a] * Y[t.j][b];
        for (int ab = 0; ab <= t.i + t.j; ++ab)
            for (int e = 0; e <= t.k; ++e) c[ab + e] += t.c * xy[ab] * Z[t.k][e];
    }
}

double PolyShape::value(const Vec3& p) const {
    double v = 0.0;
    for (const PolyTerm3& t : terms) v += t.c * std::pow(p.x, t.i) * std::pow(p.y, t.j) * std::pow(p.z, t.k);
    return v;
}

void PolyShape::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double, double, Hits& out) const {
    const double a = glm::dot(d, d);
    if (!(a > 0.0)) return;
    // re-centred on the line's closest approach to the origin, where the shape usually is,
    // so the coefficients stay of the shape's size however far the ray starts
    const double tc = -glm::dot(o, d) / a;
    const Vec3 p = o + tc * d;
    double c[kN];
    line(p, d, c);
    double big = 0.0;
    for (int m = 0; m <= order; ++m) big = std::max(big, std::abs(c[m]));
    if (!(big > 0.0)) return;  // P vanishes on the whole line: a surface, no volume
    int deg = order;
    // leading coefficients lost in rounding: the line runs along an asymptotic direction
    while (deg > 0 && std::abs(c[deg]) <= 1e-13 * big) --deg;
    const Boundary bd{leaf, 0, false};
    if (deg == 0) {
        if (c[0] < 0.0) out.spans.push_back(Span{-kInf, kInf, Boundary{}, Boundary{}});
        return;
    }
    // Cauchy: every real root has |s| < 1 + max |c_m / c_deg|
    double bound = 0.0;
    for (int m = 0; m < deg; ++m) bound = std::max(bound, std::abs(c[m] / c[deg]));
    bound = 1.0 + bound;
    double roots[kMaxPolyDegree];
    const int n = polynomial_roots(c, deg, -bound, bound, roots);
    // sign of P before the first root (s -> -inf) and between the roots
    bool in = ((deg & 1) ? -c[deg] : c[deg]) < 0.0;
    double start = -kInf;
    Boundary bstart{};
    for (int i = 0; i <= n; ++i) {
        const double end = i < n ? roots[i] : kInf;
        if (in) {
            const double t0 = start == -kInf ? -kInf : tc + start;
            const double t1 = end == kInf ? kInf : tc + end;
            if (t0 < t1) {
                const Boundary bend = i < n ? bd : Boundary{};
                if (!out.spans.empty() && out.spans.back().t1 >= t0) {
                    out.spans.back().t1 = t1;
                    out.spans.back().b1 = bend;
                } else {
                    out.spans.push_back(Span{t0, t1, bstart, bend});
                }
            }
        }
        if (i == n) break;
        // the side after root i: P in the middle of the next gap (a tangency keeps the side),
        // after the last root the sign of the leading coefficient
        in = i + 1 < n ? poly_eval(c, deg, 0.5 * (roots[i] + roots[i + 1])) < 0.0 : c[deg] < 0.0;
        start = roots[i];
        bstart = bd;
    }
}

bool PolyShape::inside(const Vec3& p) const { return value(p) < 0.0; }

Vec3 PolyShape::normal(const Vec3& p, int, Vec2&) const {
    Vec3 g(0.0);
    for (const PolyTerm3& t : terms) {
        const double px = std::pow(p.x, t.i), py = std::pow(p.y, t.j), pz = std::pow(p.z, t.k);
        if (t.i > 0) g.x += t.c * t.i * std::pow(p.x, t.i - 1) * py * pz;
        if (t.j > 0) g.y += t.c * t.j * px * std::pow(p.y, t.j - 1) * pz;
        if (t.k > 0) g.z += t.c * t.k * px * py * std::pow(p.z, t.k - 1);
    }
    return g;
}

AABB PolyShape::bounds() const { return AABB::everything(); }
bool PolyShape::solid() const { return true; }

}  // namespace pov::trace
