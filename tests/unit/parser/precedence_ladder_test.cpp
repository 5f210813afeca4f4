// The precedence ladder shared by SDL expressions and function bodies
// (parser/precedence_ladder.hpp): corner cases of precedence and associativity, each read
// both ways, against the values POV-Ray 3.7.0.10 printed for the same text
// (`#debug str((expr),0,6)` and `#debug str(F(0,0,0),0,6)` with `#declare F = function { expr }`).
#include <catch2/catch.hpp>

#include <string>

#include "helpers.hpp"

using test_parser::parse;
using test_parser::parse_error;

namespace {

double printed(const std::string& scene) {
    const auto p = parse(scene);
    for (const std::string& m : p.messages)
        if (m.rfind("V=", 0) == 0) return std::stod(m.substr(2));
    FAIL("no value printed");
    return 0.0;
}

double sdl(const std::string& expr) {
    return printed("#debug concat(\"V=\", str((" + expr + "), 0, 12), \"\\n\")\n");
}

double function_body(const std::string& expr) {
    return printed("#declare F = function { " + expr + " }\n#debug concat(\"V=\", str(F(0,0,0), 0, 12), \"\\n\")\n");
}

struct Case {
    const char* expr;
    double sdl, fn;  // POV-Ray 3.7's values
};

}  // namespace

TEST_CASE("SDL and function bodies agree with POV-Ray on precedence and associativity", "[functions][expressions]") {
    // clang-format off
    const Case cases[] = {
        {"0 & 0 | 1",            1, 1},
        {"0 & 1 | 1",            1, 1},
        {"3 > 2 > 1",            0, 0},   // relations chain left to right
        {"1 < 2 < 3",            1, 1},
        {"2 = 2 = 1",            1, 1},
        {"1 != 2 = 1",           1, 1},
        {"2 >= 2 <= 0",          0, 0},
        {"1 + 2 = 3",            1, 1},   // + binds tighter than =
        {"0 | 0 = 0",            1, 1},   // = binds tighter than |
        {"0 & 1 = 1",            0, 0},
        {"8 / 2 / 2",            2, 2},
        {"8 / 2 * 2",            8, 8},
        {"2 - 3 - 4",           -5, -5},
        {"2 - -3",               5, 5},
        {"-2 * -3",              6, 6},
        {"-3 < -2",              1, 1},
        {"-2 - 2 * -2",          2, 2},
        {"2 * 3 - 4 / 8",      5.5, 5.5},
        {"1 - 2 < 0 & 3 > 2",    1, 1},
        {"6 / 3 - 1 > 0 | 0",    1, 1},
        // where the two languages differ in POV-Ray: SDL reads | and & at one level left to
        // right, the function parser puts & above |
        {"1 | 0 & 0",            0, 1},
        {"1 | 1 & 0",            0, 1},
        {"1 | 0 & 0 | 0",        0, 1},
    };
    // clang-format on
    for (const Case& c : cases) {
        INFO(c.expr);
        CHECK(sdl(c.expr) == c.sdl);
        CHECK(function_body(c.expr) == c.fn);
    }
}

TEST_CASE("SDL-only operators of the ladder: ?: and !", "[expressions]") {
    CHECK(sdl("!0 + 1") == 2.0);           // ! is unary: (!0) + 1
    CHECK(sdl("!1 * 0 + !0 * 2") == 2.0);
    CHECK(sdl("!2 < 1") == 1.0);
    CHECK(sdl("- - 2") == 2.0);            // any number of signs in a row in SDL
    CHECK(sdl("-!0") == -1.0);
    CHECK(sdl("0 ? 1 : 0 ? 2 : 3") == 3.0);  // ?: is right-associative
    CHECK(sdl("1 ? 0 : 1 ? 7 : 8") == 0.0);
    CHECK(sdl("1 ? 0 ? 4 : 5 : 6") == 5.0);
    CHECK(sdl("1 | 0 ? 5 : 6") == 5.0);      // ?: is the lowest level
    CHECK(sdl("0 & 1 ? 5 : 6") == 6.0);
    CHECK(sdl("-<1,2,3>.y") == -2.0);        // a member binds tighter than the sign
    CHECK(sdl("-<1,2,3>.y * 3") == -6.0);
}

TEST_CASE("function bodies reject what POV-Ray's function parser rejects", "[functions]") {
    // POV-Ray: "Expected 'operand', - found instead"
    CHECK(parse_error("#declare F = function { - - 2 }").find("expected an operand") != std::string::npos);
    CHECK(parse_error("#declare F = function { -+2 }").find("expected an operand") != std::string::npos);
    CHECK(parse_error("#declare F = function { !x }").find("'!' is not an operator") != std::string::npos);
    CHECK(parse_error("#declare F = function { x ? 1 : 2 }") != "");
    CHECK(function_body("-(-2)") == 2.0);  // a sign before a parenthesis is an operand
}
