#pragma once
// The chord of a ray through the upright cylinder r <= rmax, ymin <= y <= ymax that bounds a
// surface of revolution (sor, lathe), a little enlarged (1e-9 of the shape's size) so that no
// crossing on its wall is lost to rounding.
#include <algorithm>
#include <cmath>

#include "scene/math.hpp"

namespace pov::trace {

// [lo, hi] of the ray o + t d inside the cylinder; false if it misses.
inline bool upright_cylinder_chord(const Vec3& o, const Vec3& d, double ymin, double ymax, double rmax, double& lo,
                                   double& hi) {
    lo = -INFINITY;
    hi = INFINITY;
    const double pad = 1e-9 * (rmax + std::abs(ymax) + std::abs(ymin) + 1.0);
    if (d.y != 0.0) {
        double s0 = (ymin - pad - o.y) / d.y, s1 = (ymax + pad - o.y) / d.y;
        if (s0 > s1) std::swap(s0, s1);
        lo = s0;
        hi = s1;
    } else if (o.y < ymin - pad || o.y > ymax + pad) {
        return false;
    }
    const double a2 = d.x * d.x + d.z * d.z;
    const double b2 = o.x * d.x + o.z * d.z, c2 = o.x * o.x + o.z * o.z;
    const double R = rmax * (1.0 + 1e-9) + pad;
    if (a2 > 0.0) {
        const double disc = b2 * b2 - a2 * (c2 - R * R);
        if (!(disc >= 0.0)) return false;
        const double h = std::sqrt(disc);
        lo = std::max(lo, (-b2 - h) / a2);
        hi = std::min(hi, (-b2 + h) / a2);
    } else if (c2 > R * R) {
        return false;
    }
    return lo < hi && std::isfinite(lo) && std::isfinite(hi);
}

}  // namespace pov::trace
