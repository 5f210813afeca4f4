#pragma once
// Item 1: leaks through closed solids. Rays start at random points inside a closed solid
// (at least 1e-6 of its size away from the surface: closer than that, the double world
// coordinates at offset 1e6 and scale 1e-3 cannot say which side a point is on) in random
// directions, with tmin = 0. Counted per ray:
//   leak       - no crossing at all: the ray escapes the solid;
//   wrong_side - the first crossing is reported as an entry (the origin was taken as outside);
//   false_exit - the first crossing is farther than 1e-5 (object units; 100x the worst
//                coordinate rounding) from the true boundary, or (non-convex solids) the ray
//                left the solid before it (long double truth).
#include <atomic>
#include <cstdio>
#include <cstdlib>

#include "stress_common.hpp"

namespace stress {

struct LeakFigures {
    uint64_t rays = 0, leaks = 0, wrong_side = 0, false_exit = 0;
    uint64_t failures() const { return leaks + wrong_side + false_exit; }
};

inline LeakFigures run_leak_case(const SolidCase& sc, uint64_t rays, uint64_t seed, int threads,
                                 int rotations_per_placement = 4) {
    struct Job {
        Placement pl;
        std::unique_ptr<pov::Scene> scene;
        std::unique_ptr<pov::trace::RenderScene> rs;
        std::unique_ptr<InverseL> inv;
        pov::Transform tr;  // object space of the truth -> world
    };
    std::vector<Job> jobs;
    Rng rng(seed);
    for (double off : kOffsets())
        for (double s : kScales())
            for (int k = 0; k < rotations_per_placement; ++k) {
                Job j;
                j.pl = random_placement(rng, off, s);
                const pov::Transform tr = j.pl.transform();
                pov::Object o = sc.bake ? baked_mesh(tr) : sc.make();
                if (!sc.bake) o.transform = tr;
                j.inv = std::make_unique<InverseL>(tr);
                j.tr = tr;
                j.scene = std::make_unique<pov::Scene>(one_object_scene(std::move(o)));
                j.rs = std::make_unique<pov::trace::RenderScene>(*j.scene);
                jobs.push_back(std::move(j));
            }
    std::atomic<uint64_t> leaks{0}, wrong{0}, fexit{0};
    const std::size_t nj = jobs.size();
    parallel_for(std::size_t(rays), threads, [&](int tid, std::size_t b, std::size_t e) {
        Rng r(seed * 7919 + uint64_t(tid) * 104729 + 17);
        uint64_t l = 0, w = 0, f = 0;
        for (std::size_t i = b; i < e; ++i) {
            const Job& j = jobs[i % nj];
            const pov::Transform& tr = j.tr;
            Vec3 po;
            for (;;) {
                po = r.in_cube(sc.half);
                if (sc.inside(to_l(po), 1e-6L)) {
                    const Vec3 w0 = tr.point(po);
                    if (sc.inside(j.inv->point(w0), 5e-7L)) break;  // still inside after rounding
                }
            }
            pov::trace::Ray ray{tr.point(po), r.unit()};
            pov::trace::SurfaceHit h;
            if (!j.rs->closest_hit(ray, 0.0, 1e300, pov::trace::RayKind::Camera, h)) {
                ++l;
                continue;
            }
            if (h.entering) {
                ++w;
                continue;
            }
            // the exit point, checked in long double object space: within 1e-5 (object units)
            // of the true boundary, and (non-convex solids) the way there stays inside
            const V3L q = j.inv->point(ray.origin + h.t * ray.dir);
            const LD delta = 1e-5L;
            bool bad = !sc.inside(q, -delta) || sc.inside(q, delta);
            if (!bad && !sc.convex) {
                const V3L o = j.inv->point(ray.origin);
                for (LD a : {0.25L, 0.5L, 0.75L}) {
                    const V3L m{o.x + a * (q.x - o.x), o.y + a * (q.y - o.y), o.z + a * (q.z - o.z)};
                    if (!sc.inside(m, -delta)) bad = true;
                }
            }
            if (bad) {
                ++f;
                if (std::getenv("STRESS_DEBUG"))
                    std::printf("  false exit %s: scale %g offset %g t %.17g q %.12Lg %.12Lg %.12Lg\n", sc.name.c_str(),
                                j.pl.scale, glm::length(j.pl.offset), h.t, q.x, q.y, q.z);
            }
        }
        leaks += l;
        wrong += w;
        fexit += f;
    });
    LeakFigures out;
    out.rays = rays;
    out.leaks = leaks;
    out.wrong_side = wrong;
    out.false_exit = fexit;
    return out;
}

}  // namespace stress
