#include <catch2/catch.hpp>

#include <cmath>

#include "helpers.hpp"

using namespace test_parser;

TEST_CASE("operator precedence", "[expressions]") {
    // comparisons, & | and ?: are read inside parentheses only, as in POV-Ray (see below)
    CHECK(eval_float("1 + 2 * 3") == 7.0);
    CHECK(eval_float("(1 + 2) * 3") == 9.0);
    CHECK(eval_float("10 - 4 - 3") == 3.0);   // left associative
    CHECK(eval_float("8 / 4 / 2") == 1.0);
    CHECK(eval_float("-2 * -3") == 6.0);
    CHECK(eval_float("(2 + 3 > 4)") == 1.0);    // relations bind looser than +
    CHECK(eval_float("(1 < 2 & 3 < 2)") == 0.0);  // & looser than relations
    CHECK(eval_float("(0 & 1 | 1)") == 1.0);    // | looser than &
    CHECK(eval_float("(1 = 1 ? 5 : 6)") == 5.0);
    CHECK(eval_float("(0 ? 5 : 1 ? 7 : 8)") == 7.0);
    CHECK(eval_float("!0 + !5") == 1.0);
    CHECK(eval_float("(2 != 3)") == 1.0);
    CHECK(eval_float("(2 <= 2)") == 1.0);
    CHECK(eval_float("(3 >= 4)") == 0.0);
}

TEST_CASE("outside parentheses '<' after a complete float starts the next vector", "[expressions][compat]") {
    // language/... scenes write `cone { <0,0.5,0>, 0.75 <0,10,0>, 0.5 }`
    auto p = parse("cone { <0, 0.5, 0>, 0.75 <0, 10, 0>, 0.5 }");
    const auto& c = std::get<pov::Cone>(p.scene.objects.at(0).geometry);
    CHECK(c.base_radius == 0.75);
    CHECK(c.cap == pov::Vec3(0, 10, 0));
    CHECK(c.cap_radius == 0.5);
    // an expression before the vector, and a float identifier
    auto q = parse("#declare R = 2; cylinder { <0, 0, 0> <0, 1, 0> R * 0.5 + 1 } sphere { <1, 2, 3> R }");
    CHECK(std::get<pov::Cylinder>(q.scene.objects.at(0).geometry).radius == 2.0);
    CHECK(std::get<pov::Sphere>(q.scene.objects.at(1).geometry).radius == 2.0);
    // inside parentheses and function arguments it compares
    CHECK(eval_float("(1 < 2)") == 1.0);
    CHECK(eval_float("max(3 < 2, 0.5)") == 0.5);
    CHECK(eval_float("select(1 > 2, 4, 5)") == 5.0);
    CHECK(eval_float("X", "#declare X = (2 < 3 ? 7 : 8);") == 7.0);
    CHECK(eval_float("X", "#if (1 < 2 & 2 > 1) #declare X = 1; #else #declare X = 0; #end") == 1.0);
    CHECK(eval_float("X", "#declare I = 0; #while (I < 3) #declare I = I + 1; #end #declare X = I;") == 3.0);
    CHECK(eval_float("X", "#switch (1) #case (2 > 1) #declare X = 5; #break #else #declare X = 6; #end") == 5.0);
    // a vector component is a sum of terms again, even inside parentheses
    CHECK(eval_vec("(<1 + 1, 2, 3>)") == pov::Vec3(2, 2, 3));
    // a comparison outside parentheses is an error, as in POV-Ray
    CHECK(parse_error("#declare X = 1 < 2;").find("test.pov:1:16:") != std::string::npos);
    CHECK(parse_error("sphere { 0, 1 = 1 }") != "");
}

TEST_CASE("built-in float functions", "[expressions]") {
    CHECK(eval_float("abs(-2.5)") == 2.5);
    CHECK(eval_float("sqrt(16)") == 4.0);
    CHECK(eval_float("pow(2, 10)") == 1024.0);
    CHECK(eval_float("mod(7, 3)") == 1.0);
    CHECK(eval_float("mod(-7, 3)") == -1.0);  // POV-Ray: fmod, sign of the dividend
    CHECK(eval_float("div(-7, 2)") == -3.0);  // truncates toward zero
    CHECK(eval_float("int(-2.7)") == -2.0);
    CHECK(eval_float("floor(-2.5)") == -3.0);
    CHECK(eval_float("ceil(2.1)") == 3.0);
    CHECK(eval_float("max(1, 5, 3)") == 5.0);
    CHECK(eval_float("min(4, 2, 3)") == 2.0);
    CHECK(eval_float("degrees(pi)") == Approx(180.0));
    CHECK(eval_float("radians(90)") == Approx(M_PI / 2));
    CHECK(eval_float("atan2(1, 1)") == Approx(M_PI / 4));
    CHECK(eval_float("log(1000)") == Approx(3.0));
    CHECK(eval_float("ln(exp(2))") == Approx(2.0));
    CHECK(eval_float("tau") == Approx(2 * M_PI));
    CHECK(eval_float("select(-1, 2, 3)") == 2.0);
    CHECK(eval_float("select(0, 2, 3, 4)") == 3.0);
    CHECK(eval_float("select(1, 2, 3, 4)") == 4.0);
    CHECK(eval_float("true + yes + on") == 3.0);
    CHECK(eval_float("false + no + off + 1") == 1.0);
    CHECK(eval_float("1e-3 + .5") == Approx(0.501));
}

TEST_CASE("vectors: literals, promotion, operators, members, functions", "[expressions]") {
    CHECK(eval_vec("<1, 2, 3>") == pov::Vec3(1, 2, 3));
    CHECK(eval_vec("2") == pov::Vec3(2, 2, 2));                 // float promoted
    CHECK(eval_vec("<1, 2, 3> * 2 + 1") == pov::Vec3(3, 5, 7));
    CHECK(eval_vec("<1, 2, 3> * <2, 2, 0>") == pov::Vec3(2, 4, 0));
    CHECK(eval_vec("-x + 2*y + 3*z") == pov::Vec3(-1, 2, 3));
    CHECK(eval_vec("<1, 2, 3,>") == pov::Vec3(1, 2, 3));        // trailing comma
    CHECK(eval_vec("<4 0 1>") == pov::Vec3(4, 0, 1));           // commas left out
    CHECK(eval_vec("<1, 2>") == pov::Vec3(1, 2, 0));            // 2-D padded
    CHECK(eval_vec("vcross(x, y)") == pov::Vec3(0, 0, 1));
    CHECK(eval_float("vdot(<1, 2, 3>, <4, 5, 6>)") == 32.0);
    CHECK(eval_float("vlength(<3, 4, 0>)") == 5.0);
    CHECK(eval_vec("vnormalize(<0, 0, 5>)") == pov::Vec3(0, 0, 1));
    const pov::Vec3 r = eval_vec("vrotate(x, <0, 0, 90>)");
    CHECK(r.x == Approx(0.0).margin(1e-12));
    CHECK(r.y == Approx(1.0));
    const pov::Vec3 a = eval_vec("vaxis_rotate(x, y, 90)");  // left-handed: x turns to -z
    CHECK(a.x == Approx(0.0).margin(1e-12));
    CHECK(a.z == Approx(-1.0));
    CHECK(eval_float("<1, 2, 3>.y") == 2.0);
    CHECK(eval_float("(<1, 2, 3> + 1).z") == 4.0);
    CHECK(eval_float("V.x + V.z", "#declare V = <5, 6, 7>;") == 12.0);
    CHECK(eval_vec("<(2 > 1), 2, 3>") == pov::Vec3(1, 2, 3));  // parenthesised relation inside < >
}

TEST_CASE("colours: rgb forms, components, srgb, members", "[expressions]") {
    auto c = eval_color("color rgb <1, 0.5, 0>");
    CHECK(c.rgb == pov::RGB(1, 0.5, 0));
    CHECK(c.filter == 0.0);
    c = eval_color("rgbf <0.1, 0.2, 0.3, 0.4>");
    CHECK(c.filter == Approx(0.4));
    CHECK(c.transmit == 0.0);
    c = eval_color("rgbt <0.1, 0.2, 0.3, 0.4>");
    CHECK(c.transmit == Approx(0.4));
    c = eval_color("rgbft <0.1, 0.2, 0.3, 0.4, 0.5>");
    CHECK(c.filter == Approx(0.4));
    CHECK(c.transmit == Approx(0.5));
    c = eval_color("color red 1 green 0.5 blue 0.25 filter 0.1 transmit 0.2");
    CHECK(c.rgb == pov::RGB(1, 0.5, 0.25));
    CHECK(c.filter == Approx(0.1));
    CHECK(c.transmit == Approx(0.2));
    c = eval_color("color Red filter 0.5", "#declare Red = rgb <1, 0, 0>;");
    CHECK(c.rgb == pov::RGB(1, 0, 0));
    CHECK(c.filter == 0.5);
    c = eval_color("rgb 0.5");
    CHECK(c.rgb == pov::RGB(0.5));
    CHECK(c.filter == 0.0);
    // sRGB 0.5 decodes to ((0.5 + 0.055) / 1.055)^2.4 = 0.21404
    c = eval_color("srgb <0.5, 1, 0>");
    CHECK(c.rgb.r == Approx(0.214041).epsilon(1e-5));
    CHECK(c.rgb.g == Approx(1.0));
    c = eval_color("C * 0.5", "#declare C = rgb <1, 0.5, 0>;");
    CHECK(c.rgb == pov::RGB(0.5, 0.25, 0));
    CHECK(eval_float("C.red + C.green + C.blue + C.filter + C.transmit", "#declare C = rgbft <0.1, 0.2, 0.3, 0.4, 0.5>;") == Approx(1.5));
    CHECK(eval_float("C.gray", "#declare C = rgb <1, 1, 1>;") == Approx(1.0));
}

TEST_CASE("strings", "[expressions]") {
    auto p = parse("#debug concat(\"a\", str(3.14159, 0, 2), chr(66), substr(\"hello\", 2, 3), strupr(\"x\"), strlwr(\"Y\"), \"\\n\")\n"
                   "#debug str(strlen(\"four\"), 0, 0)\n"
                   "#debug str(val(\"2.5\") + asc(\"A\"), 0, 1)\n"
                   "#debug str(3.14159, -8, 2)\n"
                   "#debug vstr(3, <1, 2, 3>, \", \", 0, 1)\n"
                   "sphere { 0, 1 }");
    const std::string all = joined(p.messages);
    CHECK(all.find("a3.14BellXy\n") != std::string::npos);
    CHECK(all.find("4") != std::string::npos);
    CHECK(all.find("67.5") != std::string::npos);
    CHECK(all.find("00003.14") != std::string::npos);  // POV-Ray: negative width pads with zeros
    CHECK(all.find("1.0, 2.0, 3.0") != std::string::npos);
}

TEST_CASE("division by zero warns with a location and goes on", "[expressions][errors]") {
    auto p = parse("#declare A = 1 / 0;\nsphere { 0, 1 }");
    const std::string all = joined(p.messages);
    CHECK(all.find("test.pov:1:16: warning: division by zero") != std::string::npos);
    CHECK(p.scene.objects.size() == 1);
}

TEST_CASE("domain errors are errors with a location", "[expressions][errors]") {
    CHECK(parse_error("#declare A = 2;\n#declare B = sqrt(-1);").find("test.pov:2:14: error: sqrt() of a negative number") != std::string::npos);
    CHECK(parse_error("#declare B = ln(0);").find("error: ln()") != std::string::npos);
    CHECK(parse_error("#declare B = acos(2);").find("error: acos()") != std::string::npos);
    CHECK(parse_error("#declare B = 1 + Nope;").find("test.pov:1:18: error: undefined identifier 'Nope'") != std::string::npos);
    CHECK(parse_error("#declare B = <1, 2> + \"s\";").find("error: expected a float or vector, found a string") != std::string::npos);
    // a spline function gives a vector: not a radius
    CHECK(parse_error("#declare F = function { spline { linear_spline 0, <0,0,0>, 1, <1,1,1> } }\nsphere { 0, F(1) }").find("test.pov:2:13: error: expected a float, found a vector") != std::string::npos);
}

TEST_CASE("deep nesting ends in an error, not a stack overflow", "[expressions][errors]") {
    const std::string deep = std::string(100000, '(') + "1" + std::string(100000, ')');
    CHECK(parse_error("#declare A = " + deep + ";").find("nesting too deep") != std::string::npos);
    std::string unions;
    for (int i = 0; i < 5000; ++i) unions += "union { ";
    CHECK(parse_error(unions).find("nesting too deep") != std::string::npos);
}

TEST_CASE("a stack byte budget ends nesting before the level limit", "[expressions][errors]") {
    // 900 levels are within the 1000-level limit, but not within 64 KB of stack.
    const std::string deep = "#declare A = " + std::string(900, '(') + "1" + std::string(900, ')') + ";";
    pov::parse::ParseOptions opt;
    opt.message_sink = [](const std::string&) {};
    opt.use_default_library = false;
    opt.max_stack_bytes = 64 << 10;
    std::string message;
    try {
        (void)pov::parse::load_scene_from_string(deep, "test.pov", opt);
    } catch (const pov::SceneError& e) {
        message = e.what();
    }
    CHECK(message.find("nesting too deep (the parser's stack use passed") != std::string::npos);
    // The same input parses with the default budget (3/4 of the parse thread's stack).
    opt.max_stack_bytes = 0;
    CHECK_NOTHROW(pov::parse::load_scene_from_string(deep, "test.pov", opt));
}

TEST_CASE("random numbers follow POV-Ray 3.7's generator", "[expressions]") {
    // values printed by POV-Ray 3.7.0.10 for seed(123) and seed(0)
    CHECK(eval_float("rand(S)", "#declare S = seed(123);") == Approx(0.9047729822).epsilon(1e-9));
    CHECK(eval_float("rand(S) * 0 + rand(S)", "#declare S = seed(0);") == Approx(0.4665636845).epsilon(1e-9));
}

TEST_CASE("strings compare with strings inside parentheses, byte by byte, as POV-Ray 3.7", "[expressions][compat]") {
    // POV-Ray 3.7 prints "empty", "d nonempty", "d is x", "d lt y" for these (checked with povray)
    CHECK(eval_float("(\"\" != \"\")") == 0.0);
    CHECK(eval_float("(\"x\" != \"\")") == 1.0);
    CHECK(eval_float("(\"x\" = \"x\")") == 1.0);
    CHECK(eval_float("(\"x\" < \"y\")") == 1.0);
    CHECK(eval_float("(\"ab\" >= \"b\")") == 0.0);
    CHECK(eval_float("(\"b\" > \"ab\" & \"a\" <= \"a\")") == 1.0);
    const auto p = parse("#declare F = \"\";\n#if (F != \"\") #error \"not empty\" #end\nsphere { 0, 1 }\n");
    CHECK(p.scene.objects.size() == 1);
    CHECK(parse_error("#declare V = (\"a\" < 2);").find("test.pov:1:19: error: a string can only be compared with a string") !=
          std::string::npos);
}
