// Cylinders and cones in the canonical frame of ConeShape (see shapes.hpp).
#include <cmath>

#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

namespace {
// Real roots of a t^2 + b t + c = 0, stable form (no cancellation between -b and sqrt).
int solve_quadratic(double a, double b, double c, double& r0, double& r1) {
    if (a == 0.0) {
        if (b == 0.0) return 0;
        r0 = r1 = -c / b;
        return 1;
    }
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return 0;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    if (q == 0.0) {  // b == 0 and c == 0
        r0 = r1 = 0.0;
        return 1;
    }
    r0 = q / a;
    r1 = c / q;
    if (r0 > r1) std::swap(r0, r1);
    return 2;
}
}  // namespace

// The frustum is convex, so its span along a line runs from the smallest to the largest
// boundary crossing (side within 0 <= z <= 1, caps within their radius). Collecting
// candidates this way never needs special cases for rays parallel to the axis or through
// the rim. Open shapes report their side crossings as sheets instead.
void cone_hits(const ConeShape& s, const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi,
               Hits& out) {
    const double k = s.r1 - s.r0;
    const double ro = s.r0 + k * o.z;  // radius at the origin's height
    const double a = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
    const double b = 2.0 * (o.x * d.x + o.y * d.y - ro * k * d.z);
    const double c = o.x * o.x + o.y * o.y - ro * ro;
    double t[4];
    int part[4];
    int n = 0;
    double r0, r1;
    const int nr = solve_quadratic(a, b, c, r0, r1);
    for (int i = 0; i < nr; ++i) {
        const double tt = i == 0 ? r0 : r1;
        const double z = o.z + tt * d.z;
        // z >= 0 and <= 1 also rejects the mirrored nappe of the double cone (radius < 0)
        if (z >= 0.0 && z <= 1.0 && s.r0 + k * z >= 0.0) {
            t[n] = tt;
            part[n++] = 0;
        }
    }
    if (s.open) {
        if (n == 2 && t[0] > t[1]) {
            std::swap(t[0], t[1]);
            std::swap(part[0], part[1]);
        }
        for (int i = 0; i < n; ++i)
            if (t[i] >= wlo && t[i] <= whi) out.sheets.push_back(Sheet{t[i], Boundary{leaf, 0, false}});
        return;
    }
    if (d.z != 0.0) {
        for (int cap = 0; cap < 2; ++cap) {
            const double tt = (cap - o.z) / d.z;
            const double x = o.x + tt * d.x, y = o.y + tt * d.y;
            const double r = cap ? s.r1 : s.r0;
            if (x * x + y * y <= r * r) {
                t[n] = tt;
                part[n++] = 1 + cap;
            }
        }
    }
    if (n < 2) return;
    int lo = 0, hi = 0;
    for (int i = 1; i < n; ++i) {
        if (t[i] < t[lo]) lo = i;
        if (t[i] > t[hi]) hi = i;
    }
    if (!(t[lo] < t[hi])) return;
    out.spans.push_back(Span{t[lo], t[hi], Boundary{leaf, part[lo], false}, Boundary{leaf, part[hi], false}});
}

Vec3 cone_normal(const ConeShape& s, const Vec3& p, int part) {
    if (part == 1) return Vec3(0.0, 0.0, -1.0);
    if (part == 2) return Vec3(0.0, 0.0, 1.0);
    // gradient of x^2 + y^2 - (r0 + k z)^2
    const double k = s.r1 - s.r0;
    const double r = s.r0 + k * p.z;
    return Vec3(p.x, p.y, -r * k);
}

}  // namespace pov::trace
