#pragma once
// Item 3: accuracy of t, and grazing rays. Ground truth in __float128 (113-bit mantissa) from
// the exact double inputs of each ray: the sphere's roots by the stable quadratic, the
// torus' roots by sign changes of its quartic on a fine grid refined by bisection; grazing
// rays are classified by the exact distance of the double ray line to the surface.
#include <quadmath.h>

#include <algorithm>
#include <cstdio>

#include "stress_common.hpp"

namespace stress {

using Q = __float128;
struct V3Q {
    Q x, y, z;
};
inline V3Q to_q(const Vec3& v) { return {Q(v.x), Q(v.y), Q(v.z)}; }
inline Q dotq(const V3Q& a, const V3Q& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3Q subq(const V3Q& a, const V3Q& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

// Exact roots of |o + t d - c|^2 = r^2 (t0 <= t1); false if the line misses.
inline bool sphere_truth(const Vec3& o, const Vec3& d, const Vec3& c, double r, Q& t0, Q& t1) {
    const V3Q f = subq(to_q(o), to_q(c)), dq = to_q(d);
    const Q a = dotq(dq, dq), b = dotq(f, dq), cc = dotq(f, f) - Q(r) * Q(r);
    const Q disc = b * b - a * cc;
    if (disc <= 0) return false;
    const Q s = sqrtq(disc);
    const Q qv = b >= 0 ? -(b + s) : -(b - s);
    t0 = qv / a;
    t1 = cc / qv;
    if (t0 > t1) std::swap(t0, t1);
    return true;
}

// Roots of the torus quartic (major R, minor r, centred at c, axis y) along o + t d.
inline int torus_truth(const Vec3& o, const Vec3& d, const Vec3& c, double R, double r, Q* roots) {
    const V3Q p0 = subq(to_q(o), to_q(c)), dq = to_q(d);
    // re-centre on the closest approach to the centre (exact shift of the parameter)
    const Q a = dotq(dq, dq);
    const Q tc = -dotq(p0, dq) / a;
    const V3Q p{p0.x + tc * dq.x, p0.y + tc * dq.y, p0.z + tc * dq.z};
    const Q RR = Q(R), rr = Q(r);
    auto F = [&](Q s) {
        const Q x = p.x + s * dq.x, y = p.y + s * dq.y, z = p.z + s * dq.z;
        const Q g = x * x + y * y + z * z + RR * RR - rr * rr;
        return g * g - 4 * RR * RR * (x * x + z * z);
    };
    const Q bound = RR + rr;
    const Q h2 = (bound * bound - dotq(p, p)) / a;
    if (h2 <= 0) return 0;
    const Q h = sqrtq(h2) * Q(1.000001);
    const int n = 4000;
    int k = 0;
    Q prev_s = -h, prev_f = F(-h);
    for (int i = 1; i <= n && k < 4; ++i) {
        const Q s = -h + 2 * h * Q(i) / Q(n);
        const Q fs = F(s);
        if ((fs < 0) != (prev_f < 0)) {
            Q lo = prev_s, hi = s, flo = prev_f;
            for (int it = 0; it < 200 && hi - lo > 0; ++it) {
                const Q mid = (lo + hi) / 2;
                if (mid <= lo || mid >= hi) break;
                const Q fm = F(mid);
                if ((fm < 0) == (flo < 0)) lo = mid, flo = fm;
                else hi = mid;
            }
            roots[k++] = tc + (lo + hi) / 2;
        }
        prev_s = s;
        prev_f = fs;
    }
    return k;
}

// All crossings of a one-object scene along the ray with t > 0, sorted.
inline std::vector<double> crossing_ts(const pov::trace::RenderScene& rs, const pov::trace::Ray& ray) {
    std::vector<double> ts;
    rs.for_each_shadow_hit(ray, 0.0, 1e300, [&](const pov::trace::SurfaceHit& h) {
        ts.push_back(h.t);
        return true;
    });
    std::sort(ts.begin(), ts.end());
    return ts;
}

struct AccuracyFigures {
    double ratio = 0;          // D / r
    double max_rel_t = 0;      // max |t - T| / T over every crossing
    double max_err_over_r = 0; // max |t - T| / r
    uint64_t rays = 0, count_mismatch = 0;
};

// Random rays from near the origin at a solid at distance D = ratio * r (r = 1 for the sphere,
// R = 1, minor 0.25 for the torus), aimed at impact parameters up to 0.9 of the size.
inline AccuracyFigures t_accuracy(bool torus, double ratio, int rays, uint64_t seed, bool transformed) {
    Rng rng(seed);
    AccuracyFigures f;
    f.ratio = ratio;
    const double r = torus ? 0.25 : 1.0, R = 1.0;
    for (int i = 0; i < rays; ++i) {
        const Vec3 o = rng.in_cube(1.0);
        const double D = ratio * (torus ? R : r);
        const Vec3 c = o + D * rng.unit();
        pov::Object obj_;
        if (torus) {
            obj_ = obj(pov::Torus{R, r, false});
            obj_.transform = pov::Transform::translate(c);
        } else if (transformed) {
            obj_ = obj(pov::Sphere{Vec3(0), 1.0});
            obj_.transform = pov::Transform::scale(Vec3(r)).then(pov::Transform::translate(c));
        } else {
            obj_ = obj(pov::Sphere{c, r});
        }
        // aim: a random point of the solid (torus: on its tube centre circle, within 0.9 r)
        Vec3 target;
        if (torus) {
            const double ph = rng.uniform(0.0, 6.283185307179586);
            target = c + Vec3(R * std::cos(ph), 0.0, R * std::sin(ph)) + 0.9 * r * rng.uniform() * rng.unit();
        } else {
            target = c + 0.9 * r * std::cbrt(rng.uniform()) * rng.unit();
        }
        const Vec3 d = glm::normalize(target - o);
        pov::Scene sc = one_object_scene(obj_);
        pov::trace::RenderScene rs(sc);
        const std::vector<double> got = crossing_ts(rs, pov::trace::Ray{o, d});
        Q truth[4];
        int nt = 0;
        if (torus) {
            nt = torus_truth(o, d, c, R, r, truth);
        } else if (sphere_truth(o, d, c, r, truth[0], truth[1])) {
            nt = 2;
        }
        // only crossings ahead of the origin
        int k0 = 0;
        while (k0 < nt && truth[k0] <= 0) ++k0;
        ++f.rays;
        if (int(got.size()) != nt - k0) {
            ++f.count_mismatch;
            continue;
        }
        for (std::size_t k = 0; k < got.size(); ++k) {
            const Q T = truth[k0 + int(k)];
            const double e = double(fabsq(Q(got[k]) - T));
            f.max_rel_t = std::max(f.max_rel_t, e / double(T));
            f.max_err_over_r = std::max(f.max_err_over_r, e / r);
        }
    }
    return f;
}

struct GrazingFigures {
    double delta = 0;
    uint64_t rays = 0, false_hits = 0, false_misses = 0;
};

// Sphere: rays with impact parameter r(1 - delta) (should hit) and r(1 + delta) (should
// miss), the truth decided by the exact impact parameter of the double ray.
// Torus (R = 1, r = 0.25): lines in the equatorial plane at distance R + r(1 -+ delta) from
// the axis, and lines over the axis at height r(1 -+ delta); truth exact from the double ray.
inline GrazingFigures grazing(bool torus, double delta, int rays, uint64_t seed) {
    Rng rng(seed);
    GrazingFigures g;
    g.delta = delta;
    for (int i = 0; i < rays; ++i) {
        const bool inner = (i & 1) == 0;
        const double sgn = inner ? -1.0 : 1.0;
        const double D = rng.log_uniform(2.0, 1e4);
        bool truth_hit, got_hit;
        if (!torus) {
            const double r = rng.log_uniform(1e-3, 1e3);
            const Vec3 o = rng.in_cube(1.0);
            const Vec3 u = rng.unit();
            const Vec3 c = o + D * r * u;
            Vec3 w = glm::normalize(glm::cross(u, rng.unit()));
            const double b = r * (1.0 + sgn * delta);
            // the direction reaching the tangent-distance b at the centre's depth
            const Vec3 d = glm::normalize((D * r) * u + b * w);
            // exact impact parameter of the double line
            const V3Q f = subq(to_q(c), to_q(o)), dq = to_q(d);
            const Q a = dotq(dq, dq), fd = dotq(f, dq);
            const Q l2 = dotq(f, f) - fd * fd / a;
            truth_hit = l2 < Q(r) * Q(r) && fd > 0;
            pov::Scene sc = one_object_scene(obj(pov::Sphere{c, r}));
            pov::trace::RenderScene rs(sc);
            got_hit = !crossing_ts(rs, pov::trace::Ray{o, d}).empty();
        } else {
            const double R = 1.0, r = 0.25;
            const double th = rng.uniform(0.0, 6.283185307179586);
            const Vec3 u(std::cos(th), 0.0, std::sin(th)), w(-std::sin(th), 0.0, std::cos(th));
            const bool top = (i & 2) != 0;
            Vec3 o;
            if (!top) {
                const double z0 = R + r * (1.0 + sgn * delta);
                o = -D * u + z0 * w;
                // exact distance of the double line from the y axis (all y = 0)
                const Q cx = Q(o.x) * Q(u.z) - Q(o.z) * Q(u.x);
                truth_hit = cx * cx < (Q(R) + Q(r)) * (Q(R) + Q(r)) * (Q(u.x) * Q(u.x) + Q(u.z) * Q(u.z));
            } else {
                const double y0 = r * (1.0 + sgn * delta);
                o = -D * u + Vec3(0.0, y0, 0.0);
                truth_hit = std::abs(y0) < r;
            }
            pov::Scene sc = one_object_scene(obj(pov::Torus{R, r, false}));
            pov::trace::RenderScene rs(sc);
            got_hit = !crossing_ts(rs, pov::trace::Ray{o, u}).empty();
        }
        ++g.rays;
        if (got_hit && !truth_hit) ++g.false_hits;
        if (!got_hit && truth_hit) ++g.false_misses;
    }
    return g;
}

}  // namespace stress
