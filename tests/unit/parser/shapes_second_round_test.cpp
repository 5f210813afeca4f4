// Parsing height_field, blob, prism and lathe (docs/shapes.md), and the trace() function.
#include <catch2/catch.hpp>

#include <filesystem>

#include "helpers.hpp"

using namespace pov;

TEST_CASE("blob: threshold, sphere and cylinder components with strength, component, transforms", "[parser][blob]") {
    const auto p = test_parser::parse(
        "blob { threshold 0.4 sphere { <1,0,0>, 2, strength 1.5 scale 2 } cylinder { 0, y, 0.5, -1 }\n"
        "  component 0.8, 1.2, <0,0,3> sturm hierarchy off pigment { rgb 1 } }");
    const auto& b = std::get<Blob>(p.scene.objects.at(0).geometry);
    CHECK(b.threshold == 0.4);
    REQUIRE(b.components.size() == 3);
    CHECK(b.components[0].strength == 1.5);
    CHECK(b.components[0].radius == 2.0);
    CHECK(b.components[0].transform.point(Vec3(1, 0, 0)) == Vec3(2, 0, 0));
    CHECK(b.components[1].cylinder);
    CHECK(b.components[1].strength == -1.0);
    CHECK(b.components[2].a == Vec3(0, 0, 3));
    CHECK(b.components[2].radius == 1.2);
    CHECK(b.sturm);
    CHECK(test_parser::parse_error("blob { threshold 1 }").find("at least one component") != std::string::npos);
    CHECK(test_parser::parse_error("blob { sphere { 0, 1, 1 texture { pigment { rgb 1 } } } }")
              .find("blob component textures") != std::string::npos);
}

TEST_CASE("prism: spline and sweep keywords, heights, closing as POV-Ray", "[parser][prism]") {
    const auto p = test_parser::parse(
        "prism { conic_sweep cubic_spline 1, 0.2, 7, <0,-1>, <1,0>, <0,1>, <-1,0>, <0,-1>, <1,0>, <0,1> open }\n"
        "prism { 0, 1, 3, <0,0>, <1,0>, <0,1> }\n"
        "prism { quadratic_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,1>, <2,2> }");
    const auto& a = std::get<Prism>(p.scene.objects.at(0).geometry);
    CHECK(a.conic);
    CHECK(a.spline == SplineType::Cubic);
    CHECK(a.h1 == 0.2);  // the heights in order
    CHECK(a.h2 == 1.0);
    CHECK(a.open);
    CHECK_FALSE(a.degenerate);
    const auto& b = std::get<Prism>(p.scene.objects.at(1).geometry);
    REQUIRE(b.points.size() == 4);  // a linear outline not closed is closed
    CHECK(b.points.back() == Vec2(0, 0));
    CHECK(std::get<Prism>(p.scene.objects.at(2).geometry).degenerate);  // a curved one is ignored
    CHECK(test_parser::parse_error("prism { cubic_spline 0, 1, 5, <0,0>, <1,0>, <1,1>, <0,1>, <0,0> }")
              .find("at least 6 points") != std::string::npos);
}

TEST_CASE("lathe: splines and POV-Ray's checks", "[parser][lathe]") {
    const auto p = test_parser::parse("lathe { bezier_spline 4, <0,0>, <1,0>, <1,1>, <0,1> sturm }");
    const auto& l = std::get<Lathe>(p.scene.objects.at(0).geometry);
    CHECK(l.spline == SplineType::Bezier);
    CHECK(l.points.size() == 4);
    CHECK(l.sturm);
    CHECK(test_parser::parse_error("lathe { quadratic_spline 2, <0,0>, <1,1> }").find("at least 3 points") !=
          std::string::npos);
    CHECK(test_parser::parse_error("lathe { 3, <0,0>, <-1,1>, <0,2> }").find("incorrect point in lathe") !=
          std::string::npos);
}

TEST_CASE("height_field: POV-Ray's heights from a grey PGM, water_level, smooth", "[parser][height_field]") {
    const auto dir = std::filesystem::temp_directory_path() / "povtrace_hf_test";
    std::filesystem::create_directories(dir);
    const auto file = dir / "hf.pgm";
    {
        FILE* f = std::fopen(file.string().c_str(), "wb");
        REQUIRE(f);
        const unsigned char px[6] = {0, 51, 255, 102, 204, 153};
        std::fprintf(f, "P5\n3 2\n255\n");
        std::fwrite(px, 1, 6, f);
        std::fclose(f);
    }
    const auto p = test_parser::parse("height_field { pgm \"" + file.string() + "\" water_level 0.25 smooth hierarchy }");
    const auto& h = std::get<HeightField>(p.scene.objects.at(0).geometry);
    CHECK(h.w == 3);
    CHECK(h.h == 2);
    CHECK(h.water_level == 0.25);
    CHECK(h.smooth);
    REQUIRE(h.heights->size() == 6);
    CHECK((*h.heights)[0] == 0.0);
    CHECK((*h.heights)[2] == 65535.0);  // grey * 65535
    CHECK((*h.heights)[1] == std::trunc(double(float(51.0f / 255.0f) * 65535.0f)));
    CHECK(test_parser::parse_error("height_field { png \"no-such-file.png\" }").find("cannot find") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("trace(): the first hit and its outward normal, <0,0,0> on a miss", "[parser][trace]") {
    const auto p = test_parser::parse(
        "#declare S = union { sphere { <0,0,5>, 1 } box { <-1,-1,-1>, <1,1,1> translate <0,0,10> } }\n"
        "#declare N = <9,9,9>;\n"
        "#declare P = trace(S, <0,0,0>, <0,0,2>, N);\n"
        "sphere { P, 1 } sphere { N, 1 }\n"
        "#declare M = <9,9,9>;\n"
        "#declare Q = trace(S, <0,5,0>, z, M);\n"
        "sphere { Q, 1 } sphere { M, 1 }\n"
        "#declare B = blob { threshold 0.5 sphere { 0, 2, 1 } }\n"
        "sphere { trace(B, <-5,0,0>, x), 1 }\n"
        "sphere { min_extent(B), 1 }");
    const auto at = [&](std::size_t i) { return std::get<Sphere>(p.scene.objects.at(i).geometry).center; };
    CHECK(at(0).z == Approx(4.0));
    CHECK(at(1) == Vec3(0, 0, -1));
    CHECK(at(2) == Vec3(0.0));
    CHECK(at(3) == Vec3(0.0));
    const double d = 2.0 * std::sqrt(1.0 - std::sqrt(0.5));
    CHECK(at(4).x == Approx(-d));
    CHECK(at(5) == Vec3(-2.0));
}
