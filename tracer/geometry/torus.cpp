// Torus: (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) = 0, negative inside (for R > r).
#include <cmath>

#include "tracer/geometry/polynomial.hpp"
#include "tracer/geometry/shapes.hpp"
#include "tracer/geometry/torus.hpp"

namespace pov::trace {

// Like POV-Ray the origin is first moved along the ray towards the torus, here to the
// line's closest approach to the centre (inside the bounding sphere of radius R + r), so
// the quartic's coefficients stay of the order of the torus size whatever the distance.
// The roots are then searched only inside the bounding sphere's chord.
// Precision (see tests/unit/stress): d is not normalised (that would turn the line by an
// ulp, i.e. move it by 1e-16 * distance), the re-centred point is formed with fma so it lies
// on the line to within an ulp of its own size, and the chord is padded by the rounding of
// bound^2 - |p|^2, which matters for rays grazing the outer equator (there the torus
// touches its bounding sphere).
namespace {

// The quartic of the torus along the line, re-centred at tc: p(s) = 0 at t = tc + s, with
// every root inside [lo, hi] (the bounding sphere's chord clipped to the slab |y| <= r).
struct TorusLine {
    double tc, lo, hi;
    double c[5];
};

bool torus_line(const TorusShape& s, const Vec3& o, const Vec3& d, TorusLine& q) {
    const double a = glm::dot(d, d);
    if (!(a > 0.0)) return false;
    auto along = [&](double t) {
        return Vec3(std::fma(t, d.x, o.x), std::fma(t, d.y, o.y), std::fma(t, d.z, o.z));
    };
    double tc = -glm::dot(o, d) / a;
    Vec3 p = along(tc);
    tc -= glm::dot(p, d) / a;
    p = along(tc);
    const double bound = s.R + s.r;
    const double pp = glm::dot(p, p);
    constexpr double eps = 2.220446049250313e-16;
    const double pad = 16.0 * eps * (bound * bound + pp);
    const double h2 = (bound * bound - pp + pad) / a;
    if (!(h2 > 0.0)) return false;
    const double h = std::sqrt(h2) * (1.0 + 1e-9) + 1e-12 * bound / std::sqrt(a);
    double lo = -h, hi = h;
    // the torus also lies in the slab |y| <= r: most rays near a torus miss it there
    const double ymargin = s.r * (1.0 + 1e-9) + 4.0 * eps * std::sqrt(pp);
    if (d.y == 0.0) {
        if (std::abs(p.y) > ymargin) return false;
    } else {
        double s0 = (-ymargin - p.y) / d.y, s1 = (ymargin - p.y) / d.y;
        if (s0 > s1) std::swap(s0, s1);
        const double m = 1e-9 * bound / std::sqrt(a);
        lo = std::max(lo, s0 - m);
        hi = std::min(hi, s1 + m);
        if (!(lo < hi)) return false;
    }

    // |p + s d|^2 = a s^2 + beta s + |p|^2, all divided by a^2 to make the quartic monic
    const double R2 = s.R * s.R;
    const double beta = 2.0 * glm::dot(p, d);
    const double gamma = pp + R2 - s.r * s.r;
    const double dxz = d.x * d.x + d.z * d.z;
    const double ia = 1.0 / a, ia2 = ia * ia;
    q.c[0] = (gamma * gamma - 4.0 * R2 * (p.x * p.x + p.z * p.z)) * ia2;
    q.c[1] = (2.0 * beta * gamma - 8.0 * R2 * (p.x * d.x + p.z * d.z)) * ia2;
    q.c[2] = (beta * beta + 2.0 * a * gamma - 4.0 * R2 * dxz) * ia2;
    q.c[3] = 2.0 * beta * ia;
    q.c[4] = 1.0;
    q.tc = tc;
    q.lo = lo;
    q.hi = hi;
    return true;
}

}  // namespace

void torus_hits(const TorusShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out) {
    TorusLine q;
    if (!torus_line(s, o, d, q)) return;
    double roots[4];
    const int n = polynomial_roots(q.c, 4, q.lo, q.hi, roots);
    for (int i = 0; i + 1 < n; ++i) {
        const double mid = 0.5 * (roots[i] + roots[i + 1]);
        if (!(poly_eval(q.c, 4, mid) < 0.0)) continue;
        const double t0 = q.tc + roots[i], t1 = q.tc + roots[i + 1];
        if (!(t0 < t1)) continue;
        out.spans.push_back(Span{t0, t1, Boundary{leaf, 0, false}, Boundary{leaf, 0, false}});
        ++i;
    }
}

// The quartic's real roots alternate between entries and exits along the chord (p > 0 at
// both ends, outside the torus), so a crossing lies in (tmin, tmax) exactly when a root
// does: found from signs at the critical points, without locating the roots.
bool torus_crosses(const TorusShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax) {
    TorusLine q;
    if (!torus_line(s, o, d, q)) return false;
    const double lo = std::max(q.lo, tmin - q.tc), hi = std::min(q.hi, tmax - q.tc);
    return lo < hi && polynomial_has_root(q.c, 4, lo, hi);
}

}  // namespace pov::trace

namespace pov::trace {

// The roots in order are the spans' ends torus_hits makes: with p > 0 at both ends of the
// chord and no exact zero, each piece of polynomial_pieces where p changes sign holds one root,
// an entry where p turns negative, an exit where it turns positive, and torus_hits pairs them
// in that order. The first root past tmin is then the first crossing emit_crossings passes.
// Only that root is searched for; roots of pieces wholly before tmin are skipped by their
// ends (t rounds monotonically: a root <= x gives tc + root <= tc + x).
int torus_nearest(const TorusShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax, double& t,
                  bool& entering) {
    TorusLine q;
    if (!torus_line(s, o, d, q)) return 0;
    double x[5], f[5];
    const int n = polynomial_pieces(q.c, 4, q.lo, q.hi, x, f);
    if (n < 2 || !(f[0] > 0.0) || !(f[n - 1] > 0.0)) return -1;
    for (int i = 1; i + 1 < n; ++i)
        if (f[i] == 0.0) return -1;  // a tangency at a critical point: torus_hits decides
    for (int i = 0; i + 1 < n; ++i) {
        if ((f[i] < 0.0) == (f[i + 1] < 0.0)) continue;
        if (q.tc + x[i + 1] <= tmin) continue;
        if (q.tc + x[i] >= tmax) return 0;
        const double r = q.tc + polynomial_piece_root(q.c, 4, x[i], x[i + 1], f[i], f[i + 1]);
        if (!(r > tmin)) continue;
        if (!(r < tmax)) return 0;
        t = r;
        entering = f[i] > 0.0;
        return 1;
    }
    return 0;
}

}  // namespace pov::trace
