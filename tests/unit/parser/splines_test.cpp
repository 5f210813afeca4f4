// SDL splines (parser/splines.cpp, scene/spline.hpp): the four interpolation rules at knots and
// between them, values worked out by hand (and printed identically by POV-Ray 3.7's #debug),
// calls with a type, copies, spline functions, and bad input.
#include <catch2/catch.hpp>

#include <cmath>

#include "helpers.hpp"
#include "scene/spline.hpp"

using test_parser::eval_vec;
using test_parser::parse_error;

namespace {

// Entries t = 0, 1, 3, 4, 6 with x values 0, 2, 3, 0, 1 (uneven spacing on purpose).
const std::string kSplines =
    "#declare L = spline { linear_spline 0,<0,1,2> 1,<2,0,1> 3,<3,3,0> 4,<0,1,-1> 6,<1,0,0> }\n"
    "#declare Q = spline { L quadratic_spline }\n"
    "#declare C = spline { L cubic_spline }\n"
    "#declare N = spline { L natural_spline }\n";

double x_at(const std::string& call) { return eval_vec(call, kSplines).x; }

}  // namespace

TEST_CASE("splines pass through their knots and hold the end values outside", "[splines]") {
    const double knots[] = {0, 1, 3, 4, 6};
    const double xs[] = {0, 2, 3, 0, 1};
    for (int i = 0; i < 5; ++i) {
        const std::string t = std::to_string(knots[i]);
        CHECK(x_at("L(" + t + ")") == Approx(xs[i]).margin(1e-12));
        CHECK(x_at("Q(" + t + ")") == Approx(xs[i]).margin(1e-12));
        CHECK(x_at("N(" + t + ")") == Approx(xs[i]).margin(1e-12));
    }
    CHECK(x_at("L(-5)") == 0.0);
    CHECK(x_at("Q(9)") == 1.0);
    CHECK(x_at("N(-1)") == 0.0);
    CHECK(x_at("N(7)") == 1.0);
    // Catmull-Rom cannot interpolate the first and last segments: it holds the second and the
    // next-to-last entries there
    CHECK(x_at("C(0)") == 2.0);
    CHECK(x_at("C(0.5)") == 2.0);
    CHECK(x_at("C(1)") == 2.0);
    CHECK(x_at("C(3)") == 3.0);
    CHECK(x_at("C(4.5)") == 0.0);  // entry 3 (t = 4) has x = 0
    CHECK(x_at("C(6)") == 0.0);
}

TEST_CASE("spline values between the knots", "[splines]") {
    CHECK(x_at("L(0.5)") == Approx(1.0));
    CHECK(x_at("L(2)") == Approx(2.5));
    // quadratic: the parabola through (0,0), (1,2), (3,3) at 0.5: Lagrange weights 1.25/3,
    // 0.625, -0.25/6 give 0.625*2 - 3*0.25/6 = 1.125
    CHECK(x_at("Q(0.5)") == Approx(1.125).epsilon(1e-12));
    // on [1,3] the parabola through t = 0, 1, 3 as well: at t = 2 it is 3
    CHECK(x_at("Q(2)") == Approx(3.0).epsilon(1e-12));
    // on [3,4] through t = 1, 3, 4: (2, 3, 0) at 3.5 -> 1.791666...
    CHECK(x_at("Q(3.5)") == Approx(1.0 * (0.5 * -0.5) / (-2 * -3) * 2 + 3 * (2.5 * -0.5) / (2 * -1) + 0).epsilon(1e-12));
    // Catmull-Rom on [1,3] at 1.5: s = 0.25, tangents 2.5 and -2.5 (chord slopes averaged,
    // times the length 2): 2*0.84375 + 3*0.15625 + 2.5*0.140625 + 2.5*0.046875 = 2.625
    CHECK(x_at("C(1.5)") == Approx(2.625).epsilon(1e-12));
    CHECK(x_at("C(2)") == Approx(3.125).epsilon(1e-12));
    // natural, as POV-Ray 3.7 prints it (`str(..., 0, 12)`)
    CHECK(x_at("N(0.5)") == Approx(1.007056451613).epsilon(1e-11));
    CHECK(x_at("N(2.5)") == Approx(3.677923387097).epsilon(1e-11));
    CHECK(x_at("N(5.5)") == Approx(0.094758064516).epsilon(1e-10));
}

TEST_CASE("a natural spline through three points by hand", "[splines]") {
    // (0,0), (1,1), (2,0): second derivative -3 in the middle, so on [0,1] S = 1.5 t - 0.5 t^3
    pov::Spline s;
    s.kind = pov::Spline::Kind::Natural;
    s.insert(0, {0, 0, 0, 0, 0});
    s.insert(2, {0, 0, 0, 0, 0});
    s.insert(1, {1, 0, 0, 0, 0});
    double out[5];
    s.eval(0.5, out);  // before prepare(): computed on the spot
    CHECK(out[0] == Approx(0.6875).epsilon(1e-14));
    s.prepare();
    s.eval(0.5, out);
    CHECK(out[0] == Approx(0.6875).epsilon(1e-14));
    s.eval(1.5, out);
    CHECK(out[0] == Approx(0.6875).epsilon(1e-14));
    // two points: a straight line
    pov::Spline two;
    two.kind = pov::Spline::Kind::Natural;
    two.insert(0, {1, 1, 0, 0, 0});
    two.insert(1, {3, 5, 0, 0, 0});
    two.prepare();
    two.eval(0.25, out);
    CHECK(out[0] == Approx(1.5));
    CHECK(out[1] == Approx(2.0));
}

TEST_CASE("spline entries: order, repeats, floats, terms", "[splines]") {
    // entries are sorted by t; a repeated t replaces the value, except a repeat of the last
    // t so far, which POV-Ray 3.7 ignores
    const std::string d = "#declare D = spline { linear_spline 0,<0,0> 1,<1,1> 1,<5,5> 0,<7,7> 2,<2,2> }\n";
    CHECK(eval_vec("<0,0,0> + D(0)", d).x == 7.0);
    CHECK(eval_vec("<0,0,0> + D(1)", d).x == 1.0);
    CHECK(eval_vec("<0,0,0> + D(1.5)", d).x == 1.5);
    // a float entry is a 2-vector of that float
    const std::string f = "#declare F = spline { 0, 1, 2, 3 }\n";  // linear by default
    CHECK(eval_vec("<0,0,0> + F(1)", f) == pov::Vec3(2, 2, 0));
    // a two-entry cubic spline gives the mean of its entries
    CHECK(eval_vec("S2(0.9)", "#declare S2 = spline { cubic_spline 0, <1,2,3> 1, <3,4,5> }").x == 2.0);
    // and with three entries the middle one everywhere
    CHECK(eval_vec("<0,0,0> + S3(1.5)", "#declare S3 = spline { cubic_spline 0, 1, 1, 4, 2, 8 }").x == 4.0);
}

TEST_CASE("S(t, type) evaluates a copy of another type, spline { S } copies", "[splines]") {
    CHECK(x_at("L(2, quadratic_spline)") == Approx(3.0).epsilon(1e-12));
    CHECK(x_at("Q(2, linear_spline)") == Approx(2.5));
    CHECK(x_at("L(1.5, cubic_spline)") == Approx(2.625).epsilon(1e-12));
    CHECK(x_at("L(0.5, natural_spline)") == Approx(1.007056451613).epsilon(1e-11));
    CHECK(x_at("L(0.5)") == Approx(1.0));  // the original is unchanged
    // a copy may add entries
    CHECK(eval_vec("E(2)", kSplines + "#declare E = spline { L 2, <9,9,9> }\n").x == 9.0);
}

TEST_CASE("spline functions", "[splines]") {
    const std::string fn = kSplines + "#declare G = function { spline { C } }\n";
    CHECK(eval_vec("G(1.5)", fn).x == Approx(2.625).epsilon(1e-12));
    // in a function body, through a member (POV-Ray prints 2.625 for C(2.5).y)
    CHECK(test_parser::eval_float("H(2.5, 0, 0)", fn + "#declare H = function { G(x).y }\n") ==
          Approx(2.625).epsilon(1e-12));
    CHECK(test_parser::eval_float("H(1.5, 0, 0)", fn + "#declare H = function { G(x).x + G(x).z }\n") ==
          Approx(2.625 + 0.703125).epsilon(1e-12));
}

TEST_CASE("splines in macros, as animation paths use them", "[splines]") {
    // a spline passed to a macro and called there; a #local set from a macro whose body is a
    // transform block lands in the calling macro's scope (transforms.inc Spline_Trans)
    const std::string m = kSplines +
                          "#macro MT(A) transform { translate A } #end\n"
                          "#macro Follow(S, T) #local M = MT(S(T)) transform { transform M } #end\n";
    const auto p = test_parser::parse(m + "sphere { 0, 1 transform { Follow(L, 0.5) } }\n");
    const pov::Vec3 c = p.scene.objects.back().transform.point(pov::Vec3(0, 0, 0));
    CHECK(c.x == Approx(1.0));
    CHECK(c.y == Approx(0.5));
    CHECK(c.z == Approx(1.5));
}

TEST_CASE("bad splines", "[splines]") {
    CHECK_THAT(parse_error("#declare S = spline { linear_spline }\n"),
               Catch::Contains("a spline must have at least one entry"));
    CHECK_THAT(parse_error("#declare S = spline { 0, <1,2> 1, <2,3> }\n#declare V = S(0.5, bezier_spline);\n"),
               Catch::Contains("expected linear_spline, quadratic_spline, cubic_spline or natural_spline"));
    CHECK_THAT(parse_error("#declare S = spline { 0, \"a\" }\n"),
               Catch::Contains("expected a float or vector as the spline's value"));
    CHECK_THAT(parse_error("#declare S = function(a) { spline { 0, 1 } }\n"),
               Catch::Contains("a spline function takes no parameter list"));
}
