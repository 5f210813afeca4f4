// The function language: parsing, the compiler and its evaluator, SDL calls, POV-Ray's
// internal functions against the values POV-Ray 3.7 prints (functions/make_internal_values.sh).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "helpers.hpp"
#include "tracer/function/program.hpp"

using test_parser::parse;
using test_parser::parse_error;

namespace {

// The value of expression `call` (an SDL call of functions declared in `decl`).
double value(const std::string& decl, const std::string& call) {
    const auto p = parse(decl + "\n#debug concat(\"V=\", str(" + call + ", 0, 15), \"\\n\")\n");
    for (const std::string& m : p.messages)
        if (m.rfind("V=", 0) == 0) return std::stod(m.substr(2));
    FAIL("no value printed");
    return 0.0;
}

// The function of the scene's only isosurface.
std::shared_ptr<const pov::fn::Function> iso_function(const std::string& body) {
    const auto p = parse("#include \"functions.inc\"\nisosurface { function { " + body + " } }\n");
    REQUIRE(p.scene.objects.size() == 1);
    const auto* iso = std::get_if<pov::Isosurface>(&p.scene.objects[0].geometry);
    REQUIRE(iso != nullptr);
    return iso->function;
}

}  // namespace

TEST_CASE("function bodies follow POV-Ray's precedence", "[functions]") {
    CHECK(value("#declare F = function { 1 + 2 * 3 - 4 / 2 }", "F(0,0,0)") == 5.0);
    CHECK(value("#declare F = function { x - y - z }", "F(1,2,3)") == -4.0);     // left to right
    CHECK(value("#declare F = function { x / y / z }", "F(8,2,2)") == 2.0);
    CHECK(value("#declare F = function { 2 < 1 + 2 }", "F(0,0,0)") == 1.0);      // + before <
    CHECK(value("#declare F = function { 1 | 0 & 0 }", "F(0,0,0)") == 1.0);      // & before |
    CHECK(value("#declare F = function { (1 | 0) & 0 }", "F(0,0,0)") == 0.0);
    CHECK(value("#declare F = function { 3 = 1 + 2 }", "F(0,0,0)") == 1.0);
    CHECK(value("#declare F = function { -x * -y }", "F(2,3,0)") == 6.0);
    CHECK(value("#declare F = function { -2 * 3 + 1 }", "F(0,0,0)") == -5.0);
    CHECK(value("#declare F = function { 1 != 2 & 2 >= 2 & 2 <= 1 }", "F(0,0,0)") == 0.0);
}

TEST_CASE("function parameters, u and v, declared floats", "[functions]") {
    CHECK(value("#declare F = function(a, b, c) { a * 100 + b * 10 + c }", "F(1,2,3)") == 123.0);
    CHECK(value("#declare F = function { u * 10 + v }", "F(1,2,3)") == 12.0);
    CHECK(value("#declare K = 4; #declare F = function { x * K }", "F(2,0,0)") == 8.0);
    CHECK(value("#declare V = <1,2,3>; #declare F = function { x * V.y }", "F(5,0,0)") == 10.0);
    CHECK(value("#declare G = function(a) { a * a } #declare F = function(a, b) { G(a) + G(b) }", "F(3,4)") == 25.0);
}

TEST_CASE("select with 3 and 4 arguments", "[functions]") {
    const std::string s3 = "#declare S = function(a) { select(a, 10, 20) }";
    CHECK(value(s3, "S(-1)") == 10.0);
    CHECK(value(s3, "S(0)") == 20.0);
    CHECK(value(s3, "S(1)") == 20.0);
    const std::string s4 = "#declare S = function(a) { select(a, 10, 20, 30) }";
    CHECK(value(s4, "S(-0.5)") == 10.0);
    CHECK(value(s4, "S(0)") == 20.0);
    CHECK(value(s4, "S(2)") == 30.0);
}

TEST_CASE("sum and prod", "[functions]") {
    CHECK(value("#declare F = function { sum(i, 1, 4, i * i) }", "F(0,0,0)") == 30.0);
    CHECK(value("#declare F = function { prod(i, 1, 5, i) }", "F(0,0,0)") == 120.0);
    CHECK(value("#declare F = function { sum(i, 1, 3, x * i) }", "F(2,0,0)") == 12.0);
    CHECK(value("#declare F = function { sum(i, 1, 3, sum(j, 1, i, j)) }", "F(0,0,0)") == 10.0);
    CHECK(value("#declare F = function { sum(i, 1, x, 1) }", "F(2.5,0,0)") == 2.0);  // i = 1, 2 (while i <= 2.5)
    CHECK(value("#declare F = function { sum(i, 3, 1, 1) }", "F(0,0,0)") == 0.0);
}

TEST_CASE("maths built-ins", "[functions]") {
    CHECK(value("#declare F = function { pow(x, 3) + sqr(y) + abs(z) }", "F(2,3,-4)") == 8.0 + 9.0 + 4.0);
    CHECK(value("#declare F = function { mod(x, y) }", "F(7,3,0)") == 1.0);
    CHECK(value("#declare F = function { div(x, y) }", "F(-7,2,0)") == -3.0);
    CHECK(value("#declare F = function { int(x) + floor(y) + ceil(z) }", "F(-1.5,-1.5,1.2)") == -1.0 - 2.0 + 2.0);
    CHECK(value("#declare F = function { min(x, y, z) + max(x, y, z) }", "F(3,-1,2)") == 2.0);
    CHECK(value("#declare F = function { log(x) + ln(exp(y)) }", "F(100,2,0)") == Approx(4.0));
    CHECK(value("#declare F = function { atan2(x, y) }", "F(1,1,0)") == Approx(std::atan2(1.0, 1.0)));
    CHECK(value("#declare F = function { degrees(radians(x)) }", "F(90,0,0)") == Approx(90.0));
}

TEST_CASE("folded and unfolded programs agree", "[functions]") {
    const auto f = iso_function(
        "pow(x, 5) + pow(y, 2) * 3 * 4 - pow(z, 0) + sqr(x + y) + select(2 - 3, 1 + 1, x) * sin(pi / 6) + "
        "sum(i, 1, 3, pow(x * i, 3) + 2 * 3) + f_sphere(x, y, z, 0.5 + 0.5) + (x * y) + (x * y) + min(1, 2, x)");
    pov::fn::CompileOptions on, off;
    off.fold = false;
    const auto a = pov::fn::compile(*f, on);
    const auto b = pov::fn::compile(*f, off);
    CHECK(a->size() < b->size());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int i = 0; i < 200; ++i) {
        const double x = u(rng), y = u(rng), z = u(rng);
        const double fa = (*a)(x, y, z), fb = (*b)(x, y, z);
        CHECK(fa == Approx(fb).epsilon(1e-12));
        const double expect = std::pow(x, 5) + y * y * 12 - 1 + (x + y) * (x + y) + 2 * 0.5 +
                              (std::pow(x, 3) + 6 + std::pow(2 * x, 3) + 6 + std::pow(3 * x, 3) + 6) +
                              (std::sqrt(x * x + y * y + z * z) - 1) + 2 * x * y + std::min(1.0, x);
        CHECK(fa == Approx(expect).epsilon(1e-9));
    }
}

TEST_CASE("domain errors give inf or NaN and do not stop", "[functions]") {
    CHECK(std::isinf(value("#declare F = function { 1 / x }", "F(0,0,0)")));
    const auto f = iso_function("sqrt(x) + ln(y)");
    const auto p = pov::fn::compile(*f);
    CHECK(std::isnan((*p)(-1, 1, 0)));
    CHECK(std::isinf((*p)(1, 0, 0)));
}

TEST_CASE("pattern and pigment functions", "[functions]") {
    // gradient x, value in [0, 1): the fraction of x
    CHECK(value("#declare P = function { pattern { gradient x } }", "P(0.25, 0, 0)") == Approx(0.25));
    const std::string pig = "#declare P = function { pigment { gradient x color_map { [0 rgb <0, 0, 1>] [1 rgb <1, 0, 0>] } } }";
    CHECK(value(pig, "P(0.5, 0, 0).red") == Approx(0.5));
    CHECK(value(pig, "P(0.5, 0, 0).blue") == Approx(0.5));
    CHECK(value(pig + " #declare G = function { P(x, y, z).red * 2 }", "G(0.25, 0, 0)") == Approx(0.5));
    CHECK(value(pig + " #declare G = function { P(x, y, z).gray }", "G(0, 0, 0)") == Approx(0.114));
    CHECK(value("#declare T = function { transform { translate <1, 2, 3> } } #declare G = function { T(x, y, z).y }",
                "G(0, 5, 0)") == Approx(7.0));
}

TEST_CASE("internal functions match POV-Ray 3.7's values", "[functions]") {
    const std::string dir = std::string(POVTRACE_SOURCE_DIR) + "/tests/unit/parser/functions/";
    std::ifstream scene_file(dir + "internal_functions.pov");
    std::stringstream scene;
    scene << scene_file.rdbuf();
    std::ifstream expected(dir + "internal_functions_povray.txt");
    REQUIRE(expected.good());
    const auto p = parse(scene.str());
    std::vector<std::string> ours;
    for (const std::string& m : p.messages)
        if (!m.empty() && std::isdigit(static_cast<unsigned char>(m[0]))) ours.push_back(m);
    std::string line;
    std::size_t i = 0;
    int compared = 0;
    while (std::getline(expected, line)) {
        REQUIRE(i < ours.size());
        std::istringstream e(line), o(ours[i++]);
        int ne, no;
        double ve, vo;
        e >> ne >> ve;
        o >> no >> vo;
        INFO("internal(" << ne << ") " << pov::fn::internal_name(ne));
        CHECK(ne == no);
        CHECK(vo == Approx(ve).margin(2e-12).epsilon(1e-11));
        ++compared;
    }
    CHECK(compared == 156);  // 78 functions at two points each
}

TEST_CASE("function errors name the place", "[functions]") {
    CHECK_THAT(parse_error("#declare F = function { x + foo }"),
               Catch::Contains("test.pov:1:29") && Catch::Contains("undefined identifier 'foo' in a function"));
    CHECK_THAT(parse_error("#declare F = function(a) { a }\n#declare G = function { F(x, y) }"),
               Catch::Contains("test.pov:2:25") && Catch::Contains("takes 1 parameter, not 2"));
    CHECK_THAT(parse_error("#declare F = function { x }\n#declare A = F + 1;"),
               Catch::Contains("test.pov:2:") && Catch::Contains("found a function"));
    CHECK_THAT(parse_error("#declare F = function { internal(999) }"),
               Catch::Contains("no such internal function"));
    CHECK_THAT(parse_error("#declare P = function { pigment { rgb 1 } }\n#declare G = function { P(x, y, z) }"),
               Catch::Contains("a member"));
    CHECK_THAT(parse_error("#declare P = function { pigment { rgb 1 } }\n#declare G = function { P(x, y, z).foo }"),
               Catch::Contains("no member"));
}

TEST_CASE("a function too complex once inlined is an error, not a hang", "[functions]") {
    std::string s = "#declare F0 = function { x }\n";
    for (int i = 1; i <= 24; ++i)
        s += "#declare F" + std::to_string(i) + " = function { F" + std::to_string(i - 1) + "(x, y, z) + F" +
             std::to_string(i - 1) + "(y, x, z) }\n";
    s += "#declare A = F24(1, 2, 3);\n";
    CHECK_THAT(parse_error(s), Catch::Contains("test.pov:26:14") && Catch::Contains("function too complex"));
}

TEST_CASE("a pattern function of pigment_pattern reads the pigment's grey", "[functions]") {
    // POV-Ray 3.7 prints 1.000000 and 0.986699 (incdemo/func_gradient.pov's fn_test): agate is
    // 0.9867 there, past the map's 0.6 entry, so the pigment is white
    const std::string decl =
        "#declare F = function { pattern { pigment_pattern { agate color_map { [0.4 rgb 0] [0.6 rgb 1] } scale 0.8 } } }\n"
        "#declare G = function { pattern { agate scale 0.8 } }\n";
    CHECK(value("global_settings { noise_generator 1 }\n" + decl, "F(0.1, 0.2, 0)") == Approx(1.0));
    CHECK(value("global_settings { noise_generator 1 }\n" + decl, "G(0.1, 0.2, 0)") == Approx(0.986699).margin(1e-6));
}
