// POV-Ray 3.7's image_map and image_pattern lookups against POV-Ray itself:
// image_map/povray_values.txt (made by image_map/make_povray_values.sh from
// povray_image_map_values.pov) holds the colours and values POV-Ray's pigment and pattern
// functions return at 40 points for each case below (the case numbers are the script's).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tracer/texture/image_map.hpp"

using namespace pov;
using namespace pov::tex;

namespace {

const std::string kFolder = POVTRACE_SOURCE_DIR "/tests/unit/texture/image_map/";

struct Case {
    std::string file;
    ImageFileType type;
    bool gamma1 = true;  // the scene says `gamma 1.0`
    std::function<void(ImageMap&)> setup;
};

ImageMap prepare(const Case& c) {
    std::string err;
    ImageGammaOptions o;
    o.type = c.type;
    o.working_gamma = 1.0;
    if (c.gamma1) o.user_gamma = GammaCurve::power(1.0);
    auto m = load_image_map(kFolder + c.file, o, err);
    INFO(c.file << ": " << err);
    REQUIRE(m);
    if (c.setup) c.setup(*m);
    return *m;
}

std::map<int, Case> cases() {
    std::map<int, Case> k;
    const int map_types[4] = {0, 1, 2, 5}, interps[4] = {0, 2, 3, 4};
    int n = 0;
    for (int once = 0; once < 2; ++once)
        for (int mt : map_types)
            for (int ip : interps)
                k[n++] = {"rgba.png", ImageFileType::Png, true, [=](ImageMap& m) {
                              m.map_type = mt;
                              m.interpolate = ip;
                              m.once = once != 0;
                          }};
    for (int i = 0; i < 4; ++i)
        k[32 + i] = {"rgba.exr", ImageFileType::Exr, false, [=](ImageMap& m) { m.interpolate = interps[i]; }};
    k[36] = {"indexed.png", ImageFileType::Png, true, nullptr};
    k[37] = {"indexed.png", ImageFileType::Png, true, [](ImageMap& m) {
                 REQUIRE(set_index_filter(m, 1, 0.5));
                 REQUIRE(set_index_transmit(m, 2, 0.7));
                 REQUIRE(set_index_filter(m, 3, 0.25));
             }};
    k[38] = {"indexed.png", ImageFileType::Png, true, [](ImageMap& m) {
                 set_all_filter(m, 0.3);
                 set_all_transmit(m, 0.2);
             }};
    k[39] = {"indexed.png", ImageFileType::Png, true, [](ImageMap& m) {
                 m.interpolate = 2;
                 REQUIRE(set_index_transmit(m, 3, 0.6));
             }};
    k[40] = {"rgb.png", ImageFileType::Png, true, [](ImageMap& m) {
                 set_all_filter(m, 0.4);
                 set_all_transmit(m, 0.1);
             }};
    k[41] = {"rgb.png", ImageFileType::Png, false, nullptr};  // sRGB by default
    k[43] = {"indexed.gif", ImageFileType::Gif, true, nullptr};
    k[44] = {"indexed.gif", ImageFileType::Gif, true, [](ImageMap& m) {
                 REQUIRE(set_index_filter(m, 0, 0.4));
                 REQUIRE(set_index_transmit(m, 1, 0.3));
                 m.interpolate = 2;
             }};
    k[45] = {"indexed.gif", ImageFileType::Gif, false, nullptr};  // sRGB by default
    k[42] = {"rgba.png", ImageFileType::Png, false, [](ImageMap& m) { m.interpolate = 2; }};
    // image_pattern cases (POV-Ray's Parse_Image_Pattern: Use = colour unless use_index/use_alpha).
    k[50] = {"rgba.png", ImageFileType::Png, true, nullptr};
    k[51] = {"rgba.png", ImageFileType::Png, true, [](ImageMap& m) { m.use = ImageUse::Alpha; }};
    k[52] = {"rgb.png", ImageFileType::Png, true, [](ImageMap& m) { m.use = ImageUse::Alpha; }};
    k[53] = {"rgba.png", ImageFileType::Png, true, [](ImageMap& m) { m.interpolate = 2; }};
    k[54] = {"indexed.png", ImageFileType::Png, true, nullptr};
    k[55] = {"indexed.png", ImageFileType::Png, true, [](ImageMap& m) { m.use = ImageUse::Index; }};
    k[56] = {"indexed.png", ImageFileType::Png, true, [](ImageMap& m) { m.use = ImageUse::Alpha; }};
    k[57] = {"rgba.png", ImageFileType::Png, true, [](ImageMap& m) {
                 m.map_type = 1;
                 m.interpolate = 4;
                 m.once = true;
             }};
    return k;
}

}  // namespace

TEST_CASE("image_map and image_pattern match POV-Ray 3.7", "[image]") {
    std::ifstream in(kFolder + "povray_values.txt");
    REQUIRE(in);
    const auto all = cases();
    std::map<int, ImageMap> maps;
    std::string line;
    int rows = 0;
    double worst = 0.0;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        int n;
        Vec3 p;
        std::vector<double> v;
        if (!(s >> n >> p.x >> p.y >> p.z)) continue;
        for (double x; s >> x;) v.push_back(x);
        REQUIRE(all.count(n));
        if (!maps.count(n)) maps.emplace(n, prepare(all.at(n)));
        const ImageMap& m = maps.at(n);
        ++rows;
        INFO("case " << n << " at <" << p.x << ", " << p.y << ", " << p.z << ">");
        if (n < 50) {
            REQUIRE(v.size() == 5);
            const RGBFT c = image_map_colour(m, p);
            const double ours[5] = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit};
            for (int i = 0; i < 5; ++i) {
                INFO("channel " << i << ": ours " << ours[i] << ", POV-Ray " << v[size_t(i)]);
                const double e = std::fabs(ours[i] - v[size_t(i)]);
                worst = std::max(worst, e);
                CHECK(e < 2e-6);
            }
        } else {
            REQUIRE(v.size() == 1);
            const double ours = image_pattern_value(m, p);
            INFO("ours " << ours << ", POV-Ray " << v[0]);
            const double e = std::fabs(ours - v[0]);
            worst = std::max(worst, e);
            CHECK(e < 2e-6);
        }
    }
    CHECK(rows == 54 * 40);
    std::printf("image_map: %d POV-Ray values, largest difference %.3g\n", rows, worst);
}

TEST_CASE("load_image_map reports unreadable files", "[image]") {
    std::string err;
    CHECK_FALSE(load_image_map(kFolder + "no-such-file.png", ImageGammaOptions{}, err));
    CHECK(err.find("no-such-file.png") != std::string::npos);
}

TEST_CASE("filter and transmit per index need a palette image", "[image]") {
    ImageData img;
    img.width = img.height = 1;
    img.pixels = {0.5f, 0.5f, 0.5f, 1.0f};
    ImageMap m = make_image_map(img, false);
    CHECK_FALSE(set_index_filter(m, 0, 0.5));
    CHECK_FALSE(set_index_transmit(m, 0, 0.5));
    img.indexed = true;
    img.indices = {0};
    img.palette = {{0.1f, 0.2f, 0.3f, 1.0f}};
    m = make_image_map(img, false);
    CHECK(set_index_filter(m, 0, 0.5));
    CHECK_FALSE(set_index_filter(m, 1, 0.5));
    CHECK_FALSE(set_index_transmit(m, -1, 0.5));
}

TEST_CASE("bump_map normals match POV-Ray 3.7 (diffuse brightness under a parallel light)", "[image]") {
    std::ifstream in(kFolder + "povray_bump_values.txt");
    REQUIRE(in);
    ImageGammaOptions o;
    o.user_gamma = GammaCurve::power(1.0);
    o.colour_context = false;
    std::string err;
    const auto base = load_image_map(kFolder + "rgb.png", o, err);
    REQUIRE(base);
    std::string plane;
    double a, b, bump, value;
    int interp, rows = 0;
    double worst = 0.0;
    while (in >> plane >> a >> b >> bump >> interp >> value) {
        ImageMap m = *base;
        m.interpolate = interp;
        const bool z = plane == "z";
        const Vec3 p = z ? Vec3(a, b, 0) : Vec3(a, 0, b);
        const Vec3 n = glm::normalize(image_bump_normal(m, p, z ? Vec3(0, 0, 1) : Vec3(0, 1, 0), bump));
        const Vec3 light = glm::normalize(z ? Vec3(1000, 500, 2000) : Vec3(700, 1000, -300));
        const double ours = std::max(0.0, glm::dot(n, light));
        INFO(plane << " " << a << " " << b << " bump " << bump << " interpolate " << interp << ": ours " << ours
                   << ", POV-Ray " << value);
        worst = std::max(worst, std::fabs(ours - value));
        CHECK(std::fabs(ours - value) < 5e-4);  // POV-Ray's output is half float
        ++rows;
    }
    CHECK(rows == 96);
    std::printf("bump_map: %d POV-Ray renders, largest difference %.3g\n", rows, worst);
}

TEST_CASE("bump_map tilts the normal by the image's grey slope", "[image]") {
    // A 3x1 image dark-mid-bright from left to right; planar map on x, y.
    ImageData img;
    img.width = 3;
    img.height = 1;
    img.pixels = {0.0f, 0.0f, 0.0f, 1.0f, 0.5f, 0.5f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
    const ImageMap m = make_image_map(img, false);
    const Vec3 n(0, 0, -1);
    // Off the image with once: unchanged.
    ImageMap once = m;
    once.once = true;
    CHECK(image_bump_normal(once, Vec3(2, 0.5, 0), n, 1.0) == n);
    // Zero amount: the triangle is flat, the normal keeps its direction.
    const Vec3 flat = image_bump_normal(m, Vec3(0.5, 0.5, 0), n, 0.0);
    CHECK(glm::length(glm::cross(glm::normalize(flat), n)) < 1e-9);
    // A slope tilts it; the opposite amount tilts it the other way.
    const Vec3 a = glm::normalize(image_bump_normal(m, Vec3(0.5, 0.5, 0), n, 1.0));
    const Vec3 b = glm::normalize(image_bump_normal(m, Vec3(0.5, 0.5, 0), n, -1.0));
    CHECK(glm::length(glm::cross(a, n)) > 0.1);
    CHECK(glm::dot(a - n, b - n) < 0.0);
}
