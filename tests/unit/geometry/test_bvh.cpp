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
