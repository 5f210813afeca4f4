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
