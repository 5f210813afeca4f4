#pragma once
// Item 2: re-intersection from hit points, with the rule the integrator uses (POV-Ray's):
// secondary rays start exactly at the hit point and accept crossings beyond
// kMinIsectDepth = 1e-4 (reflected, refracted) or kShadowTolerance = 1e-3 (shadow rays).
// Solids of item 1, centre offsets log-uniform in 1e-6 .. 1e6, scale log-uniform in
// 1e-2 .. 1e2, random rotation. From each camera-ray hit (an entry):
//   reflected ray (outside): a first crossing that is an exit of the solid = false self-hit;
//   refracted ray (ior 1.5, inside): the first crossing must be an exit of the solid; an
//     entry first = false self-hit, nothing = missed exit (the exit was closer than tmin);
//   shadow ray (outside, random direction of the outer hemisphere): first crossing an exit = self-hit.
// A wrong-side first crossing counts as a false self-hit only if the long double truth says
// the way to it does not lie on the claimed side; otherwise a real crossing closer than the
// fixed tmin was skipped (a tolerance skip: the converse failure, reported, not bounded).
// The converse: boxes A and B with parallel faces a gap g apart at distance |p| from the
// origin; a ray leaving A must then hit B (entering). Reported: the smallest g (relative to
// |p|) for which every one of the trials does.
#include <cstdio>

#include "stress_common.hpp"
#include "tracer/render/constants.hpp"

namespace stress {

struct ReintersectFigures {
    uint64_t hits = 0, reflected_self = 0, refracted_self = 0, refracted_missed = 0, shadow_self = 0;
    uint64_t tolerance_skips = 0;  // a real crossing closer than tmin was skipped (truth agrees with the side)
};

inline ReintersectFigures reintersect_case(const SolidCase& sc, int trials, uint64_t seed) {
    using namespace pov::trace;
    Rng rng(seed);
    ReintersectFigures f;
    for (int i = 0; i < trials; ++i) {
        const Placement pl = random_placement(rng, rng.log_uniform(1e-6, 1e6), rng.log_uniform(1e-2, 1e2));
        const pov::Transform tr = pl.transform();
        pov::Object o = sc.make();
        o.transform = tr;
        pov::Scene scene = one_object_scene(std::move(o));
        RenderScene rs(scene);
        const InverseL inv(tr);
        // whether the segment from a spawn point to its first crossing really lies inside
        auto mid_inside = [&](const Vec3& a, const Vec3& dir, double t) {
            return sc.inside(inv.point(a + 0.5 * t * dir), 0.0L);
        };
        for (int k = 0; k < 8; ++k) {
            Vec3 target;
            do target = rng.in_cube(sc.half);
            while (!sc.inside(to_l(target), 0.0L));
            const Vec3 from = tr.point(3.0 * sc.half * rng.unit());
            const Ray cam{from, glm::normalize(tr.point(target) - from)};
            SurfaceHit h;
            if (!rs.closest_hit(cam, kMinIsectDepth, kMaxDistance, RayKind::Camera, h) || !h.entering) continue;
            ++f.hits;
            const Vec3 n = h.geometric_normal;  // outward
            const double c = -glm::dot(cam.dir, n);
            if (c <= 0.0) continue;
            // reflected
            const Vec3 rd = glm::normalize(cam.dir + 2.0 * c * n);
            SurfaceHit h2;
            if (rs.closest_hit(Ray{h.point, rd}, kMinIsectDepth, kMaxDistance, RayKind::Reflected, h2) && !h2.entering)
                ++(mid_inside(h.point, rd, h2.t) ? f.tolerance_skips : f.reflected_self);
            // refracted, eta = 1 / 1.5
            const double eta = 1.0 / 1.5, k2 = 1.0 - eta * eta * (1.0 - c * c);
            const Vec3 td = glm::normalize(eta * cam.dir + (eta * c - std::sqrt(k2)) * n);
            if (!rs.closest_hit(Ray{h.point, td}, kMinIsectDepth, kMaxDistance, RayKind::Refracted, h2)) ++f.refracted_missed;
            else if (h2.entering) ++(mid_inside(h.point, td, h2.t) ? f.refracted_self : f.tolerance_skips);
            // shadow ray into the outer hemisphere
            Vec3 sd = rng.unit();
            if (glm::dot(sd, n) < 0.0) sd = -sd;
            double first = 1e300;
            bool first_exit = false;
            rs.for_each_shadow_hit(Ray{h.point, sd}, kShadowTolerance, kMaxDistance, [&](const SurfaceHit& s) {
                if (s.t < first) first = s.t, first_exit = !s.entering;
                return true;
            });
            if (first_exit) ++(mid_inside(h.point, sd, first) ? f.tolerance_skips : f.shadow_self);
        }
    }
    return f;
}

// Smallest relative gap g / |p| (of 10^-1 .. 10^-16) at which every trial ray leaving box A
// through its face at distance |p| from the origin then hits box B first.
inline double smallest_gap(double p, int trials, uint64_t seed) {
    using namespace pov::trace;
    double best = -1.0;
    Rng rng(seed);
    for (int k = 1; k <= 16; ++k) {
        const double g = std::pow(10.0, -k) * p;
        const double L = 0.1 * std::max(1.0, p);
        pov::Scene scene;
        scene.objects.push_back(box(Vec3(p - L, -L, -L), Vec3(p, L, L)));
        scene.objects.push_back(box(Vec3(p + g, -L, -L), Vec3(p + g + L, L, L)));
        RenderScene rs(scene);
        bool all = true;
        for (int i = 0; i < trials && all; ++i) {
            const Vec3 o(p - 0.5 * L, rng.uniform(-0.1, 0.1) * L, rng.uniform(-0.1, 0.1) * L);
            const Vec3 d = glm::normalize(Vec3(1.0, rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)));
            SurfaceHit h, h2;
            if (!rs.closest_hit(Ray{o, d}, kMinIsectDepth, kMaxDistance, RayKind::Camera, h) || h.entering) {
                all = false;
                break;
            }
            if (!rs.closest_hit(Ray{h.point, d}, kMinIsectDepth, kMaxDistance, RayKind::Refracted, h2) ||
                !h2.entering || h2.solid_id != 1 || std::abs(h2.point.x - (p + g)) > 0.5 * g + 1e-15 * p)
                all = false;
        }
        if (!all) break;
        best = g / p;
    }
    return best;  // -1: not even g = 0.1 |p|
}

}  // namespace stress
