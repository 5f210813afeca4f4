// The object BVH returns exactly what a brute-force loop over the solids finds.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

TEST_CASE("BVH closest hit equals brute force over 500 spheres plus unbounded solids", "[geometry][bvh]") {
    std::mt19937_64 rng(4242);
    std::uniform_real_distribution<double> u(-20.0, 20.0), rad(0.1, 2.0);
    Scene sc;
    std::vector<std::pair<Vec3, double>> spheres;
    for (int i = 0; i < 500; ++i) {
        const Vec3 c(u(rng), u(rng), u(rng));
        const double r = rad(rng);
        spheres.emplace_back(c, r);
        sc.objects.push_back(sphere(c, r));
    }
    // unbounded: a floor and an inverse sphere (a room) around everything
    sc.objects.push_back(object(Plane{Vec3(0, 1, 0), -25.0}));
    Object room = sphere(Vec3(0), 60.0);
    room.inverse = true;
    sc.objects.push_back(room);
    RenderScene rs(sc);
    CHECK(rs.solid_count() == 502);
    for (int k = 0; k < 2000; ++k) {
        const Vec3 o(u(rng), u(rng), u(rng));
        const Vec3 d = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
        // brute force: nearest sphere root > tmin, the floor y = -25, the room radius 60
        double best = pov::trace::kInf;
        for (const auto& [c, r] : spheres) {
            const Vec3 f = o - c;
            const double b = glm::dot(f, d), cc = glm::dot(f, f) - r * r, disc = b * b - cc;
            if (disc <= 0.0) continue;
            const double s = std::sqrt(disc);
            for (double t : {-b - s, -b + s})
                if (t > 1e-4 && t < best) best = t;
        }
        if (d.y < 0.0) best = std::min(best, (-25.0 - o.y) / d.y);
        {
            const double b = glm::dot(o, d), cc = glm::dot(o, o) - 3600.0;
            best = std::min(best, -b + std::sqrt(b * b - cc));
        }
        SurfaceHit h;
        REQUIRE(rs.closest_hit(Ray{o, d}, 1e-4, 1e7, RayKind::Camera, h));
        CHECK(h.t == Approx(best).epsilon(1e-9));
    }
}

TEST_CASE("scene bounds for min_extent / max_extent", "[geometry][bvh]") {
    Scene sc;
    sc.objects.push_back(sphere(Vec3(1, 2, 3), 0.5));
    sc.objects.push_back(object(Box{Vec3(-1), Vec3(0)}, Transform::translate(Vec3(0, 0, -2))));
    RenderScene rs(sc);
    Vec3 lo, hi;
    REQUIRE(rs.bounds(lo, hi));
    CHECK(lo.x == Approx(-1.0));
    CHECK(lo.z == Approx(-3.0));
    CHECK(hi.x == Approx(1.5));
    CHECK(hi.y == Approx(2.5));
    CHECK(hi.z == Approx(3.5));
    // a difference is bounded by its first operand; a plane makes the scene unbounded
    Scene s2;
    s2.objects.push_back(csg(CsgOp::Difference, {box(Vec3(-1), Vec3(1)), sphere(Vec3(0), 5)}));
    RenderScene r2(s2);
    REQUIRE(r2.bounds(lo, hi));
    CHECK(hi.x == Approx(1.0));
    s2.objects.push_back(object(Plane{Vec3(0, 1, 0), 0}));
    RenderScene r3(s2);
    CHECK_FALSE(r3.bounds(lo, hi));
}
