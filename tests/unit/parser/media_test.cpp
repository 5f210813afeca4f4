// media{} / density{} parsing (POV-Ray 3.7's Parse_Media), looks_like and cylinder lights.
#include <catch2/catch.hpp>

#include "tests/unit/parser/helpers.hpp"

using namespace test_parser;

TEST_CASE("media: defaults by version, settings, identifiers", "[parser][media]") {
    auto p = parse("#version 3.7;\nsphere { 0, 1 hollow interior { media { absorption 0.5 } } }\n");
    const auto& m = p.scene.objects.at(0).interior->media.at(0);
    CHECK(m.method == 3);
    CHECK(m.intervals == 1);
    CHECK(m.min_samples == 10);
    CHECK(m.max_samples == 10);
    CHECK(m.absorption == pov::RGB(0.5));
    // before 3.5: method 1, intervals 10, samples 1,1
    auto old = parse("#version 3.1;\nmedia { emission 1 }\n");
    const auto& o = old.scene.atmospheric_media.at(0);
    CHECK(o.method == 1);
    CHECK(o.intervals == 10);
    CHECK(o.min_samples == 1);
    auto d = parse("#declare M = media { scattering { 5, rgb 0.2 eccentricity 0.4 extinction 0.5 } samples 3, 7 }\n"
                   "media { M method 2 jitter 0.3 }\nmedia { M }\n");
    REQUIRE(d.scene.atmospheric_media.size() == 2);
    const auto& a = d.scene.atmospheric_media[0];
    CHECK(a.scattering_type == 5);
    CHECK(a.eccentricity == 0.4);
    CHECK(a.extinction == 0.5);
    CHECK(a.min_samples == 3);
    CHECK(a.max_samples == 7);
    CHECK(a.method == 2);
    CHECK(a.jitter == 0.3);
    CHECK(d.scene.atmospheric_media[1].method == 3);
}

TEST_CASE("media: densities multiply and move with the media and the object", "[parser][media]") {
    auto p = parse("sphere { 0, 1 hollow interior { media { emission 1 density { spherical } "
                   "density { rgb 0.5 } translate x } } translate 2*y }\n");
    const auto& m = p.scene.objects.at(0).interior->media.at(0);
    REQUIRE(m.density.size() == 2);
    // the pattern density moved by x (media) and 2y (object): its origin is at <1, 2, 0>
    const auto& warps = m.density[0]->pattern.warps;
    REQUIRE(warps.size() == 1);  // the two transforms merged into one node
    const pov::Vec3 o = warps[0].transform.point(pov::Vec3(0.0));
    CHECK(o.x == Approx(1.0));
    CHECK(o.y == Approx(2.0));
    CHECK(m.density[1]->solid());
    CHECK(m.density[1]->color.rgb == pov::RGB(0.5));
    auto dm = parse("#declare D = density { bozo density_map { [0 rgb 0] [1 rgb 1] } }\n"
                    "media { density { D } }\n");
    CHECK(dm.scene.atmospheric_media.at(0).density.size() == 1);
    CHECK(parse_error("sphere { 0, 1 pigment { bozo density_map { [0 rgb 0] [1 rgb 1] } } }").find("density_map can only be used") !=
          std::string::npos);
}

TEST_CASE("looks_like: at the light, no shadow, moved with the light", "[parser][lights]") {
    auto p = parse("light_source { <1, 2, 3> rgb 1 looks_like { sphere { 0, 0.5 } } translate x }\n");
    REQUIRE(p.scene.lights.size() == 1);
    CHECK(p.scene.lights[0].location.x == Approx(2.0));
    REQUIRE(p.scene.objects.size() == 1);
    const auto& o = p.scene.objects[0];
    CHECK(o.flags.no_shadow);
    const pov::Vec3 c = o.transform.point(pov::Vec3(0.0));
    CHECK(c.x == Approx(2.0));
    CHECK(c.y == Approx(2.0));
    CHECK(c.z == Approx(3.0));
    auto q = parse("#declare L = light_source { 0 rgb 1 looks_like { sphere { 0, 0.5 } } }\n"
                   "light_source { L translate 5*y }\n");
    REQUIRE(q.scene.objects.size() == 1);
    CHECK(q.scene.objects[0].transform.point(pov::Vec3(0.0)).y == Approx(5.0));
    CHECK(q.scene.lights.at(0).location.y == Approx(5.0));
}

TEST_CASE("cylinder light: POV-Ray's defaults", "[parser][lights]") {
    auto p = parse("light_source { 0 rgb 1 cylinder point_at <0, -1, 0> }\n");
    const auto& l = p.scene.lights.at(0);
    CHECK(l.cylinder);
    CHECK(l.parallel);
    CHECK(l.radius == 0.75);
    CHECK(l.falloff == 1.0);
}

TEST_CASE("projected_through: kept out of the scene, moved with the light", "[parser][lights]") {
    auto p = parse("light_source { <0, 4, 0> rgb 1 projected_through { sphere { 0, 0.5 } translate y } translate x }\n");
    REQUIRE(p.scene.lights.size() == 1);
    CHECK(p.scene.objects.empty());
    REQUIRE(p.scene.lights[0].projected_through);
    const pov::Vec3 c = p.scene.lights[0].projected_through->transform.point(pov::Vec3(0.0));
    CHECK(c.x == Approx(1.0));
    CHECK(c.y == Approx(1.0));
}
