#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace test_parser;

TEST_CASE("#if / #elseif / #else / #ifdef / #ifndef", "[directives]") {
    CHECK(eval_float("A", "#if (1 > 2) #declare A = 1; #elseif (2 > 1) #declare A = 2; #else #declare A = 3; #end") == 2.0);
    CHECK(eval_float("A", "#if (0) #declare A = 1; #else #declare A = 3; #end") == 3.0);
    CHECK(eval_float("A", "#declare B = 1; #ifdef (B) #declare A = 5; #else #declare A = 6; #end") == 5.0);
    CHECK(eval_float("A", "#ifndef (B) #declare A = 7; #end") == 7.0);
    // a skipped branch may contain anything tokenisable, including nested blocks
    CHECK(eval_float("A", "#declare A = 1; #if (0) #if (1) #declare A = 2; #end #while (1) #end #end") == 1.0);
    // directives may appear inside blocks and expressions
    CHECK(eval_float("1 + #if (1) 2 #else 3 #end") == 3.0);
    auto p = parse("sphere { 0, 1 #if (1) translate x #end #declare Q = 2; translate Q*y }");
    CHECK(p.scene.objects[0].transform.point(pov::Vec3(0)) == pov::Vec3(1, 2, 0));
}

TEST_CASE("#while and #for loops", "[directives]") {
    CHECK(eval_float("S", "#declare S = 0; #declare I = 1; #while (I <= 10) #declare S = S + I; #declare I = I + 1; #end") == 55.0);
    CHECK(eval_float("S", "#declare S = 0; #for (I, 1, 10) #declare S = S + I; #end") == 55.0);
    CHECK(eval_float("S", "#declare S = 0; #for (I, 10, 0, -2) #declare S = S + I; #end") == 30.0);
    CHECK(eval_float("S", "#declare S = 0; #for (I, 5, 1) #declare S = 1; #end") == 0.0);
    auto p = parse("union { #for (I, 0, 4) sphere { <I, 0, 0>, 0.5 } #end }");
    CHECK(std::get<pov::Csg>(p.scene.objects[0].geometry).children.size() == 5);
    // directives in the middle of a list of points
    auto q = parse("polygon { 4, #for (I, 0, 3) <cos(I * pi / 2), sin(I * pi / 2)> #if (I < 3) , #end #end }");
    CHECK(std::get<pov::Polygon>(q.scene.objects[0].geometry).points.size() == 4);
}

TEST_CASE("#switch / #case / #range / #break / #else", "[directives]") {
    const std::string m = "#macro Pick(V) #switch (V) #case (1) #local R = 10; #break #range (2, 4) #local R = 20; #break #else #local R = 30; #end R #end\n";
    CHECK(eval_float("Pick(1)", m) == 10.0);
    CHECK(eval_float("Pick(3)", m) == 20.0);
    CHECK(eval_float("Pick(9)", m) == 30.0);
    // without #break a case falls through
    CHECK(eval_float("A", "#declare A = 0; #switch (1) #case (1) #declare A = A + 1; #case (2) #declare A = A + 10; #break #case (3) #declare A = 100; #end") == 11.0);
}

TEST_CASE("macros: parameters, locals, recursion, value, object, block fragment", "[directives][macros]") {
    CHECK(eval_float("Add(2, 3)", "#macro Add(A, B) (A + B) #end") == 5.0);
    CHECK(eval_float("Fact(5)", "#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end") == 120.0);
    // #local stays in the macro; #declare reaches the global table
    auto p = parse("#declare L = 1; #macro M() #local L = 2; #declare G = L; #end M()\n"
                   "sphere { 0, L } sphere { 0, G }");
    CHECK(std::get<pov::Sphere>(p.scene.objects[0].geometry).radius == 1.0);
    CHECK(std::get<pov::Sphere>(p.scene.objects[1].geometry).radius == 2.0);
    // a macro producing an object, used in #declare and directly
    auto q = parse("#macro Ball(R) sphere { 0, R } #end #declare B = Ball(3); object { B } Ball(4)");
    REQUIRE(q.scene.objects.size() == 2);
    CHECK(std::get<pov::Sphere>(q.scene.objects[0].geometry).radius == 3.0);
    CHECK(std::get<pov::Sphere>(q.scene.objects[1].geometry).radius == 4.0);
    // a macro producing a fragment inside another block
    auto r = parse("#macro Move() translate <1, 2, 3> #end sphere { 0, 1 Move() }");
    CHECK(r.scene.objects[0].transform.point(pov::Vec3(0)) == pov::Vec3(1, 2, 3));
    // optional parameters
    CHECK(eval_float("M(1)", "#macro M(A, optional B) #ifdef (B) A + B #else A * 10 #end #end") == 10.0);
    // endless recursion is an error, not a crash
    CHECK(parse_error("#macro F(N) F(N + 1) #end #declare A = F(0);").find("nested too deeply") != std::string::npos);
    CHECK(parse_error("#macro F(A) A #end #declare X = F(1, 2);").find("takes 1 parameters, 2 given") != std::string::npos);
}

TEST_CASE("arrays", "[directives][arrays]") {
    const std::string pre = "#declare A = array[3] { 10, 20, 30 }; #declare M = array[2][3] { {1, 2, 3}, {4, 5, 6} };";
    CHECK(eval_float("A[1]", pre) == 20.0);
    CHECK(eval_float("M[1][2]", pre) == 6.0);
    CHECK(eval_float("dimensions(M)", pre) == 2.0);
    CHECK(eval_float("dimension_size(M, 2)", pre) == 3.0);
    CHECK(eval_float("A[2]", pre + "#declare A[2] = 99;") == 99.0);
    CHECK(eval_float("B[0] + B[1]", "#declare B = array[2]; #declare B[0] = 1; #declare B[1] = 2;") == 3.0);
    CHECK(parse_error(pre + "#declare X = A[3];").find("out of range") != std::string::npos);
    CHECK(parse_error("#declare B = array[2]; #declare X = B[0];").find("not initialised") != std::string::npos);
    // an array element may stand wherever an identifier may
    auto p = parse("#declare T = array[2] { texture { pigment { rgb 1 } }, texture { pigment { rgb <1, 0, 0> } } }\n"
                   "sphere { 0, 1 texture { T[1] } }");
    CHECK(p.scene.objects[0].texture->layers[0].pigment->color.rgb == pov::RGB(1, 0, 0));
}

TEST_CASE("#undef, #version, version, Declare= options, #debug, #error", "[directives]") {
    CHECK(parse_error("#declare A = 1; #undef A #declare B = A;").find("undefined identifier 'A'") != std::string::npos);
    auto p = parse("#version 3.5; #declare V = version; #version 3.7; sphere { 0, V }");
    CHECK(std::get<pov::Sphere>(p.scene.objects[0].geometry).radius == 3.5);
    CHECK(p.scene.version == 3.7);
    auto q = parse("#declare K = version; #version K; sphere { 0, 1 }");
    CHECK(q.scene.version == 3.7);
    auto d = parse("sphere { 0, R } #debug S", {{"R", "2.5"}, {"S", "hello"}});
    CHECK(std::get<pov::Sphere>(d.scene.objects[0].geometry).radius == 2.5);
    CHECK(joined(d.messages).find("hello") != std::string::npos);
    CHECK(parse_error("\n  #error \"stop here\"").find("test.pov:2:3: error: stop here") != std::string::npos);
    auto w = parse("#   warning \"careful\"\nsphere { 0, 1 }");
    CHECK(joined(w.messages).find("test.pov:1:1: warning: careful") != std::string::npos);
}

TEST_CASE("deprecated declarations warn once when used", "[directives]") {
    auto p = parse("#declare deprecated once \"use B\" A = 1;\nsphere { 0, A } sphere { 0, A }");
    const std::string all = joined(p.messages);
    const auto first = all.find("deprecated: use B");
    CHECK(first != std::string::npos);
    CHECK(all.find("deprecated: use B", first + 1) == std::string::npos);
}

TEST_CASE("directive errors: unclosed blocks and missing #end", "[directives][errors]") {
    CHECK(parse_error("sphere { 0, 1\n").find("missing '}'") != std::string::npos);
    CHECK(parse_error("#if (1)\nsphere { 0, 1 }\n").find("test.pov:1:1: error: missing #end") != std::string::npos);
    CHECK(parse_error("#end").find("#end without") != std::string::npos);
    CHECK(parse_error("#include \"no_such_file_xyz.inc\"").find("test.pov:1:1: error: cannot find include file \"no_such_file_xyz.inc\"") != std::string::npos);
}
