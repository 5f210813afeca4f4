// General quadric surfaces (POV-Ray `quadric`, used by shapes.inc for ellipsoids,
// infinite cylinders, cones, paraboloids, hyperboloids).
#include <cmath>

#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

QuadricShape make_quadric(const Vec3& sq, const Vec3& mx, const Vec3& lin, double constant) {
    QuadricShape q;
    // column-major, symmetric: off-diagonals take half of the mixed terms
    q.A = glm::dmat3(sq.x, mx.x / 2, mx.y / 2, mx.x / 2, sq.y, mx.z / 2, mx.y / 2, mx.z / 2, sq.z);
    q.b = lin;
    q.c = constant;
    // Ellipsoid (A positive definite): (p - m)^T A (p - m) < -k with m = -A^-1 b / 2,
    // k = c - m^T A m; its extent along axis i is sqrt(-k (A^-1)_ii).
    const double d1 = q.A[0][0], d2 = glm::determinant(glm::dmat2(q.A)), d3 = glm::determinant(q.A);
    if (d1 > 0.0 && d2 > 0.0 && d3 > 0.0) {
        const glm::dmat3 inv = glm::inverse(q.A);
        const Vec3 m = -0.5 * (inv * q.b);
        const double k = q.c - glm::dot(m, q.A * m);
        if (k >= 0.0) {
            q.box = AABB{};  // empty: nothing is inside
        } else {
            Vec3 e;
            for (int i = 0; i < 3; ++i) e[i] = std::sqrt(-k * inv[i][i]);
            q.box = AABB{m - e, m + e};
        }
    }
    return q;
}

// Q(o + t d) = a t^2 + b t + c; the volume is where it is negative.
void quadric_hits(const QuadricShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, Hits& out) {
    const Vec3 Ad = s.A * d;
    const double a = glm::dot(d, Ad);
    const double b = 2.0 * glm::dot(o, Ad) + glm::dot(s.b, d);
    const double c = glm::dot(o, s.A * o) + glm::dot(s.b, o) + s.c;
    const Boundary bd{leaf, 0, false};
    const double scale = std::abs(a) + std::abs(b) + std::abs(c);
    if (std::abs(a) <= 1e-14 * scale) {  // linear along this line
        if (b == 0.0) {
            if (c < 0.0) out.spans.push_back(Span{-kInf, kInf, Boundary{}, Boundary{}});
            return;
        }
        const double t = -c / b;
        if (b > 0.0) out.spans.push_back(Span{-kInf, t, Boundary{}, bd});
        else out.spans.push_back(Span{t, kInf, bd, Boundary{}});
        return;
    }
    const double disc = b * b - 4.0 * a * c;
    if (!(disc > 0.0)) {
        if (a < 0.0) out.spans.push_back(Span{-kInf, kInf, Boundary{}, Boundary{}});
        return;
    }
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double r0 = q / a, r1 = c / q;
    if (r0 > r1) std::swap(r0, r1);
    if (a > 0.0) {
        if (r0 < r1) out.spans.push_back(Span{r0, r1, bd, bd});
    } else {
        out.spans.push_back(Span{-kInf, r0, Boundary{}, bd});
        out.spans.push_back(Span{r1, kInf, bd, Boundary{}});
    }
}

}  // namespace pov::trace
