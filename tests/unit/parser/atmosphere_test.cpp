// Reading sky_sphere, fog, rainbow and the camera types: the values POV-Ray 3.7 stores
// (docs/atmosphere.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "helpers.hpp"

using namespace pov;
namespace tp = test_parser;

TEST_CASE("fog: defaults, colour, up turned by rotate and normalised, several fogs") {
    const auto p = tp::parse(R"(
        fog { distance 5 color rgbf <0.1, 0.2, 0.3, 0.4> }
        fog { fog_type 2 distance 3 fog_alt 0.5 fog_offset 1 up <0, 2, 0> rotate <0, 0, 90>
              turbulence 0.3 octaves 12 turb_depth 0.2 }
    )");
    REQUIRE(p.scene.atmosphere.fogs.size() == 2);
    const Fog& a = p.scene.atmosphere.fogs[0];
    CHECK(a.type == 1);
    CHECK(a.distance == 5.0);
    CHECK(a.color.filter == Approx(0.4));
    CHECK_FALSE(a.turbulent);
    const Fog& b = p.scene.atmosphere.fogs[1];
    CHECK(b.type == 2);
    CHECK(b.alt == 0.5);
    CHECK(b.offset == 1.0);
    CHECK(b.up.x == Approx(-1.0));
    CHECK(b.up.y == Approx(0.0).margin(1e-12));
    CHECK(b.turbulent);
    CHECK(b.turbulence == Vec3(0.3));
    CHECK(b.octaves == 10);  // clamped to 1..10
    CHECK(b.omega == 0.5);
    CHECK(b.lambda == 2.0);
    CHECK(b.turb_depth == Approx(0.2));
}

TEST_CASE("fog: a declared fog is copied and modified, translate warns") {
    const auto p = tp::parse(R"(
        #declare F = fog { distance 7 color rgb 1 }
        fog { F distance 9 translate 1 }
    )");
    REQUIRE(p.scene.atmosphere.fogs.size() == 1);
    CHECK(p.scene.atmosphere.fogs[0].distance == 9.0);
    CHECK(p.scene.atmosphere.fogs[0].color.rgb == RGB(1.0));
    CHECK(tp::joined(p.messages).find("cannot be translated") != std::string::npos);
}

TEST_CASE("fog: an unknown fog_type warns at its value and is constant fog, as in POV-Ray") {
    const auto p = tp::parse("fog { fog_type 3 distance 2 }");
    REQUIRE(p.scene.atmosphere.fogs.size() == 1);
    CHECK(p.scene.atmosphere.fogs[0].type == 1);
    CHECK(tp::joined(p.messages).find("test.pov:1:16: warning: unknown fog_type 3") != std::string::npos);
}

TEST_CASE("rainbow: angles stored as POV-Ray keeps them, vectors made orthonormal") {
    const auto p = tp::parse(R"(
        rainbow { angle 42 width 4 direction <0, 0, 2> up <0, 1, 1> arc_angle 100 distance 50
                  color_map { [0 rgb 0] [1 rgb 1] } }
    )");
    REQUIRE(p.scene.atmosphere.rainbows.size() == 1);
    const Rainbow& r = p.scene.atmosphere.rainbows[0];
    CHECK(r.angle == Approx(40.0 * std::numbers::pi / 180.0));
    CHECK(r.width == Approx(4.0 * std::numbers::pi / 180.0));
    CHECK(r.arc_angle == Approx(50.0 * std::numbers::pi / 180.0));
    CHECK(r.falloff_angle == Approx(r.arc_angle));  // no falloff_angle: no falloff
    CHECK(r.falloff_width == 0.0);
    CHECK(r.antisolar == Vec3(0, 0, 1));
    CHECK(r.up.y == Approx(1.0));
    CHECK(r.up.z == Approx(0.0).margin(1e-12));
    CHECK(r.right.x == Approx(1.0));
    CHECK(r.distance == 50.0);
    CHECK(r.has_color_map);
}

TEST_CASE("rainbow: errors POV-Ray gives") {
    CHECK(tp::parse_error("rainbow { angle 42 width 4 }").find("direction vector is zero") != std::string::npos);
    CHECK(tp::parse_error("rainbow { direction z up z }").find("parallel") != std::string::npos);
    CHECK(tp::parse_error("rainbow { direction z arc_angle 40 falloff_angle 60 }").find("smaller") !=
          std::string::npos);
    CHECK(tp::parse_error("rainbow { direction z arc_angle 400 }").find("0 to 360") != std::string::npos);
}

TEST_CASE("sky_sphere: pigments in order, emission, transforms, empty is an error") {
    const auto p = tp::parse(R"(
        #declare S = sky_sphere { pigment { rgb 1 } emission 0.5 }
        sky_sphere { S pigment { rgbt <1, 0, 0, 0.5> } rotate y * 90 }
    )");
    REQUIRE(p.scene.atmosphere.sky_sphere);
    const SkySphere& s = *p.scene.atmosphere.sky_sphere;
    REQUIRE(s.pigments.size() == 2);
    CHECK(s.pigments[1]->color.transmit == Approx(0.5));
    CHECK(s.emission == RGB(0.5));
    CHECK_FALSE(s.transform.identity);
    CHECK(tp::parse_error("sky_sphere { emission 1 }").find("empty sky_sphere") != std::string::npos);
}

TEST_CASE("camera types, spherical angles, cylinder type check, camera normal") {
    CHECK(tp::parse("camera { fisheye angle 200 }").scene.camera.kind == Camera::Kind::Fisheye);
    CHECK(tp::parse("camera { fisheye angle 200 }").scene.camera.angle == 200.0);
    CHECK(tp::parse("camera { omnimax }").scene.camera.kind == Camera::Kind::Omnimax);
    CHECK(tp::parse("camera { panoramic }").scene.camera.kind == Camera::Kind::Panoramic);
    CHECK(tp::parse("camera { ultra_wide_angle angle 270 }").scene.camera.kind == Camera::Kind::UltraWideAngle);
    CHECK(tp::parse("camera { cylinder 3 }").scene.camera.kind == Camera::Kind::Cylinder3);
    const Camera sph = tp::parse("camera { spherical angle 270 }").scene.camera;
    CHECK(sph.kind == Camera::Kind::Spherical);
    CHECK(sph.h_angle == 270.0);
    CHECK(sph.v_angle == 135.0);  // defaults to half the horizontal angle
    CHECK(tp::parse("camera { spherical angle 200, 80 }").scene.camera.v_angle == 80.0);
    // A wide angle does not shorten the direction of a non-perspective camera.
    CHECK(glm::length(tp::parse("camera { fisheye angle 120 }").scene.camera.direction) == Approx(1.0));
    CHECK(tp::parse_error("camera { cylinder 5 }").find("test.pov:1:19") != std::string::npos);
    CHECK(tp::parse("camera { normal { bumps 0.5 } }").scene.camera.normal != nullptr);
}
