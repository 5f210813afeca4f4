#include <catch2/catch.hpp>

#include <cmath>

#include "helpers.hpp"
#include "scene/camera.hpp"

using namespace test_parser;
using pov::Vec3;

namespace {
void check_vec(const Vec3& a, const Vec3& b) {
    CHECK(a.x == Approx(b.x).margin(1e-9));
    CHECK(a.y == Approx(b.y).margin(1e-9));
    CHECK(a.z == Approx(b.z).margin(1e-9));
}
}  // namespace

TEST_CASE("camera defaults are POV-Ray's", "[camera]") {
    const pov::Camera c = pov::camera_from_spec(pov::CameraSpec{});
    check_vec(c.location, Vec3(0));
    check_vec(c.direction, Vec3(0, 0, 1));
    check_vec(c.up, Vec3(0, 1, 0));
    check_vec(c.right, Vec3(1.33, 0, 0));
}

TEST_CASE("look_at builds the frame from sky", "[camera]") {
    auto p = parse("camera { location <0, 0, -5> look_at <5, 0, -5> }");
    const auto& c = p.scene.camera;
    // direction turns to +x keeping length 1; right = sky x dir = y x x = -z, length 1.33
    check_vec(c.direction, Vec3(1, 0, 0));
    check_vec(c.right, Vec3(0, 0, -1.33));
    check_vec(c.up, Vec3(0, 1, 0));
    check_vec(c.location, Vec3(0, 0, -5));
}

TEST_CASE("angle sets the direction length from right", "[camera]") {
    auto p = parse("camera { right x * 2 angle 90 location 0 look_at z }");
    // |D| = |R| / (2 tan(45 deg)) = 1
    CHECK(glm::length(p.scene.camera.direction) == Approx(1.0));
    auto q = parse("camera { angle 60 }");  // written order does not matter: right 1.33 default
    CHECK(glm::length(q.scene.camera.direction) == Approx(1.33 / (2 * std::tan(M_PI / 6))));
}

TEST_CASE("negative right as Blender writes it stays left-handed", "[camera]") {
    auto p = parse("camera { location <0,0,0> look_at <0,0,-1> right <-1.7777777777777777,0,0> up <0,1,0> angle 39.597752 }");
    const auto& c = p.scene.camera;
    const double dlen = 1.7777777777777777 / (2 * std::tan(39.597752 * M_PI / 360));
    // handedness (up x dir).right = (y x z).(-1.78 x) < 0, so right = -normalize(sky x D)*|R|
    // with D = -z: sky x D = y x -z = -x, so right = +1.78 x
    check_vec(c.direction, Vec3(0, 0, -dlen));
    check_vec(c.right, Vec3(1.7777777777777777, 0, 0));
    check_vec(c.up, Vec3(0, 1, 0));
}

TEST_CASE("camera transforms apply after look_at", "[camera]") {
    auto p = parse("camera { location <0, 0, -1> look_at 0 rotate <0, 90, 0> translate <1, 2, 3> }");
    const auto& c = p.scene.camera;
    // location (0,0,-1) rotated 90 about y -> (-1,0,0), then translated
    check_vec(c.location, Vec3(0, 2, 3));
    check_vec(c.direction, Vec3(1, 0, 0));
    check_vec(c.right, Vec3(0, 0, -1.33));
}

TEST_CASE("orthographic cameras", "[camera]") {
    // `angle` without a value: right and up scaled to the perspective image area at look_at
    auto p = parse("camera { orthographic location <0, 0, -10> look_at 0 right 4*x up 3*y angle }");
    check_vec(p.scene.camera.right, Vec3(40, 0, 0));
    check_vec(p.scene.camera.up, Vec3(0, 30, 0));
    CHECK(p.scene.camera.kind == pov::Camera::Kind::Orthographic);
    // right/up given, no angle: kept as written
    auto q = parse("camera { orthographic location <0, 0, -10> look_at 0 right 4*x up 3*y }");
    check_vec(q.scene.camera.right, Vec3(4, 0, 0));
    check_vec(q.scene.camera.up, Vec3(0, 3, 0));
}

TEST_CASE("focal blur settings", "[camera]") {
    auto p = parse("camera { location <0, 0, -5> look_at 0 aperture 0.5 blur_samples 8 64 focal_point <0, 0, 3> confidence 0.95 variance 1/128 }");
    const auto& c = p.scene.camera;
    CHECK(c.aperture == 0.5);
    CHECK(c.blur_samples_min == 8);
    CHECK(c.blur_samples_max == 64);
    check_vec(c.focal_point, Vec3(0, 0, 3));
    CHECK(c.confidence == 0.95);
    CHECK(c.variance == Approx(1.0 / 128));
    CHECK(c.focal_blur());
    auto q = parse("camera { aperture 0.5 blur_samples 20 }");
    CHECK(q.scene.camera.blur_samples_max == 20);
    CHECK(q.scene.camera.blur_samples_min == 0);
}
