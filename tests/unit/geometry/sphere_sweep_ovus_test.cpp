// sphere_sweep and ovus (docs/shapes.md): crossings against analytic values and against a
// dense union of spheres, the spans against the inside test on random lines, and both in CSG.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "scene_helpers.hpp"
#include "tracer/geometry/shapes.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {

Object sweep_of(SweepSpline k, std::vector<Vec3> c, std::vector<double> r) {
    SphereSweep s;
    s.spline = k;
    s.centers = std::move(c);
    s.radii = std::move(r);
    return object(s);
}

// As in the other shape tests: between consecutive crossings a point is inside exactly when
// the crossing before it was an entry; normals point out where the ray enters.
int spans_agree_with_inside(const Object& o, double extent, unsigned seed, int lines = 300) {
    Scene sc;
    sc.objects.push_back(o);
    RenderScene rs(sc);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int hit_lines = 0;
    for (int k = 0; k < lines; ++k) {
        const Vec3 target(u(rng) * extent, u(rng) * extent, u(rng) * extent);
        Vec3 dir(u(rng), u(rng), u(rng));
        if (glm::length(dir) < 1e-3) continue;
        dir = glm::normalize(dir);
        const Ray r{target - 4.0 * extent * dir, dir};
        const auto h = crossings(rs, r, 0.0, 8.0 * extent);
        if (!h.empty()) ++hit_lines;
        bool inside = false;
        double t_prev = 0.0;
        for (std::size_t i = 0; i <= h.size(); ++i) {
            const double t_next = i < h.size() ? h[i].t : 8.0 * extent;
            if (t_next - t_prev > 1e-6) {
                INFO("line " << k << " gap " << i << " of " << h.size());
                CHECK(!rs.containing(r.origin + 0.5 * (t_prev + t_next) * r.dir).empty() == inside);
            }
            if (i < h.size()) {
                CHECK(h[i].entering == !inside);
                CHECK((glm::dot(h[i].geometric_normal, r.dir) < 0.0) == h[i].entering);
                inside = h[i].entering;
                t_prev = h[i].t;
            }
        }
        CHECK(!inside);
    }
    return hit_lines;
}

}  // namespace

TEST_CASE("sphere_sweep: a linear sweep of equal spheres is a capsule", "[geometry][sphere_sweep]") {
    const Object o = sweep_of(SweepSpline::Linear, {Vec3(-1, 0, 0), Vec3(1, 0, 0)}, {0.5, 0.5});
    const auto along = crossings_of(o, Ray{Vec3(-5, 0.2, 0), Vec3(1, 0, 0)});
    REQUIRE(along.size() == 2);
    const double cap = std::sqrt(0.25 - 0.04);
    CHECK(along[0].t == Approx(4.0 - cap).epsilon(1e-12));
    CHECK(along[1].t == Approx(6.0 + cap).epsilon(1e-12));
    const auto side = crossings_of(o, Ray{Vec3(0.3, -5, 0), Vec3(0, 1, 0)});
    REQUIRE(side.size() == 2);
    CHECK(side[0].t == Approx(4.5).epsilon(1e-12));
    CHECK(side[1].t == Approx(5.5).epsilon(1e-12));
    CHECK(side[0].normal.y == Approx(-1.0));
    CHECK(crossings_of(o, Ray{Vec3(0, 0.51, -5), Vec3(0, 0, 1)}).empty());
}

TEST_CASE("sphere_sweep: a linear sweep of growing spheres is a cone between two balls", "[geometry][sphere_sweep]") {
    // centres 0 and 2 on x, radii 0.5 and 1: the envelope is a cone tangent to both balls. Its
    // half-angle a has sin a = (1 - 0.5) / 2, and a line perpendicular to the axis at x meets
    // the cone at the distance (x + 2) tan a... from the apex at x = -2 (where the radius is 0)
    const Object o = sweep_of(SweepSpline::Linear, {Vec3(0, 0, 0), Vec3(2, 0, 0)}, {0.5, 1.0});
    const double sa = 0.25, ca = std::sqrt(1.0 - sa * sa);
    // the tangent circles lie at x = c - r sin a (towards the apex) for each ball
    const double x = 1.0;  // between the two tangent circles (x0 = -0.125, x1 = 1.75)
    const double rho = (x + 2.0) * sa / ca;
    const auto h = crossings_of(o, Ray{Vec3(x, -5, 0), Vec3(0, 1, 0)});
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(5.0 - rho).epsilon(1e-10));
    CHECK(h[1].t == Approx(5.0 + rho).epsilon(1e-10));
}

TEST_CASE("sphere_sweep: first crossings agree with a dense union of spheres", "[geometry][sphere_sweep]") {
    const std::vector<Vec3> c = {Vec3(-1.5, -0.5, 0), Vec3(-0.7, 0.8, 0.3), Vec3(0.2, -0.6, -0.2), Vec3(0.9, 0.7, 0.4),
                                 Vec3(1.5, -0.3, 0)};
    const std::vector<double> r = {0.3, 0.2, 0.35, 0.15, 0.3};
    for (SweepSpline k : {SweepSpline::Linear, SweepSpline::BSpline, SweepSpline::CatmullRom}) {
        const SphereSweepShape s = make_sphere_sweep(int(k), c, r);
        const Object o = sweep_of(k, c, r);
        Scene sc;
        sc.objects.push_back(o);
        RenderScene rs(sc);
        std::mt19937_64 rng(7 + int(k));
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        int hits = 0;
        for (int line = 0; line < 60; ++line) {
            const Vec3 target(1.5 * u(rng), u(rng), 0.5 * u(rng));
            const Vec3 dir = glm::normalize(Vec3(u(rng), u(rng), u(rng)) + Vec3(0, 0, 1.5));
            const Ray ray{target - 6.0 * dir, dir};
            // ground truth: the nearest entry into 40000 spheres along the segments
            double best = kInf;
            for (const SweepSegment& g : *s.segs)
                for (int i = 0; i <= 40000; ++i) {
                    const double w = i / 40000.0;
                    double t0, t1;
                    if (sphere_roots(SphereShape{g.center(w), std::abs(g.radius(w))}, ray.origin, ray.dir, t0, t1))
                        best = std::min(best, t0);
                }
            const auto h = crossings(rs, ray, 0.0, 100.0);
            INFO("spline " << int(k) << " line " << line);
            if (best == kInf) {
                CHECK(h.empty());
                continue;
            }
            REQUIRE(!h.empty());
            ++hits;
            CHECK(h[0].t == Approx(best).margin(1e-6));
        }
        CHECK(hits > 5);
    }
}

TEST_CASE("sphere_sweep: spans agree with the inside test for every spline", "[geometry][sphere_sweep]") {
    const std::vector<Vec3> c = {Vec3(-1.5, -0.5, 0), Vec3(-0.7, 0.8, 0.3), Vec3(0.2, -0.6, -0.2), Vec3(0.9, 0.7, 0.4),
                                 Vec3(1.5, -0.3, 0), Vec3(0.5, 0.2, -0.8)};
    const std::vector<double> r = {0.3, 0.5, 0.35, 0.15, 0.45, 0.2};
    CHECK(spans_agree_with_inside(sweep_of(SweepSpline::Linear, c, r), 1.8, 1) > 60);
    CHECK(spans_agree_with_inside(sweep_of(SweepSpline::BSpline, c, r), 1.8, 2) > 40);
    CHECK(spans_agree_with_inside(sweep_of(SweepSpline::CatmullRom, c, r), 1.8, 3) > 40);
}

TEST_CASE("ovus: POV-Ray's proportions, poles and waist", "[geometry][ovus]") {
    // bottom 1, top 0.6: the bottom pole at y = -1, the top pole at y = 1 + 0.6
    const Object o = object(Ovus{1.0, 0.6});
    const auto v = crossings_of(o, Ray{Vec3(0, -5, 0), Vec3(0, 1, 0)});
    REQUIRE(v.size() == 2);
    CHECK(v[0].t == Approx(4.0).epsilon(1e-12));
    CHECK(v[1].t == Approx(6.6).epsilon(1e-12));
    CHECK(v[0].normal.y == Approx(-1.0));
    // at y = 0 the bottom sphere is the widest part below the junction (the joining circle of
    // radius 2 is tangent to it there or above): radius 1
    const OvusShape s = make_ovus(1.0, 0.6);
    CHECK(s.rc == 2.0);
    CHECK(s.bottom_y < 0.0);  // the junction with the bottom sphere lies below its equator...
    // ...and the joining circle (centre (-h, v), radius 2) passes through it tangentially
    const double yb = s.bottom_y, rho_b = std::sqrt(1.0 - yb * yb);
    CHECK(std::hypot(rho_b + s.h, yb - s.v) == Approx(2.0).epsilon(1e-12));
    const double yt = s.top_y, rho_t = std::sqrt(0.36 - (yt - 1.0) * (yt - 1.0));
    CHECK(std::hypot(rho_t + s.h, yt - s.v) == Approx(2.0).epsilon(1e-12));
    // a horizontal line at the centre height of the joining circle meets the lemon's widest part
    const auto w = crossings_of(o, Ray{Vec3(-5, s.v, 0), Vec3(1, 0, 0)});
    REQUIRE(w.size() == 2);
    CHECK(w[0].t == Approx(5.0 - (2.0 - s.h)).epsilon(1e-10));
}

TEST_CASE("ovus: spans agree with the inside test, both proportions", "[geometry][ovus]") {
    CHECK(spans_agree_with_inside(object(Ovus{1.0, 0.6}), 1.6, 4) > 60);
    CHECK(spans_agree_with_inside(object(Ovus{0.6, 1.0}), 1.6, 5) > 60);
}

TEST_CASE("sphere_sweep and ovus in CSG: a box minus each", "[geometry][csg]") {
    const Object capsule = sweep_of(SweepSpline::Linear, {Vec3(-3, 0, 0), Vec3(3, 0, 0)}, {0.5, 0.5});
    const auto h = crossings_of(csg(CsgOp::Difference, {box(Vec3(-1), Vec3(1)), capsule}), Ray{Vec3(0, -5, 0.1), Vec3(0, 1, 0)});
    REQUIRE(h.size() == 4);
    const double half = std::sqrt(0.25 - 0.01);
    CHECK(h[1].t == Approx(5.0 - half).epsilon(1e-12));
    CHECK_FALSE(h[1].entering);
    CHECK(h[1].normal.y == Approx(1.0).margin(0.25));  // out of the result, into the hole
    CHECK(h[2].t == Approx(5.0 + half).epsilon(1e-12));
    CHECK(spans_agree_with_inside(csg(CsgOp::Difference, {box(Vec3(-1.2), Vec3(1.2)), object(Ovus{1.0, 0.7})}), 1.5, 6) > 60);
}
