// photons{} blocks, interior caustics and dispersion as POV-Ray 3.7 reads them (docs/photons.md).
#include <catch2/catch.hpp>

#include <variant>

#include "helpers.hpp"

using namespace test_parser;

TEST_CASE("global photons settings: defaults and every item", "[photons]") {
    const auto p = parse("global_settings { photons { count 20000 gather 10, 50 jitter 0.2 autostop 0.1 "
                         "expand_thresholds 0.3, 12 radius 0.5, 2 max_trace_level 7 adc_bailout 0.01 } }\n");
    const pov::PhotonSettings& s = p.scene.settings.photons;
    CHECK(s.enabled);
    CHECK(s.count == 20000);
    CHECK(s.spacing == 1.0);
    CHECK(s.gather_min == 10);
    CHECK(s.gather_max == 50);
    CHECK(s.jitter == 0.2);
    CHECK(s.autostop == 0.1);
    CHECK(s.expand_tolerance == 0.3);
    CHECK(s.expand_min == 12);
    CHECK(s.radius == 0.5);
    CHECK(s.radius_mult == 2.0);
    CHECK(s.max_trace_level == 7);
    CHECK(s.adc_bailout == 0.01);
    const auto d = parse("global_settings { photons { spacing 0.02 } }\n");
    const pov::PhotonSettings& t = d.scene.settings.photons;
    CHECK(t.spacing == 0.02);
    CHECK(t.gather_min == 20);
    CHECK(t.gather_max == 100);
    CHECK(t.jitter == 0.4);
    CHECK(t.autostop == 0.5);
    CHECK(t.expand_tolerance == 0.2);
    CHECK(t.expand_min == 35);
    CHECK(t.radius < 0.0);
    // no photons{} block, or a maximum gather count of 0: off
    CHECK_FALSE(parse("sphere { 0, 1 }\n").scene.settings.photons.enabled);
    CHECK_FALSE(parse("global_settings { photons { spacing 0.1 gather 0, 0 } }\n").scene.settings.photons.enabled);
}

TEST_CASE("object and light photons blocks", "[photons]") {
    const auto p = parse("light_source { <0, 10, 0> rgb 1 photons { refraction on reflection off area_light } }\n"
                         "sphere { 0, 1 photons { target 0.5 refraction on reflection on collect off } }\n"
                         "box { -1, 1 photons { pass_through } }\n");
    REQUIRE(p.scene.lights.size() == 1);
    const pov::LightPhotons& l = p.scene.lights[0].photons;
    CHECK(l.refraction == pov::PhotonSwitch::On);
    CHECK(l.reflection == pov::PhotonSwitch::Off);
    CHECK(l.area_light);
    REQUIRE(p.scene.objects.size() == 2);
    const pov::ObjectPhotons& o = p.scene.objects[0].flags.photons;
    CHECK(o.target);
    CHECK(o.spacing_mult == 0.5);
    CHECK(o.refraction == pov::PhotonSwitch::On);
    CHECK(o.reflection == pov::PhotonSwitch::On);
    CHECK_FALSE(o.collect);
    CHECK(p.scene.objects[1].flags.photons.pass_through);
    CHECK_FALSE(p.scene.objects[1].flags.photons.target);
    // pass_through with target and refraction: POV-Ray turns refraction off (with a warning)
    const auto q = parse("sphere { 0, 1 photons { target pass_through } }\n");
    CHECK(q.scene.objects[0].flags.photons.refraction == pov::PhotonSwitch::Off);
    CHECK(q.scene.objects[0].flags.photons.pass_through);
    CHECK_FALSE(q.messages.empty());
}

TEST_CASE("interior caustics is stored as 45 N, dispersion and its samples", "[photons]") {
    const auto p = parse("sphere { 0, 1 interior { caustics 1.5 dispersion 1.1 dispersion_samples 12 } }\n");
    const pov::Interior& in = *p.scene.objects[0].interior;
    CHECK(in.caustics == Approx(67.5));
    CHECK(in.dispersion == 1.1);
    CHECK(in.dispersion_samples == 12);
}

TEST_CASE("global photons save_file: kept where files may be written, refused elsewhere", "[photons]") {
    const std::string text = "global_settings { photons { spacing 0.1 save_file \"/tmp/map.ph\" } }\n";
    pov::parse::ParseOptions allowed;
    allowed.write_dirs.push_back({"/tmp", true});
    const pov::Scene s = pov::parse::load_scene_from_string(text, "test.pov", allowed);
    CHECK(s.settings.photons.save_file == "/tmp/map.ph");
    CHECK(s.settings.photons.load_file.empty());
    pov::parse::ParseOptions none;  // no folder may be written
    CHECK_THROWS_WITH(pov::parse::load_scene_from_string(text, "test.pov", none),
                      Catch::Contains("is not allowed"));
}
