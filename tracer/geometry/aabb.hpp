#pragma once
// Axis-aligned boxes for bounding (world or object space). An infinite side is +-inf.
#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/math.hpp"

namespace pov::trace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct AABB {
    Vec3 lo{kInf}, hi{-kInf};

    static AABB everything() { return {Vec3(-kInf), Vec3(kInf)}; }
    bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
    bool infinite() const {
        for (int i = 0; i < 3; ++i)
            if (std::isinf(lo[i]) || std::isinf(hi[i])) return true;
        return false;
    }
    void extend(const Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void extend(const AABB& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    Vec3 center() const { return (lo + hi) * 0.5; }
    double area() const {
        const Vec3 e = glm::max(hi - lo, Vec3(0.0));
        return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
};

inline AABB intersect(const AABB& a, const AABB& b) { return {glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)}; }
inline AABB unite(const AABB& a, const AABB& b) { return {glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)}; }

// The world box of an object-space box under an affine map (all 8 corners; infinite stays infinite).
AABB transform_box(const AABB& b, const Transform& t);

// Slightly enlarged so that rounding in the slab test never culls a real hit.
inline AABB padded(const AABB& b) {
    AABB r = b;
    for (int i = 0; i < 3; ++i) {
        const double e = 1e-9 * std::max({1.0, std::abs(b.lo[i]), std::abs(b.hi[i])});
        r.lo[i] -= e;
        r.hi[i] += e;
    }
    return r;
}

// Per-ray data for slab tests. Zero direction components become a tiny value so the
// reciprocal stays finite-signed and (lo - o) * inv is never 0 * inf = NaN.
struct RaySlab {
    Vec3 o, inv;
    RaySlab(const Vec3& origin, const Vec3& dir) : o(origin) {
        for (int i = 0; i < 3; ++i) {
            const double d = dir[i] == 0.0 ? 1e-300 : dir[i];
            inv[i] = 1.0 / d;
        }
    }
    // Entry distance of [tlo, thi] into the box, or +inf if the ray segment misses it.
    double enter(const AABB& b, double tlo, double thi) const {
        for (int i = 0; i < 3; ++i) {
            double t1 = (b.lo[i] - o[i]) * inv[i];
            double t2 = (b.hi[i] - o[i]) * inv[i];
            if (t1 > t2) std::swap(t1, t2);
            // NaN only for an infinite box side with a tiny direction: no constraint then
            if (t1 > tlo) tlo = t1;
            if (t2 < thi) thi = t2;
        }
        return tlo <= thi ? tlo : kInf;
    }
};

}  // namespace pov::trace
