// global_settings { radiosity { ... } } and the objects' radiosity settings (parser/radiosity.cpp).
#include <catch2/catch.hpp>

#include "tests/unit/parser/helpers.hpp"

using namespace test_parser;

namespace {
// Without #version and assumed_gamma the parser warns about those; these tests look at the rest.
const std::string kPrelude = "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n";
}  // namespace

TEST_CASE("radiosity: POV-Ray 3.7's defaults, and every setting read", "[radiosity]") {
    const pov::RadiositySettings none = parse("sphere { 0, 1 }").scene.settings.radiosity;
    CHECK(!none.enabled);
    const pov::RadiositySettings d = parse("global_settings { radiosity { } }").scene.settings.radiosity;
    CHECK(d.enabled);
    CHECK(d.count == 35);
    CHECK(d.direction_pool == 1600);
    CHECK(d.error_bound == 1.8);
    CHECK(d.low_error_factor == 0.5);
    CHECK(d.nearest_count == 5);
    CHECK(d.nearest_count_adaptive == 0);
    CHECK(d.recursion_limit == 2);
    CHECK(d.minimum_reuse == 0.015);
    CHECK(d.maximum_reuse == 0.2);
    CHECK(d.pretrace_start == 0.08);
    CHECK(d.pretrace_end == 0.04);
    CHECK(d.adc_bailout == 0.01);
    CHECK(d.brightness == 1.0);
    CHECK(d.max_sample < 0.0);

    auto p = parse(kPrelude + R"(global_settings { radiosity {
        pretrace_start 0.1 pretrace_end 0.01 count 50, 2000 nearest_count 8, 3 error_bound 0.5
        low_error_factor 0.7 gray_threshold 0.2 minimum_reuse 0.01 maximum_reuse 0.1 recursion_limit 3
        brightness 1.5 adc_bailout 0.02 always_sample on normal on media on subsurface off max_sample 2
    } })");
    const pov::RadiositySettings& r = p.scene.settings.radiosity;
    CHECK(r.pretrace_start == 0.1);
    CHECK(r.pretrace_end == 0.01);
    CHECK(r.count == 50);
    CHECK(r.direction_pool == 2000);
    CHECK(r.nearest_count == 8);
    CHECK(r.nearest_count_adaptive == 3);
    CHECK(r.error_bound == 0.5);
    CHECK(r.low_error_factor == 0.7);
    CHECK(r.gray_threshold == 0.2);
    CHECK(r.minimum_reuse == 0.01);
    CHECK(r.maximum_reuse == 0.1);
    CHECK(r.recursion_limit == 3);
    CHECK(r.brightness == 1.5);
    CHECK(r.adc_bailout == 0.02);
    CHECK(r.always_sample);
    CHECK(r.normal);
    CHECK(r.media);
    CHECK(!r.subsurface);
    CHECK(r.max_sample == 2.0);
    CHECK(p.messages.empty());
}

TEST_CASE("radiosity: POV-Ray's checks", "[radiosity]") {
    CHECK(parse_error("global_settings { radiosity { count 0 } }").find("radiosity count must be a positive number") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { count 100, 50 } }").find("direction pool") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { nearest_count 21 } }").find("from 1 to 20") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { nearest_count 5, 5 } }").find("adaptive pretrace") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { recursion_limit 0 } }").find("recursion limit") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { pretrace_start 0 } }").find("pretrace start") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { pretrace_start 0.01 pretrace_end 0.02 } }").find("pretrace end must be smaller") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { gray_threshold 2 } }").find("gray threshold") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { brightness -1 } }").find("brightness") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { frobnicate 1 } }").find("in radiosity") != std::string::npos);
    CHECK(parse_error("sphere { 0, 1 radiosity { importance 0 } }").find("importance must be greater than 0.0") != std::string::npos);
    // the reuse pair: the value not given gives way, with POV-Ray's warning
    auto p = parse("global_settings { radiosity { maximum_reuse 0.02 } }");
    CHECK(p.scene.settings.radiosity.minimum_reuse == Approx(0.01));
    CHECK(joined(p.messages).find("maximum_reuse should be significantly larger") != std::string::npos);
    CHECK(parse_error("global_settings { radiosity { minimum_reuse 0.2 maximum_reuse 0.1 } }").find("must be larger than minimum_reuse") != std::string::npos);
    // save_file / load_file: POV-Ray 3.7 reads them from the command line only
    auto f = parse("global_settings { radiosity { save_file \"a.rad\" load_file \"b.rad\" count 20 } }");
    CHECK(f.scene.settings.radiosity.count == 20);
    CHECK(joined(f.messages).find("save_file") != std::string::npos);
}

TEST_CASE("radiosity: objects' importance and no_radiosity", "[radiosity]") {
    auto p = parse(kPrelude + R"(
sphere { 0, 1 radiosity { importance 0.25 } }
sphere { 0, 1 no_radiosity }
sphere { 0, 1 no_radiosity off }
union { sphere { 0, 1 } sphere { 1, 1 radiosity { importance 0.5 } } radiosity { importance 0.75 } no_radiosity }
)");
    REQUIRE(p.scene.objects.size() == 4);
    CHECK(p.scene.objects[0].flags.radiosity_importance == 0.25f);
    CHECK(p.scene.objects[0].flags.no_radiosity == false);
    CHECK(p.scene.objects[1].flags.no_radiosity);
    CHECK(!p.scene.objects[2].flags.no_radiosity);
    CHECK(p.scene.objects[1].flags.radiosity_importance < 0.0f);  // not given
    const auto& u = std::get<pov::Csg>(p.scene.objects[3].geometry);
    CHECK(p.scene.objects[3].flags.radiosity_importance == 0.75f);
    CHECK(u.children[1].flags.radiosity_importance == 0.5f);
    CHECK(u.children[0].flags.radiosity_importance < 0.0f);  // inherited when the scene is built
    CHECK(p.messages.empty());
}
