#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace test_parser;

TEST_CASE("a minimal scene loads end to end", "[parser]") {
    auto p = parse(R"(
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 1, 0> }
light_source { <10, 10, -10> color rgb 1 }
background { color rgb <0.1, 0.2, 0.3> }
sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0, 0> } finish { phong 0.5 } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0 } }
)");
    REQUIRE(p.scene.objects.size() == 2);
    REQUIRE(p.scene.lights.size() == 1);
    const auto& s = std::get<pov::Sphere>(p.scene.objects[0].geometry);
    CHECK(s.center.y == 1.0);
    CHECK(s.radius == 1.0);
    CHECK(p.scene.objects[0].texture->layers[0].pigment->color.rgb.r == 1.0);
    CHECK(p.scene.objects[0].texture->layers[0].finish->phong == 0.5);
    CHECK(p.scene.background.rgb.b == Approx(0.3));
    CHECK(p.scene.background.transmit == 0.0);
}
