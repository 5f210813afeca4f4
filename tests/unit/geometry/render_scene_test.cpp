#include <catch2/catch.hpp>

#include "scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

TEST_CASE("sphere: first hit, normal, entering", "[geometry][scene]") {
    Scene sc;
    sc.objects.push_back(sphere(Vec3(0, 0, 5), 1.0));
    RenderScene rs(sc);
    SurfaceHit h;
    REQUIRE(rs.closest_hit(ray(Vec3(0), Vec3(0, 0, 1)), 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(4.0).epsilon(1e-14));
    CHECK(h.normal.z == Approx(-1.0));
    CHECK(h.entering);
    CHECK(h.solid_id == 0);
    REQUIRE(h.info);
    REQUIRE(h.info->texture);
    REQUIRE(h.info->interior);
    // from the hit point onward: the exit at t = 2 further, entering = false, normal +z
    SurfaceHit h2;
    REQUIRE(rs.closest_hit(Ray{h.point, Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Refracted, h2));
    CHECK(h2.t == Approx(2.0));
    CHECK_FALSE(h2.entering);
    CHECK(h2.normal.z == Approx(1.0));
}

TEST_CASE("camera inside a glass sphere: first crossing exits", "[geometry][scene]") {
    Scene sc;
    sc.objects.push_back(sphere(Vec3(0), 10.0));
    RenderScene rs(sc);
    SurfaceHit h;
    REQUIRE(rs.closest_hit(ray(Vec3(1, 2, 3), Vec3(1, 0, 0)), 1e-4, 1e7, RayKind::Camera, h));
    CHECK_FALSE(h.entering);
    CHECK(h.t == Approx(std::sqrt(100.0 - 13.0) - 1.0));
    auto in = rs.containing(Vec3(1, 2, 3));
    REQUIRE(in.size() == 1);
    CHECK(in[0].solid_id == 0);
    CHECK(rs.containing(Vec3(11, 0, 0)).empty());
}
