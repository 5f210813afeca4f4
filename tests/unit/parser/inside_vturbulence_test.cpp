// inside(object, point) and vturbulence(lambda, omega, octaves, point) at parse time
// (parser/trace.cpp, parser/functions.cpp). The expected values are what POV-Ray 3.7 prints
// for the same calls with #debug (inside() answers checked by hand against the shapes too).
#include <catch2/catch.hpp>

#include "helpers.hpp"

using test_parser::eval_float;
using test_parser::eval_vec;
using test_parser::parse_error;

namespace {
const std::string kObjects =
    "#declare U = union { sphere { 0, 1 } box { <0.5,-0.2,-0.2>, <2,0.2,0.2> } }\n"
    "#declare D = difference { box { -1, 1 } sphere { 0, 0.8 } translate x*3 }\n"
    "#declare I = intersection { sphere { 0, 1 } plane { y, 0 } scale <2,1,1> }\n"
    "#declare C = sphere { 0, 1 clipped_by { plane { x, 0 } } }\n"
    "#declare N = sphere { 0, 1 inverse }\n"
    "#declare M = merge { sphere { 0, 1 } sphere { x, 1 } rotate z*90 }\n";

double in(const std::string& obj, const std::string& point) {
    return eval_float("1 + inside(" + obj + ", " + point + ")", kObjects) - 1;
}
}  // namespace

TEST_CASE("inside() uses the exact inside test of CSG, clipped_by, inverse, transforms", "[inside]") {
    CHECK(in("U", "<0,0,0>") == 1);
    CHECK(in("U", "<1.8,0,0>") == 1);    // in the box only
    CHECK(in("U", "<1.8,0.3,0>") == 0);
    CHECK(in("U", "<0,1.01,0>") == 0);
    CHECK(in("D", "<3,0,0>") == 0);      // in the hole
    CHECK(in("D", "<3.9,0.9,0.9>") == 1);
    CHECK(in("D", "<4.1,0,0>") == 0);
    CHECK(in("D", "<3.85,0,0>") == 1);
    CHECK(in("I", "<1.5,-0.1,0>") == 1);  // scaled: the ellipsoid reaches x = 2
    CHECK(in("I", "<1.5,0.1,0>") == 0);   // above the plane
    CHECK(in("I", "<0,-0.5,0>") == 1);
    CHECK(in("I", "<2.1,-0.1,0>") == 0);
    CHECK(in("C", "<-0.5,0,0>") == 1);
    CHECK(in("C", "<0.5,0,0>") == 0);     // clipped away
    CHECK(in("N", "<0,0,0>") == 0);
    CHECK(in("N", "<2,0,0>") == 1);
    CHECK(in("M", "<0,1.5,0>") == 1);     // the second sphere turned onto +y
    CHECK(in("M", "<1.5,0,0>") == 0);
}

TEST_CASE("inside() in a loop, as advanced/biscuit.pov uses it", "[inside]") {
    // count grid points inside a unit sphere: 7^3 grid at spacing 0.5 from -1.5 to 1.5
    const auto p = test_parser::parse(
        "#declare S = sphere { 0, 1 }\n#declare K = 0;\n"
        "#for (X, -1.5, 1.5, 0.5) #for (Y, -1.5, 1.5, 0.5) #for (Z, -1.5, 1.5, 0.5)\n"
        "  #if (inside(S, <X, Y, Z>)) #declare K = K + 1; #end\n"
        "#end #end #end\n#debug concat(\"K=\", str(K, 0, 0), \"\\n\")\n");
    // |p| < 1 with coordinates in {0, +-0.5}: 1 + 6 + 12 + 8 = 27 (|<.5,.5,.5>| = 0.87)
    CHECK(test_parser::joined(p.messages).find("K=27") != std::string::npos);
}

TEST_CASE("vturbulence() is POV-Ray's DTurbulence", "[inside]") {
    const pov::Vec3 v1 = eval_vec("vturbulence(2, 0.5, 6, <0.3, 0.7, 1.1>)");
    CHECK(v1.x == Approx(0.344564479963).margin(1e-11));
    CHECK(v1.y == Approx(-0.261186792178).margin(1e-11));
    CHECK(v1.z == Approx(-0.078804351206).margin(1e-11));
    // octaves truncated (2.7 -> 2) and held to 10 (40 -> 10)
    const pov::Vec3 v2 = eval_vec("vturbulence(3, 0.25, 2.7, <-1.25, 4.5, 0.125>)");
    CHECK(v2.x == Approx(-0.248237990722).margin(1e-11));
    CHECK(v2.y == Approx(0.149976452537).margin(1e-11));
    CHECK(v2.z == Approx(-0.230768219355).margin(1e-11));
    const pov::Vec3 v3 = eval_vec("vturbulence(2, 0.5, 40, <5.5, -2.25, 3>)");
    CHECK(v3.x == Approx(0.410668343750).margin(1e-11));
    CHECK(v3.y == Approx(-0.212050067969).margin(1e-11));
    CHECK(v3.z == Approx(-0.436874630078).margin(1e-11));
}

TEST_CASE("bad inside() calls", "[inside]") {
    CHECK_THAT(parse_error("#declare A = 1;\n#declare B = inside(A, <0,0,0>);\n"),
               Catch::Contains("expected an object identifier in inside()"));
    CHECK_THAT(parse_error("#declare S = sphere { 0, 1 }\n#declare B = inside(S);\n"),
               Catch::Contains("expected"));
}
