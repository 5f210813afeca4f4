// Ray directions of every non-planar projection, against the mapping formulas written out in
// docs/atmosphere.md, at hand-picked pixels.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "tracer/render/camera_rays.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
constexpr double kPi = std::numbers::pi;
Camera kind(Camera::Kind k, double angle = 90.0) {
    Camera c;  // right 1.33 x, up y, direction z
    c.kind = k;
    c.angle = angle;
    return c;
}
void check_dir(const Ray& r, const Vec3& expect) {
    const Vec3 e = glm::normalize(expect);
    CHECK(r.dir.x == Approx(e.x).margin(1e-12));
    CHECK(r.dir.y == Approx(e.y).margin(1e-12));
    CHECK(r.dir.z == Approx(e.z).margin(1e-12));
}
}  // namespace

TEST_CASE("fisheye: radius from the centre is the angle off the axis, none outside the circle") {
    Camera c = kind(Camera::Kind::Fisheye, 180.0);
    c.right = Vec3(1.0, 0, 0);  // square image
    CameraRays rays(c, 5, 5);
    Ray r;
    REQUIRE(rays.try_ray(2.0, 2.0, r));  // centre: straight ahead
    check_dir(r, Vec3(0, 0, 1));
    // Pixel (4, 2): x0 = 2 * 0.4 = 0.8, rad 0.8, phi 0 -> 0.8 * 90 degrees off the axis towards +x.
    REQUIRE(rays.try_ray(4.0, 2.0, r));
    const double th = 0.8 * 180.0 * kPi / 360.0;
    check_dir(r, Vec3(std::sin(th), 0.0, std::cos(th)));
    // Pixel (2, 0): y0 = 0.8 upwards.
    REQUIRE(rays.try_ray(2.0, 0.0, r));
    check_dir(r, Vec3(0.0, std::sin(th), std::cos(th)));
    // Corner: rad = 0.8 sqrt 2 > 1: no ray.
    CHECK_FALSE(rays.try_ray(4.0, 4.0, r));
}

TEST_CASE("ultra_wide_angle: sin of the scaled offsets, cos times cos along the axis") {
    Camera c = kind(Camera::Kind::UltraWideAngle, 120.0);
    c.right = Vec3(2.0, 0, 0);
    c.up = Vec3(0, 1.0, 0);
    CameraRays rays(c, 4, 2);
    Ray r;
    REQUIRE(rays.try_ray(3.0, 0.0, r));                                                    // x0 = 0.375, y0 = 0.25
    const double ax = 0.375 * 120.0 * kPi / 180.0, ay = 0.25 * 120.0 * 0.5 * kPi / 180.0;  // aspect |up|/|right|
    check_dir(r, Vec3(std::sin(ax), std::sin(ay), std::cos(ax) * std::cos(ay)));
}

TEST_CASE("panoramic: longitude from x over 180 degrees, tan of latitude") {
    Camera c = kind(Camera::Kind::Panoramic);
    c.right = Vec3(1.0, 0, 0);
    CameraRays rays(c, 4, 4);
    Ray r;
    REQUIRE(rays.try_ray(0.0, 1.0, r));  // u = (1 - 0.125) pi, y0 = 2 * 0.125 = 0.25 -> lat pi/8
    const double u = (1.0 - 0.125) * kPi, v = 0.25 * kPi / 2.0;
    check_dir(r, Vec3(std::cos(u), std::tan(v), std::sin(u)));
    CHECK(r.dir.x < 0.0);  // the left of the image looks towards -right
}

TEST_CASE("cylinder 1 and 2: an angle across one axis, straight along the other") {
    Camera c = kind(Camera::Kind::Cylinder1, 180.0);
    c.up = Vec3(0, 2.0, 0);
    CameraRays rays(c, 4, 2);
    Ray r;
    REQUIRE(rays.try_ray(3.0, 1.0, r));  // x0 = 0.375 -> 67.5 degrees; y0 = -0.25 * |up|
    const double a = 0.375 * kPi;
    check_dir(r, Vec3(std::sin(a), -0.25 * 2.0, std::cos(a)));
    CHECK(r.origin == Vec3(0.0));

    Camera c2 = kind(Camera::Kind::Cylinder2, 90.0);
    c2.right = Vec3(3.0, 0, 0);
    CameraRays rays2(c2, 4, 2);
    REQUIRE(rays2.try_ray(0.0, 0.0, r));  // x0 = -0.375 * |right|, y0 = 0.25 -> 22.5 degrees up
    const double b = 0.25 * kPi / 2.0;
    check_dir(r, Vec3(-0.375 * 3.0, std::sin(b), std::cos(b)));
}

TEST_CASE("cylinder 3 and 4: rays leave from a line, parallel along it") {
    Camera c = kind(Camera::Kind::Cylinder3, 180.0);
    c.location = Vec3(1, 2, 3);
    c.up = Vec3(0, 4.0, 0);
    CameraRays rays(c, 4, 2);
    REQUIRE(rays.moving_origin());
    Ray r;
    REQUIRE(rays.try_ray(0.0, 0.0, r));  // x0 = -0.375 -> -67.5 degrees; y0 = 0.25 * 4 along up
    check_dir(r, Vec3(std::sin(-0.375 * kPi), 0.0, std::cos(-0.375 * kPi)));
    CHECK(r.origin.y == Approx(2.0 + 1.0));
    CHECK(r.origin.x == Approx(1.0));

    Camera c4 = kind(Camera::Kind::Cylinder4, 90.0);
    c4.right = Vec3(2.0, 0, 0);
    CameraRays rays4(c4, 4, 2);
    REQUIRE(rays4.try_ray(3.0, 1.0, r));  // x0 = 0.375 * 2 along right; y0 = -0.25 -> -22.5 degrees
    check_dir(r, Vec3(0.0, std::sin(-kPi / 8.0), std::cos(-kPi / 8.0)));
    CHECK(r.origin.x == Approx(0.75));
}

TEST_CASE("spherical: latitude about right, then longitude about up") {
    Camera c = kind(Camera::Kind::Spherical);
    c.h_angle = 360.0;
    c.v_angle = 180.0;
    CameraRays rays(c, 8, 4);
    Ray r;
    // Pixel (6, 1): x0 = 0.3125 -> 112.5 degrees around; y0 = 0.125 -> 22.5 degrees up.
    REQUIRE(rays.try_ray(6.0, 1.0, r));
    const double lon = 0.3125 * 2.0 * kPi, lat = 0.125 * kPi;
    check_dir(r, Vec3(std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat)));
}

TEST_CASE("omnimax: the centre looks ahead, nothing below 45 degrees under the axis") {
    Camera c = kind(Camera::Kind::Omnimax);
    c.right = Vec3(1.0, 0, 0);
    CameraRays rays(c, 101, 101);
    Ray r;
    REQUIRE(rays.try_ray(50.0, 50.0, r));
    check_dir(r, Vec3(0, 0, 1));
    // Straight down at radius 1: 1.411269 - 0.09439 + 0.25674 = 1.573619 rad off the axis
    // (beyond 45 degrees below it): no ray. Straight up is seen.
    CHECK_FALSE(rays.try_ray(50.0, 100.0, r));
    REQUIRE(rays.try_ray(50.0, 0.0, r));
    const double rad = 2.0 * (0.5 - 0.5 / 101.0);
    const double th = 1.411269 * rad - 0.09439 * rad * rad * rad + 0.25674 * std::pow(rad, 5);
    check_dir(r, Vec3(0.0, std::sin(th), std::cos(th)));
}
