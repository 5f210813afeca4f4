// Coincident surfaces of different top-level solids (RenderScene::closest_hit): a surface the
// ray enters beats a surface it leaves; among the same kind the first-written solid wins.
// Expected winners follow from that rule and the scene layout, worked out by hand.
#include <catch2/catch.hpp>

#include "scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {
Scene water_on_floor(bool floor_first) {
    // water box whose bottom face lies on the floor plane y = -2
    Scene sc;
    Object water = box(Vec3(-10, -2, -10), Vec3(10, 1, 10));
    Object floor = object(Plane{Vec3(0, 1, 0), -2.0});
    if (floor_first) {
        sc.objects.push_back(floor);
        sc.objects.push_back(water);
    } else {
        sc.objects.push_back(water);
        sc.objects.push_back(floor);
    }
    return sc;
}
}  // namespace

TEST_CASE("a ray leaving water onto a coincident floor hits the floor, in either order", "[geometry][scene]") {
    for (bool floor_first : {false, true}) {
        const Scene sc = water_on_floor(floor_first);
        RenderScene rs(sc);
        const int floor_id = floor_first ? 0 : 1;
        SurfaceHit h;
        // from inside the water straight down, and slanted
        for (const Vec3 d : {Vec3(0, -1, 0), Vec3(0.3, -1, 0.2)}) {
            REQUIRE(rs.closest_hit(ray(Vec3(0.25, 0.5, -3), d), 1e-4, 1e7, RayKind::Camera, h));
            CHECK(h.solid_id == floor_id);
            CHECK(h.entering);
            CHECK(h.point.y == Approx(-2.0));
            CHECK(h.normal.y == Approx(1.0));
        }
    }
}

TEST_CASE("coincident entries of two solids: the first-written one wins", "[geometry][scene]") {
    // two boxes sharing their -z face, seen from outside: both are entered at t = 4
    Scene sc;
    sc.objects.push_back(box(Vec3(-1, -1, 4), Vec3(1, 1, 5)));
    sc.objects.push_back(box(Vec3(-2, -2, 4), Vec3(2, 2, 6)));
    RenderScene rs(sc);
    SurfaceHit h;
    REQUIRE(rs.closest_hit(ray(Vec3(0.1, 0.2, 0), Vec3(0, 0, 1)), 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(4.0));
    CHECK(h.solid_id == 0);
    CHECK(h.entering);
}
