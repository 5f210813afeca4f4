// Parsing height_field from a function and from a pot file, sphere_sweep, ovus and poly orders
// above 8 (docs/shapes.md). The height values were measured with POV-Ray 3.7's trace() on the
// same fields, or follow from its 16-bit storage as described in docs/shapes.md.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>

#include "helpers.hpp"

using namespace pov;

TEST_CASE("height_field function: POV-Ray's 16-bit heights of a float function, wrapped", "[parser][height_field]") {
    const auto p = test_parser::parse("height_field { function 3, 2 { x * 1.2 - 0.1 } smooth }");
    const auto& h = std::get<HeightField>(p.scene.objects.at(0).geometry);
    REQUIRE(h.w == 3);
    REQUIRE(h.h == 2);
    CHECK(h.smooth);
    REQUIRE(h.heights->size() == 6);
    // POV-Ray 3.7 (trace() at x = 0.001 of such a field: 58930.57 = 58983 + 0.002 (32767 - 58983)):
    // -0.1 wraps to 65536 - 6553, 0.5 gives 32767, 1.1 wraps to 72088 - 65536
    CHECK((*h.heights)[0] == 58983.0);
    CHECK((*h.heights)[1] == 32767.0);
    CHECK((*h.heights)[2] == 6552.0);
    CHECK((*h.heights)[3] == 58983.0);  // the function does not depend on y: both rows alike
}

TEST_CASE("height_field function: a pigment function's grey of 16-bit channels", "[parser][height_field]") {
    const auto p = test_parser::parse(
        "height_field { function 3, 3 { pigment { gradient x color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.2>] } } } }");
    const auto& h = std::get<HeightField>(p.scene.objects.at(0).geometry);
    REQUIRE(h.heights->size() == 9);
    // POV-Ray 3.7: trace() at x = 0.001 gives 40.256, i.e. 0.002 * 20128
    CHECK((*h.heights)[0] == 0.0);
    CHECK((*h.heights)[1] == 20128.0);
    CHECK(test_parser::parse_error("height_field { function 1, 5 { x } }").find("at least 2 x 2") != std::string::npos);
    CHECK(test_parser::parse_error("height_field { function 4, 4 x }").find("missing {") != std::string::npos);
}

TEST_CASE("height_field pot: the left half's indices are the high bytes, the right half's the low", "[parser][height_field]") {
    const auto dir = std::filesystem::temp_directory_path() / "povtrace_pot_test";
    std::filesystem::create_directories(dir);
    const auto file = dir / "field.pot";
    {
        // a 4 x 2 GIF (2 x 2 heights): 9-bit LZW codes, every pixel a literal after a clear
        const unsigned char idx[8] = {1, 200, 7, 0, 255, 3, 128, 9};
        std::vector<unsigned char> g = {'G', 'I', 'F', '8', '9', 'a', 4, 0, 2, 0, 0xF7, 0, 0};
        for (int i = 0; i < 256; ++i) g.insert(g.end(), {(unsigned char)i, (unsigned char)i, (unsigned char)i});
        g.insert(g.end(), {',', 0, 0, 0, 0, 4, 0, 2, 0, 0, 8});
        std::vector<int> codes = {256};
        for (unsigned char c : idx) codes.push_back(c);
        codes.push_back(257);
        std::vector<unsigned char> data;
        unsigned acc = 0;
        int nbits = 0;
        for (int c : codes) {
            acc |= unsigned(c) << nbits;
            nbits += 9;
            while (nbits >= 8) {
                data.push_back((unsigned char)(acc & 0xFF));
                acc >>= 8;
                nbits -= 8;
            }
        }
        if (nbits > 0) data.push_back((unsigned char)acc);
        g.push_back((unsigned char)data.size());
        g.insert(g.end(), data.begin(), data.end());
        g.insert(g.end(), {0, 0x3B});
        FILE* f = std::fopen(file.string().c_str(), "wb");
        REQUIRE(f);
        std::fwrite(g.data(), 1, g.size(), f);
        std::fclose(f);
    }
    const auto p = test_parser::parse("height_field { pot \"" + file.string() + "\" water_level 0.1 }");
    const auto& h = std::get<HeightField>(p.scene.objects.at(0).geometry);
    REQUIRE(h.w == 2);
    REQUIRE(h.h == 2);
    CHECK(h.water_level == 0.1);
    CHECK((*h.heights)[0] == 1.0 * 256 + 7);
    CHECK((*h.heights)[1] == 200.0 * 256 + 0);
    CHECK((*h.heights)[2] == 255.0 * 256 + 128);
    CHECK((*h.heights)[3] == 3.0 * 256 + 9);
    CHECK(test_parser::parse_error("height_field { pot \"no-such-file.pot\" }").find("cannot find") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("sphere_sweep: the three splines, spheres and tolerance as POV-Ray reads them", "[parser][sphere_sweep]") {
    const auto p = test_parser::parse(
        "sphere_sweep { linear_spline 2, <0,0,0>, 1, <1,0,0>, 0.5 tolerance 0.01 }\n"
        "sphere_sweep { b_spline, 4, <0,0,0>, 1 <1,0,0>, 0.5, <2,0,0>, 1, <3,1,0> 1 }\n"
        "sphere_sweep { cubic_spline 4.7, <0,0,0>, 1, <1,0,0>, 0.5, <2,0,0>, 1, <3,1,0>, 1 scale 2 }");
    const auto& a = std::get<SphereSweep>(p.scene.objects.at(0).geometry);
    CHECK(a.spline == SweepSpline::Linear);
    REQUIRE(a.centers.size() == 2);
    CHECK(a.radii[1] == 0.5);
    CHECK(a.tolerance == 0.01);
    CHECK(std::get<SphereSweep>(p.scene.objects.at(1).geometry).spline == SweepSpline::BSpline);
    const auto& c = std::get<SphereSweep>(p.scene.objects.at(2).geometry);
    CHECK(c.spline == SweepSpline::CatmullRom);
    CHECK(c.centers.size() == 4);  // the count is truncated, as POV-Ray's (int) cast
    CHECK(test_parser::parse_error("sphere_sweep { linear_spline 1, <0,0,0>, 1 }").find("too few modeling spheres") !=
          std::string::npos);
    CHECK(test_parser::parse_error("sphere_sweep { b_spline 3, <0,0,0>, 1, <1,0,0>, 1, <2,0,0>, 1 }")
              .find("too few modeling spheres") != std::string::npos);
    CHECK(test_parser::parse_error("sphere_sweep { 2, <0,0,0>, 1, <1,0,0>, 1 }").find("type of interpolation") !=
          std::string::npos);
}

TEST_CASE("ovus: both radii, and POV-Ray's sphere for a top radius of twice the bottom", "[parser][ovus]") {
    const auto p = test_parser::parse("ovus { 1, 0.6 } ovus { 0.5, 1 translate x }");
    const auto& o = std::get<Ovus>(p.scene.objects.at(0).geometry);
    CHECK(o.bottom == 1.0);
    CHECK(o.top == 0.6);
    const auto& s = std::get<Sphere>(p.scene.objects.at(1).geometry);
    CHECK(s.center == Vec3(0, 0.5, 0));
    CHECK(s.radius == 1.0);
    CHECK(test_parser::parse_error("ovus { -1, 0.5 }").find("must be positive") != std::string::npos);
}

TEST_CASE("poly: orders up to POV-Ray's 35", "[parser][poly]") {
    // order 9 has 220 coefficients: x^9 first, the constant last
    std::string c = "1";
    for (int i = 1; i < 220; ++i) c += i == 219 ? ", -1" : ", 0";
    const auto p = test_parser::parse("poly { 9, <" + c + "> sturm }");
    const auto& q = std::get<Poly>(p.scene.objects.at(0).geometry);
    CHECK(q.order == 9);
    REQUIRE(q.terms.size() == 2);
    CHECK(q.terms[0].i == 9);
    CHECK(q.terms[1].i == 0);
    CHECK(q.terms[1].c == -1.0);
    CHECK(test_parser::parse_error("poly { 36, <1> }").find("from 2 to 35") != std::string::npos);
}

TEST_CASE("min_extent and max_extent of sphere_sweep, ovus and superellipsoid are POV-Ray's boxes", "[parser][extent]") {
    // the values POV-Ray 3.7 prints for the same objects (its boxes are single precision)
    const std::string decl =
        "#declare A = sphere_sweep { cubic_spline 4, <0,0,0>, 1, <1,0,0>, 0.5, <2,0,0>, 1, <3,1,0>, 0.25 }\n"
        "#declare B = sphere_sweep { linear_spline 2, <0,0,0>, 1, <1,2,0>, 0.5 translate x }\n"
        "#declare C = ovus { 1, 0.6 }\n"
        "#declare D = ovus { 0.6, 1 }\n"
        "#declare E = superellipsoid { <0.5, 0.5> scale 2 }\n";
    auto check = [&](const char* name, Vec3 lo, Vec3 hi) {
        INFO(name);
        const Vec3 a = test_parser::eval_vec(std::string("min_extent(") + name + ")", decl);
        const Vec3 b = test_parser::eval_vec(std::string("max_extent(") + name + ")", decl);
        for (int i = 0; i < 3; ++i) {
            CHECK(a[i] == Approx(lo[i]).margin(2e-6));
            CHECK(b[i] == Approx(hi[i]).margin(2e-6));
        }
    };
    check("A", Vec3(-2, -2, -2), Vec3(4, 2, 2));
    check("B", Vec3(0, -1, -1), Vec3(2.5, 2.5, 1));
    check("C", Vec3(-1.0002, -1, -1.0002), Vec3(1.0002, 1.6, 1.0002));
    check("D", Vec3(-1.133975, -0.6, -1.133975), Vec3(1.133975, 1.6, 1.133975));
    check("E", Vec3(-2.0002), Vec3(2.0002));
}
