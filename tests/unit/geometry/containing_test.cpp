// RenderScene::containing (the media at a camera ray's origin) takes its candidates from the
// BVH: it must give exactly the solids whose volume holds the point, in solid order, as a
// test of every solid does.
#include <catch2/catch.hpp>

#include <random>

#include "scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;

TEST_CASE("containing: BVH candidates give the same solids as testing every one", "[containing]") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-10.0, 10.0), rad(0.3, 3.0);
    Scene sc;
    for (int i = 0; i < 300; ++i) {
        if (i % 3 == 0) sc.objects.push_back(geomtest::sphere(Vec3(u(rng), u(rng), u(rng)), rad(rng)));
        else {
            const Vec3 a(u(rng), u(rng), u(rng));
            sc.objects.push_back(geomtest::box(a, a + Vec3(rad(rng), rad(rng), rad(rng))));
        }
    }
    sc.objects.push_back(geomtest::object(Plane{Vec3(0, 1, 0), -2.0}));  // unbounded: y < -2
    RenderScene rs(sc);
    int nonempty = 0;
    for (int k = 0; k < 3000; ++k) {
        const Vec3 p(u(rng), u(rng), u(rng));
        std::vector<int> expect;
        // brute force from the shapes' own definitions
        for (std::size_t i = 0; i < sc.objects.size(); ++i) {
            const Object& o = sc.objects[i];
            bool in = false;
            if (const auto* s = std::get_if<Sphere>(&o.geometry)) in = glm::dot(p - s->center, p - s->center) < s->radius * s->radius;
            else if (const auto* b = std::get_if<Box>(&o.geometry))
                in = p.x >= b->corner1.x && p.y >= b->corner1.y && p.z >= b->corner1.z && p.x <= b->corner2.x &&
                     p.y <= b->corner2.y && p.z <= b->corner2.z;
            else in = p.y < -2.0;
            if (in) expect.push_back(int(i));
        }
        std::vector<int> got;
        for (const auto& c : rs.containing(p)) got.push_back(c.solid_id);
        CHECK(got == expect);
        nonempty += !expect.empty();
    }
    CHECK(nonempty > 1000);
}
