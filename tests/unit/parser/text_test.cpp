// text { ttf | internal ... } parses to a union of glyphs placed as POV-Ray places them.
#include <catch2/catch.hpp>

#include <filesystem>

#include "helpers.hpp"
#include "skip.hpp"

using namespace pov;

using test_parser::parse_error;

namespace {
bool fonts_installed() { return std::filesystem::exists("/usr/share/povray-3.7/include/timrom.ttf"); }
}  // namespace

TEST_CASE("text: one glyph per character in a union, POV-Ray's tiny rotation", "[parser][text]") {
    if (!fonts_installed()) return test_support::skip_test("POV-Ray's fonts not installed");
    const auto p = test_parser::parse("text { ttf \"timrom.ttf\" \"AV A\" 0.5, <0.1, 0, 0> translate y }");
    REQUIRE(p.scene.objects.size() == 1);
    const auto* u = std::get_if<Csg>(&p.scene.objects[0].geometry);
    REQUIRE(u);
    CHECK(u->op == CsgOp::Union);
    REQUIRE(u->children.size() == 4);
    for (const Object& c : u->children) {
        const auto* g = std::get_if<Glyph>(&c.geometry);
        REQUIRE(g);
        CHECK(g->depth == 0.5);
    }
    CHECK(std::get<Glyph>(u->children[2].geometry).outline->segments.empty());  // the space
    // glyph 1 ("V") starts at 0.744 - 0.187 (kerning) + 0.1 (offset), then the 0.001 degree turn
    const Vec3 o1 = u->children[1].transform.point(Vec3(0.0));
    CHECK(o1.x == Approx(0.657).epsilon(1e-6));
    CHECK(std::abs(o1.y) < 1e-4);
    CHECK(std::abs(o1.z) > 0.0);  // turned about y by 0.001 degrees
    CHECK(std::abs(o1.z) < 1e-4);
}

TEST_CASE("text: internal fonts and names without .ttf are found through the include path", "[parser][text]") {
    if (!fonts_installed()) return test_support::skip_test("POV-Ray's fonts not installed");
    CHECK(parse_error("text { internal 2 \"Hi\" 1, 0 }") == "");
    CHECK(parse_error("text { ttf \"crystal\" \"Hi\" 1, 0 }") == "");
    CHECK(parse_error("text { ttf \"no_such_font\" \"Hi\" 1, 0 }").find("cannot find font file \"no_such_font\"") !=
          std::string::npos);
}

TEST_CASE("min_extent / max_extent: shape boxes through transforms, text from its glyph boxes", "[parser][text]") {
    const auto p = test_parser::parse(
        "#declare S = sphere { <1, 2, 3>, 0.5 scale 2 }\n"
        "#declare U = union { object { S } box { <-1, -1, -1>, <0, 0, 0> } }\n"
        "#declare A = min_extent(S); #declare B = max_extent(U);\n"
        "sphere { A, 0.1 } sphere { B, 0.1 }");
    REQUIRE(p.scene.objects.size() == 2);
    const Vec3 a = std::get<Sphere>(p.scene.objects[0].geometry).center;
    const Vec3 b = std::get<Sphere>(p.scene.objects[1].geometry).center;
    CHECK(a == Vec3(1.0, 3.0, 5.0));
    CHECK(b == Vec3(3.0, 5.0, 7.0));
    CHECK(test_parser::parse_error("#declare L = lathe { linear_spline 2, <0,0>, <1,1> } #declare A = max_extent(L);")
              .find("max_extent of") != std::string::npos);
    if (!fonts_installed()) return test_support::skip_test("POV-Ray's fonts not installed");
    // "A" of timrom: box x 6..max(736, control points), y 0..696 font units / 1000, z to depth
    const auto t = test_parser::parse(
        "#declare T = text { ttf \"timrom.ttf\" \"A\" 0.25, 0 }\n"
        "sphere { min_extent(T), 0.1 } sphere { max_extent(T), 0.1 }");
    const Vec3 lo = std::get<Sphere>(t.scene.objects[0].geometry).center;
    const Vec3 hi = std::get<Sphere>(t.scene.objects[1].geometry).center;
    CHECK(lo.x == Approx(0.0).margin(1e-4));  // the first glyph is moved to start at x = 0
    CHECK(lo.y == Approx(0.0).margin(1e-4));
    CHECK(hi.y == Approx(0.696).margin(1e-4));
    CHECK(hi.z == Approx(0.25).margin(1e-4));
}
