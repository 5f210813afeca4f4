// The object pattern (POV-Ray 3.7: 1 inside the object, 0 outside; the first item outside,
// the second inside) parsed from SDL and evaluated, in pigments, normals and textures, and
// its errors.
#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "tracer/texture/material.hpp"

using namespace pov;

namespace {
const Pigment& first_pigment(const test_parser::Parsed& p) {
    return *p.scene.objects.back().texture->layers.front().pigment;
}
}  // namespace

TEST_CASE("object pattern: inside the object the second colour, outside the first", "[parser][object_pattern]") {
    auto p = test_parser::parse(R"(
        #declare B = box { -1, 1 scale <2, 0.5, 1> }
        plane { z, 0 pigment { object { B translate x rgb <1, 0, 0>, rgb <0, 1, 0> } scale 2 } }
    )");
    tex::TexturePool pool;
    const tex::PigmentEval& e = *pool.pigment(first_pigment(p));
    // the box spans x in [-2, 2] (then + 1), y in [-0.5, 0.5], z in [-1, 1]; scale 2 doubles it
    auto at = [&](double x, double y) { return e.eval(Vec3(x, y, 0.0)).rgb; };
    CHECK(at(0.0, 0.0) == RGB(0, 1, 0));
    CHECK(at(5.9, 0.9) == RGB(0, 1, 0));
    CHECK(at(6.1, 0.0) == RGB(1, 0, 0));
    CHECK(at(-1.9, 0.0) == RGB(0, 1, 0));
    CHECK(at(-2.1, 0.0) == RGB(1, 0, 0));
    CHECK(at(0.0, 1.1) == RGB(1, 0, 0));
}

TEST_CASE("object pattern: default colours, textures, normals and a shape written in place", "[parser][object_pattern]") {
    auto p = test_parser::parse(R"(
        sphere { 0, 1 pigment { object { sphere { 0, 1 } } } }
        sphere { 0, 1 texture { object { sphere { x, 0.5 }
                                         texture { pigment { rgb 0.2 } } texture { pigment { rgb 0.7 } } } } }
        sphere { 0, 1 normal { object { sphere { 0, 0.5 } normal { bumps 0.5 }, normal { granite } } } }
    )");
    REQUIRE(p.scene.objects.size() == 3);
    tex::TexturePool pool;
    const tex::PigmentEval& e = *pool.pigment(*p.scene.objects[0].texture->layers.front().pigment);
    CHECK(e.eval(Vec3(0.0)).rgb == RGB(0, 1, 0));      // POV-Ray's default: green inside
    CHECK(e.eval(Vec3(2.0, 0, 0)).rgb == RGB(0, 0, 1));  // blue outside
    const Texture& t = *p.scene.objects[1].texture;
    REQUIRE(t.patterned());
    REQUIRE(t.map.size() == 2);
    CHECK(t.map[1].texture->layers.front().pigment->color.rgb == RGB(0.7));
    tex::PatternEval pe(*t.pattern, 2);
    CHECK(pe(Vec3(1.2, 0, 0)) == 1.0);
    CHECK(pe(Vec3(0.2, 0, 0)) == 0.0);
    const NormalPerturbation& n = *p.scene.objects[2].texture->layers.front().normal;
    CHECK(n.pattern.type == PatternType::object);
    CHECK(n.normals.size() == 2);
}

TEST_CASE("object pattern errors", "[parser][object_pattern]") {
    CHECK_THAT(test_parser::parse_error("sphere { 0, 1 pigment { object { 5 } } }"),
               Catch::Contains("expected an object or object identifier in the object pattern"));
    CHECK_THAT(test_parser::parse_error("sphere { 0, 1 pigment { object { sphere { 0, 1 } rgb 1, rgb 0 rgb 0.5 } } }"),
               Catch::Contains("to close the object pattern"));
}
