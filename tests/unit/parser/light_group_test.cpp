// Reading light_group: which lights belong to a group, and the flags its objects get
// (POV-Ray 3.7's Parse_Light_Group / Promote_Local_Lights; docs/media.md).
#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace pov;
namespace tp = test_parser;

TEST_CASE("light_group: its own lights get the group, lights inside its objects stay global") {
    const auto p = tp::parse(R"(
        light_source { <0, 10, 0> rgb 1 }
        light_group {
            light_source { <1, 2, 3> rgb <1, 0, 0> }
            sphere { 0, 1 }
            union { sphere { x, 1 } light_source { <0, 5, 0> rgb 0.5 } }
            translate <0, 0, 10>
        }
    )");
    REQUIRE(p.scene.lights.size() == 3);
    CHECK(p.scene.lights[0].group == -1);
    // the group's light, moved by the group's translate
    int own = -1, nested = -1;
    for (size_t i = 1; i < 3; ++i) (p.scene.lights[i].color.g == 0.0 ? own : nested) = int(i);
    REQUIRE(own > 0);
    REQUIRE(nested > 0);
    CHECK(p.scene.lights[size_t(own)].group >= 0);
    CHECK(p.scene.lights[size_t(own)].location.z == 13.0);
    CHECK(p.scene.lights[size_t(nested)].group == -1);
    REQUIRE(p.scene.objects.size() == 1);
    const Object& g = p.scene.objects[0];
    CHECK(g.flags.light_group == p.scene.lights[size_t(own)].group);
    CHECK(g.flags.global_lights == 0);
    CHECK(std::holds_alternative<Csg>(g.geometry));
}

TEST_CASE("light_group: global_lights, nested groups, and groups without lights or objects") {
    const auto p = tp::parse(R"(
        light_group {
            light_source { 0 rgb 1 }
            light_group { light_source { x rgb 1 } box { 0, 1 } }
            global_lights on
        }
        light_group { sphere { 0, 1 } }
        light_group { light_source { y rgb 1 } }
        #declare G = light_group { light_source { z rgb 1 } sphere { 0, 1 } global_lights }
        object { G translate x }
    )");
    REQUIRE(p.scene.objects.size() == 4);
    const Object& outer = p.scene.objects[0];
    CHECK(outer.flags.global_lights == 1);
    const Object& inner = std::get<Csg>(outer.geometry).children[0];
    CHECK(inner.flags.light_group >= 0);
    CHECK(inner.flags.light_group != outer.flags.light_group);
    // no lights: the objects get no group (and no global lights: global_lights is off)
    CHECK(p.scene.objects[1].flags.light_group == -1);
    CHECK(p.scene.objects[1].flags.global_lights == 0);
    // no objects: its light is still a group light, lighting nothing
    int lone = 0;
    for (const Light& l : p.scene.lights) lone += (l.location == Vec3(0, 1, 0) && l.group >= 0);
    CHECK(lone == 1);
    CHECK(p.scene.objects[3].flags.global_lights == 1);
    CHECK(p.scene.objects[3].flags.light_group >= 0);
}

TEST_CASE("light_group: a stray modifier is an error at it") {
    const std::string e = tp::parse_error("light_group { sphere { 0, 1 } pigment { rgb 1 } }");
    CHECK(e.find("test.pov:1:31") != std::string::npos);
    CHECK(e.find("light_group") != std::string::npos);
}
