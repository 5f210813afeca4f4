// Check mode (ParseOptions::unsupported_sink, povtrace --check): every unsupported feature is
// reported with its location and parsing goes on; without a sink the first one is the error.
#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace test_parser;

namespace {

struct Checked {
    std::vector<pov::UnsupportedFeature> found;
    pov::Scene scene;
};

Checked check(const std::string& text) {
    Checked out;
    pov::parse::ParseOptions opt;
    opt.message_sink = [](const std::string&) {};
    opt.unsupported_sink = [&](const pov::UnsupportedFeature& u) { out.found.push_back(u); };
    out.scene = pov::parse::load_scene_from_string(text, "test.pov", opt);
    return out;
}

std::string where(const pov::UnsupportedFeature& u) {
    return u.where.file + ":" + std::to_string(u.where.line) + ":" + std::to_string(u.where.column);
}

}  // namespace

TEST_CASE("check mode lists a pavement pigment and a blob component texture, each at its place", "[parser][check]") {
    const std::string scene =
        "sphere { 0, 1 pigment { pavement } }\n"
        "blob { sphere { 0, 1, 1 pigment { rgb 1 } } }\n"
        "sphere { 2, 1 }\n";
    const Checked c = check(scene);
    REQUIRE(c.found.size() == 2);
    CHECK(c.found[0].feature == "pigment pattern 'pavement'");
    CHECK(where(c.found[0]) == "test.pov:1:25");
    CHECK(c.found[1].feature == "blob component textures");
    CHECK(where(c.found[1]) == "test.pov:2:25");
    // parsing went on past both: the last sphere is in the scene
    REQUIRE_FALSE(c.scene.objects.empty());
    CHECK(std::get<pov::Sphere>(c.scene.objects.back().geometry).center.x == 2.0);
    // a render stops at the first, with the normal message
    CHECK(parse_error(scene).find("test.pov:1:25: error: pigment pattern 'pavement' is not supported yet") !=
          std::string::npos);
}

TEST_CASE("check mode goes on past unsupported blocks, modifiers, functions and CSG children", "[parser][check]") {
    const Checked c = check(
        "camera { fisheye location <0, 0, -5> look_at 0 angle 180 }\n"                  // 1
        "fog { distance 10 rgb 1 }\n"                                                  // 2
        "union { sphere { 0, 1 } blob { sphere { 0, 1, 1 pigment { rgb 1 } } } torus { 1, 0.1 } }\n"  // 3
        "#declare F = function(a) { a }\n"                                              // 4
        "sphere { 0, F(1) + 1.0 finish { subsurface { translucency 1 } } }\n"          // 5
        "sphere { 0, 1 normal { pavement 0.5 } }\n"                                    // 6
        "light_group { light_source { 0 rgb 1 } sphere { 0, 1 } }\n");               // 7
    std::vector<std::string> got;
    for (const auto& u : c.found) got.push_back(u.feature + " @ " + where(u));
    CHECK(got == std::vector<std::string>{
                     "blob component textures @ test.pov:3:49",
                     "finish 'subsurface' @ test.pov:5:33", "normal pattern 'pavement' @ test.pov:6:24"});
    // light_group (line 7) is supported now
    // the fisheye camera and the fog are supported now; a fisheye's angle may be 180 or more
    CHECK(c.scene.camera.location.z == -5.0);
    CHECK(c.scene.camera.kind == pov::Camera::Kind::Fisheye);
    CHECK(c.scene.atmosphere.fogs.size() == 1);
}

TEST_CASE("check mode: a parse error after an unsupported feature is still an error", "[parser][check]") {
    std::vector<pov::UnsupportedFeature> found;
    pov::parse::ParseOptions opt;
    opt.message_sink = [](const std::string&) {};
    opt.unsupported_sink = [&](const pov::UnsupportedFeature& u) { found.push_back(u); };
    try {
        pov::parse::load_scene_from_string("blob { sphere { 0, 1, 1 pigment { rgb 1 } } }\nsphere { 0, 1 pigment { rgb } }\n", "test.pov", opt);
        FAIL("no error");
    } catch (const pov::CheckStopped&) {
        FAIL("a parse error is not an unsupported feature");
    } catch (const pov::SceneError& e) {
        CHECK(e.loc().line == 2);
    }
    REQUIRE(found.size() == 1);
    CHECK(found[0].feature == "blob component textures");
}
