// image_map / bump_map / image_pattern in scenes: parsing, the library path, one read per file.
#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "tracer/texture/image_map.hpp"

using namespace test_parser;
using Catch::Matchers::Contains;

namespace {
const std::string kImages = std::string(POVTRACE_SOURCE_DIR) + "/examples/images/";

const pov::Pattern& pigment_pattern(const pov::Scene& s, std::size_t i) {
    return s.objects.at(i).texture->layers.front().pigment->pattern;
}
}  // namespace

TEST_CASE("image_map parameters reach the prepared image", "[parser][image]") {
    auto p = parse("sphere { 0, 1 pigment { image_map { png \"" + kImages +
                   "tiles.png\" map_type 1 interpolate 2 once transmit all 0.25 filter all 0.5 } } }");
    const pov::Pattern& pat = pigment_pattern(p.scene, 0);
    REQUIRE(pat.type == pov::PatternType::image_map);
    REQUIRE(pat.image);
    CHECK(pat.image->width == 64);
    CHECK(pat.image->height == 64);
    CHECK(pat.image->map_type == 1);
    CHECK(pat.image->interpolate == 2);
    CHECK(pat.image->once);
    CHECK(pat.image->all_transmit == 0.25);
    CHECK(pat.image->all_filter == 0.5);
    // the pigment is the image: a pixel's colour at its centre (the top-left tile is reddish)
    const pov::RGBFT c = pov::tex::image_map_colour(*pat.image, pov::Vec3(0.5 / 64, 1.0 - 0.5 / 64, 0.0));
    CHECK(c.rgb.r > c.rgb.b);
}

TEST_CASE("an image used twice with the same options is read and kept once", "[parser][image]") {
    const std::string map = "image_map { png \"" + kImages + "tiles.png\" }";
    auto p = parse("sphere { 0, 1 pigment { " + map + " } }\nsphere { 0, 1 pigment { " + map + " scale 2 } }\n" +
                   "sphere { 0, 1 pigment { image_map { png \"" + kImages + "tiles.png\" once } } }\n");
    CHECK(pigment_pattern(p.scene, 0).image == pigment_pattern(p.scene, 1).image);
    CHECK(pigment_pattern(p.scene, 2).image != pigment_pattern(p.scene, 0).image);
    CHECK(pigment_pattern(p.scene, 2).image->once);
}

TEST_CASE("image files are found through the library path, with the type's extension", "[parser][image]") {
    pov::parse::ParseOptions opt;
    opt.library_paths.push_back(kImages);
    auto s = pov::parse::load_scene_from_string("sphere { 0, 1 pigment { image_map { tga \"tiles\" } } }", "test.pov", opt);
    const pov::Pattern& pat = pigment_pattern(s, 0);
    REQUIRE(pat.image);
    CHECK(pat.image->width == 64);
}

TEST_CASE("bump_map takes its bump_size, image_pattern its use_alpha", "[parser][image]") {
    auto p = parse("sphere { 0, 1 normal { bump_map { pgm \"" + kImages + "bumps.pgm\" bump_size 3 use_index } } "
                   "pigment { image_pattern { png \"" + kImages + "mask.png\" use_alpha } color_map { [0 rgb 0] [1 rgb 1] } } }");
    const auto& layer = p.scene.objects.at(0).texture->layers.front();
    REQUIRE(layer.normal);
    CHECK(layer.normal->pattern.type == pov::PatternType::bump_map);
    CHECK(layer.normal->amount == 3.0);
    CHECK(layer.normal->pattern.image->use == pov::tex::ImageUse::None);
    CHECK(layer.pigment->pattern.type == pov::PatternType::image_pattern);
    CHECK(layer.pigment->pattern.image->use == pov::tex::ImageUse::Alpha);
}

TEST_CASE("image errors name the place", "[parser][image]") {
    CHECK_THAT(parse_error("sphere { 0, 1 pigment { image_map { png \"no_such.png\" } } }"),
               Contains("test.pov:1:41: error: cannot find image file \"no_such.png\""));
    CHECK_THAT(parse_error("sphere { 0, 1 normal { image_map { png \"" + kImages + "tiles.png\" } } }"),
               Contains("image_map can only be used in a pigment"));
    CHECK_THAT(parse_error("sphere { 0, 1 pigment { bump_map { png \"" + kImages + "tiles.png\" } } }"),
               Contains("bump_map can only be used in a normal"));
    CHECK_THAT(parse_error("sphere { 0, 1 pigment { image_map { png \"" + kImages + "tiles.png\" filter 2, 0.5 } } }"),
               Contains("needs a palette image"));
    CHECK_THAT(parse_error("sphere { 0, 1 pigment { image_map { png \"" + kImages + "tiles.png\" map_type 3 } } }"),
               Contains("map_type 3 is not supported"));
    CHECK_THAT(parse_error("sphere { 0, 1 pigment { image_map { png \"" + kImages + "tiles.png\" once gamma 2.2 } } }"),
               Contains("gamma must follow the image file name"));
    CHECK_THAT(parse_error("sphere { 0, 1 pigment { image_map { png \"" + kImages + "tiles.png\" interpolate 1 } } }"),
               Contains("invalid interpolate value 1 (2, 3 or 4)"));
    CHECK_THAT(parse_error("sphere { 0, 1 pigment { image_map { png \"" + kImages + "tiles.png\" repeat <0, 1> } } }"),
               Contains("zero or negative image repeat vector"));
    CHECK_THAT(parse_error("sphere { 0, 1 pigment { rgb 1 } uv_mapping }"),
               Contains("uv_mapping must be specified before texture"));
}
