// Old syntax POV-Ray 3.7 still accepts (docs/sdl-compatibility.md).
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/unit/parser/helpers.hpp"

using namespace test_parser;

namespace {
const pov::Interior& interior_of(const pov::Object& o) {
    REQUIRE(o.interior != nullptr);
    return *o.interior;
}
}  // namespace

TEST_CASE("old finish syntax: ior, caustics, refraction go to the interior", "[textures][compat]") {
    auto p = parse("sphere { 0, 1 pigment { rgbf 1 } finish { ior 1.5 caustics 0.7 refraction 0.5 } }");
    const auto& in = interior_of(p.scene.objects.at(0));
    CHECK(in.ior == 1.5);
    CHECK(in.caustics == 0.7);
    CHECK(in.refraction == 0.5);
    // with POV-Ray's warnings, once per keyword
    const std::string w = joined(p.messages);
    CHECK(w.find("test.pov:1:43: warning: 'ior' in finish is old syntax") != std::string::npos);
    CHECK(w.find("'refraction' in finish is old syntax") != std::string::npos);
    // `refraction 1` alone changes nothing: no interior is made
    auto q = parse("sphere { 0, 1 finish { refraction 1 } }");
    CHECK(q.scene.objects.at(0).interior == nullptr);
    // through a declared finish and a declared texture
    auto r = parse(
        "#declare F = finish { ior 1.33 } #declare T = texture { pigment { rgbf 1 } finish { F } }\n"
        "sphere { 0, 1 texture { T } }");
    CHECK(interior_of(r.scene.objects.at(0)).ior == 1.33);
}

TEST_CASE("old finish syntax: the finish wins over interior{}, only the top layer counts", "[textures][compat]") {
    // POV-Ray's Post_Process sets the interior's ior from the finish after interior{} was read,
    // keeps the interior's other values, and resets its refraction to the finish's (1 unless written)
    auto p = parse("sphere { 0, 1 pigment { rgbf 1 } finish { ior 1.2 } interior { ior 2 fade_distance 3 } }");
    const auto& in = interior_of(p.scene.objects.at(0));
    CHECK(in.ior == 1.2);
    CHECK(in.fade_distance == 3.0);
    auto q = parse("sphere { 0, 1 interior { refraction 0.5 } }");
    CHECK(interior_of(q.scene.objects.at(0)).refraction == 1.0);
    // layers are stored top first: the last texture written is the one POV-Ray reads
    auto r = parse("sphere { 0, 1 texture { pigment { rgbf 1 } finish { ior 1.7 } } texture { pigment { rgbt 1 } } }");
    CHECK((r.scene.objects.at(0).interior == nullptr || r.scene.objects.at(0).interior->ior == 1.0));
    auto s = parse("sphere { 0, 1 texture { pigment { rgbt 1 } } texture { pigment { rgbf 1 } finish { ior 1.7 } } }");
    CHECK(interior_of(s.scene.objects.at(0)).ior == 1.7);
}

TEST_CASE("old finish syntax: CSG children take the parent's interior", "[textures][compat]") {
    auto p = parse("merge { sphere { 0, 1 } sphere { x, 1 } pigment { rgbf 1 } finish { ior 1.5 } }");
    const auto& m = p.scene.objects.at(0);
    CHECK(interior_of(m).ior == 1.5);
    const auto& kids = std::get<pov::Csg>(m.geometry).children;
    // the children have no interior of their own: they share the merge's (one medium)
    CHECK(kids.at(0).interior == nullptr);
    CHECK(kids.at(1).interior == nullptr);
    // a child with its own finish gets its own interior
    auto q = parse("union { sphere { 0, 1 finish { ior 1.1 } } sphere { x, 1 } pigment { rgbf 1 } }");
    const auto& u = std::get<pov::Csg>(q.scene.objects.at(0).geometry).children;
    CHECK(interior_of(u.at(0)).ior == 1.1);
    CHECK(u.at(1).interior == nullptr);
}

TEST_CASE("fade_distance and fade_power are not finish items", "[textures][compat]") {
    const std::string e = parse_error("sphere { 0, 1 finish { fade_distance 2 } }");
    CHECK(e.find("test.pov:1:24: error: 'fade_distance' belongs in interior { }") != std::string::npos);
    CHECK(parse_error("sphere { 0, 1 finish { fade_power 2 } }").find("'fade_power' belongs in interior") !=
          std::string::npos);
}

TEST_CASE("POV-Ray 1-3.0 words still read at the top level, with warnings", "[compat]") {
    // declare/include without '#', max_trace_level outside global_settings, max_intersections
    auto p = parse("declare R = 2;\nmax_trace_level 12\nmax_intersections 64\nsphere { 0, R }");
    CHECK(std::get<pov::Sphere>(p.scene.objects.at(0).geometry).radius == 2.0);
    CHECK(p.scene.settings.max_trace_level == 12);
    const std::string w = joined(p.messages);
    CHECK(w.find("test.pov:1:1: warning: 'declare' should be '#declare'") != std::string::npos);
    CHECK(w.find("test.pov:2:1: warning: 'max_trace_level' belongs in global_settings") != std::string::npos);
    CHECK(w.find("test.pov:3:1: warning: 'max_intersections' has no effect") != std::string::npos);
    // composite is union
    auto q = parse("composite { sphere { 0, 1 } sphere { x, 1 } }");
    REQUIRE(q.scene.objects.size() == 1);
    const auto& c = std::get<pov::Csg>(q.scene.objects[0].geometry);
    CHECK(c.op == pov::CsgOp::Union);
    CHECK(c.children.size() == 2);
    CHECK(joined(q.messages).find("'composite' is old syntax for union") != std::string::npos);
    // a colour directly in an object is read and ignored
    auto r = parse("sphere { 0, 1 color rgb <1, 0, 0> pigment { rgb <0, 1, 0> } }");
    CHECK(r.scene.objects.at(0).texture->layers.at(0).pigment->color.rgb == pov::RGB(0, 1, 0));
    CHECK(joined(r.messages).find("test.pov:1:15: warning: a colour directly in an object") != std::string::npos);
    // alpha is filter
    CHECK(eval_color("color red 1 alpha 0.5").filter == 0.5);
}

TEST_CASE("include without '#'", "[compat][includes]") {
    bool have = false;
    for (const auto& d : pov::parse::default_library_paths())
        have = have || std::filesystem::exists(std::filesystem::path(d) / "colors.inc");
    if (!have) {
        WARN("POV-Ray include files not installed; skipped");
        return;
    }
    auto p = parse("include \"colors.inc\"\nsphere { 0, 1 pigment { Red } }");
    CHECK(p.scene.objects.at(0).texture->layers.at(0).pigment->color.rgb == pov::RGB(1, 0, 0));
    CHECK(joined(p.messages).find("'include' should be '#include'") != std::string::npos);
}

TEST_CASE("commas POV-Ray's Parse_Comma lets out", "[compat]") {
    CHECK(eval_vec("<4 5 6>") == pov::Vec3(4, 5, 6));
    CHECK(eval_vec("<1, 2, 3,>") == pov::Vec3(1, 2, 3));
    auto p = parse(
        "sphere { 0 2 } box { <0,0,0> <1,1,1> } cylinder { 0 y 0.5 }\n"
        "#declare A = array[3] { 1 2 3 } sphere { 0, A[2] }");
    REQUIRE(p.scene.objects.size() == 4);
    CHECK(std::get<pov::Sphere>(p.scene.objects[0].geometry).radius == 2.0);
    CHECK(std::get<pov::Box>(p.scene.objects[1].geometry).corner2 == pov::Vec3(1));
    CHECK(std::get<pov::Cylinder>(p.scene.objects[2].geometry).radius == 0.5);
    CHECK(std::get<pov::Sphere>(p.scene.objects[3].geometry).radius == 3.0);
    // several cameras: the last one, with a warning
    auto c = parse("camera { location -5*z } camera { location -3*z } sphere { 0, 1 }");
    CHECK(joined(c.messages).find("test.pov:1:26: warning: more than one camera") != std::string::npos);
    // `default { }` without '#'
    auto d = parse("default { finish { ambient 0.3 } } sphere { 0, 1 }");
    CHECK(d.scene.objects.at(0).texture->layers.at(0).finish->ambient == pov::RGB(0.3));
}
