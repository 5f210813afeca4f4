// Camera ray directions for known pixels, derived by hand from docs/povray-3.7.md §5.
#include <catch2/catch.hpp>

#include "tracer/render/camera_rays.hpp"

using namespace pov;
using namespace pov::trace;

TEST_CASE("perspective: pixel centres map to x0 = (x+1/2)/W - 1/2, y0 = 1/2 - (y+1/2)/H") {
    Camera cam;  // location 0, direction z, up y, right 1.33 x
    CameraRays rays(cam, 4, 2);
    // Pixel (0, 0): x0 = -0.375, y0 = 0.25 -> dir ~ (-0.375*1.33, 0.25, 1)
    const Ray r = rays.ray(0.0, 0.0);
    const Vec3 expect = glm::normalize(Vec3(-0.49875, 0.25, 1.0));
    CHECK(r.dir.x == Approx(expect.x));
    CHECK(r.dir.y == Approx(expect.y));
    CHECK(r.dir.z == Approx(expect.z));
    CHECK(r.origin == Vec3(0.0));
    // Pixel (3, 1): x0 = 0.375, y0 = -0.25 (row 0 is the top)
    const Ray r2 = rays.ray(3.0, 1.0);
    CHECK(r2.dir.x == Approx(-expect.x));
    CHECK(r2.dir.y == Approx(-expect.y));
    // The image-plane corner (x, y) = (-0.5, -0.5) is the top-left corner of the frame.
    CHECK(rays.plane_offset(-0.5, -0.5).x == Approx(-0.5));
    CHECK(rays.plane_offset(-0.5, -0.5).y == Approx(0.5));
}

TEST_CASE("perspective honours a negative right vector (mirrored image)") {
    Camera cam;
    cam.right = Vec3(-1.0, 0.0, 0.0);
    CameraRays rays(cam, 2, 2);
    CHECK(rays.ray(0.0, 0.0).dir.x > 0.0);  // left pixel looks towards +x
}

TEST_CASE("orthographic: parallel rays from the image plane") {
    Camera cam;
    cam.kind = Camera::Kind::Orthographic;
    cam.location = Vec3(1.0, 2.0, -5.0);
    cam.right = Vec3(4.0, 0.0, 0.0);
    cam.up = Vec3(0.0, 2.0, 0.0);
    cam.direction = Vec3(0.0, 0.0, 3.0);
    CameraRays rays(cam, 4, 2);
    const Ray r = rays.ray(0.0, 1.0);  // x0 = -0.375, y0 = -0.25
    CHECK(r.origin.x == Approx(1.0 - 1.5));
    CHECK(r.origin.y == Approx(2.0 - 0.5));
    CHECK(r.origin.z == Approx(-5.0));
    CHECK(r.dir == Vec3(0.0, 0.0, 1.0));
}

TEST_CASE("focal blur: every aperture ray passes through the focal-plane point") {
    Camera cam;
    cam.aperture = 0.5;
    cam.blur_samples_min = 4;
    cam.blur_samples_max = 19;
    cam.focal_point = Vec3(0.0, 0.0, 4.0);
    CameraRays rays(cam, 8, 8);
    REQUIRE(rays.focal_blur());
    const Ray pin = rays.ray(2.0, 5.0);
    // Pinhole ray point at the focal distance along the unnormalised direction.
    const Vec2 o = rays.plane_offset(2.0, 5.0);
    const Vec3 target = cam.location + 4.0 * (cam.direction + o.x * cam.right + o.y * cam.up);
    for (int i = 0; i < 19; ++i) {
        const Ray r = rays.blur_ray(2.0, 5.0, i, 0.3, -0.2);
        const double t = (target.z - r.origin.z) / r.dir.z;
        const Vec3 hit = r.origin + t * r.dir;
        CHECK(hit.x == Approx(target.x).margin(1e-9));
        CHECK(hit.y == Approx(target.y).margin(1e-9));
        CHECK(glm::length(r.origin - cam.location) <= 0.5);
    }
    CHECK(glm::dot(pin.dir, glm::normalize(target)) == Approx(1.0));
}

TEST_CASE("chi-square inverse matches tabulated quantiles") {
    // P(chi2_1 > 2.7055) = 0.1, P(chi2_10 > 15.987) = 0.1, P(chi2_4 > 9.4877) = 0.05
    CHECK(chi_square_inverse_upper(1, 0.1) == Approx(2.7055).epsilon(1e-4));
    CHECK(chi_square_inverse_upper(10, 0.1) == Approx(15.987).epsilon(1e-4));
    CHECK(chi_square_inverse_upper(4, 0.05) == Approx(9.4877).epsilon(1e-4));
}
