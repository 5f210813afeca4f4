// Torus: (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) = 0, negative inside (for R > r).
#include <cmath>

#include "tracer/geometry/polynomial.hpp"
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

// Like POV-Ray the origin is first moved along the ray towards the torus, here to the
// line's closest approach to the centre (inside the bounding sphere of radius R + r), so
// the quartic's coefficients stay of the order of the torus size whatever the distance.
// The roots are then searched only inside the bounding sphere's chord.
void torus_hits(const TorusShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out) {
    const double len = glm::length(d);
    if (!(len > 0.0)) return;
    const Vec3 u = d / len;
    double tc = -glm::dot(o, u);
    Vec3 p = o + tc * u;
    tc -= glm::dot(p, u);
    p = o + tc * u;
    const double bound = s.R + s.r;
    const double h2 = bound * bound - glm::dot(p, p);
    if (!(h2 > 0.0)) return;
    const double h = std::sqrt(h2) * (1.0 + 1e-9) + 1e-12 * bound;
    double lo = -h, hi = h;
    // the torus also lies in the slab |y| <= r: most rays near a torus miss it there
    const double ymargin = s.r * (1.0 + 1e-9);
    if (u.y == 0.0) {
        if (std::abs(p.y) > ymargin) return;
    } else {
        double s0 = (-ymargin - p.y) / u.y, s1 = (ymargin - p.y) / u.y;
        if (s0 > s1) std::swap(s0, s1);
        const double m = 1e-9 * bound;
        lo = std::max(lo, s0 - m);
        hi = std::min(hi, s1 + m);
        if (!(lo < hi)) return;
    }

    const double R2 = s.R * s.R;
    const double beta = 2.0 * glm::dot(p, u);
    const double gamma = glm::dot(p, p) + R2 - s.r * s.r;
    const double dxz = u.x * u.x + u.z * u.z;
    const double c[5] = {
        gamma * gamma - 4.0 * R2 * (p.x * p.x + p.z * p.z),
        2.0 * beta * gamma - 8.0 * R2 * (p.x * u.x + p.z * u.z),
        beta * beta + 2.0 * gamma - 4.0 * R2 * dxz,
        2.0 * beta,
        1.0,
    };
    double roots[4];
    const int n = polynomial_roots(c, 4, lo, hi, roots);
    for (int i = 0; i + 1 < n; ++i) {
        const double mid = 0.5 * (roots[i] + roots[i + 1]);
        if (!(poly_eval(c, 4, mid) < 0.0)) continue;
        const double t0 = (tc + roots[i]) / len, t1 = (tc + roots[i + 1]) / len;
        if (!(t0 < t1)) continue;
        out.spans.push_back(Span{t0, t1, Boundary{leaf, 0, false}, Boundary{leaf, 0, false}});
        ++i;
    }
}

}  // namespace pov::trace
