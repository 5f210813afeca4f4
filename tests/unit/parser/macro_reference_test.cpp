// Macro arguments by reference and by value, as POV-Ray 3.7 passes them
// (docs/sdl-compatibility.md, "Macro parameters").
#include <catch2/catch.hpp>

#include "tests/unit/parser/helpers.hpp"

using namespace test_parser;

namespace {
double radius(const pov::Scene& s, std::size_t i) { return std::get<pov::Sphere>(s.objects.at(i).geometry).radius; }
}  // namespace

TEST_CASE("macro: a lone identifier argument is passed by reference", "[directives][macros][compat]") {
    // #declare of the parameter changes the caller's float
    CHECK(eval_float("X", "#declare X = 1; #macro Set(P) #declare P = 5; #end Set(X)") == 5.0);
    // #local of the parameter, in the macro's own table, writes through as well
    CHECK(eval_float("X", "#declare X = 1; #macro Set(P) #local P = 6; #end Set(X)") == 6.0);
    // increments accumulate over calls
    CHECK(eval_float("N", "#declare N = 0; #macro Inc(C) #declare C = C + 1; #end Inc(N) Inc(N) Inc(N)") == 3.0);
    // an object, as language/macros/macro2.pov does: the caller's identifier is the turned object
    auto p = parse(
        "#declare Thing = sphere { <1, 0, 0>, 1 }\n"
        "#macro Move_Me(Stuff, D) #declare Stuff = object { Stuff translate D } #end\n"
        "Move_Me(Thing, <0, 2, 0>) Move_Me(Thing, <0, 0, 3>) object { Thing }");
    REQUIRE(p.scene.objects.size() == 1);
    const auto& o = p.scene.objects[0];
    CHECK(o.transform.point(std::get<pov::Sphere>(o.geometry).center) == pov::Vec3(1, 2, 3));
    // a string and a vector
    auto q = parse(
        "#declare S = \"a\"; #declare V = <1, 2, 3>;\n"
        "#macro M(T, W) #declare T = concat(T, \"bc\"); #declare W = W * 2; #end M(S, V)\n"
        "sphere { V, strlen(S) }");
    CHECK(radius(q.scene, 0) == 3.0);
    CHECK(std::get<pov::Sphere>(q.scene.objects[0].geometry).center == pov::Vec3(2, 4, 6));
    // an array element
    CHECK(eval_float("A[1]", "#declare A = array[2] { 1, 2 }; #macro Set(P) #declare P = 9; #end Set(A[1])") == 9.0);
    // a copy of the array is not changed with it
    CHECK(eval_float("B[1]",
                     "#declare A = array[2] { 1, 2 }; #declare B = A; #macro Set(P) #declare P = 9; #end Set(A[1])") ==
          2.0);
}

TEST_CASE("macro: expressions are passed by value", "[directives][macros][compat]") {
    // (X), X + 0, a component, a literal: the macro changes its own copy only
    for (const char* arg : {"(X)", "X + 0", "X * 1", "+X"}) {
        INFO(arg);
        CHECK(eval_float("X", std::string("#declare X = 1; #macro Set(P) #declare P = 5; #end Set(") + arg + ")") ==
              1.0);
    }
    CHECK(eval_float("V.x", "#declare V = <1, 2, 3>; #macro Set(P) #declare P = 5; #end Set(V.x)") == 1.0);
    // the copy is changed inside the macro
    CHECK(eval_float("G", "#declare X = 1; #macro Set(P) #declare P = 5; #declare G = P; #end Set(X + 0)") == 5.0);
    // an object block argument: nothing to write back to
    auto p = parse("#macro M(O) #declare O = sphere { 0, 7 } #end M(sphere { 0, 1 }) sphere { 0, 2 }");
    REQUIRE(p.scene.objects.size() == 1);
    CHECK(radius(p.scene, 0) == 2.0);
}

TEST_CASE("macro: nested calls pass the reference on, locals of the caller", "[directives][macros][compat]") {
    // Outer's parameter handed to Inner still names the global
    CHECK(eval_float("X",
                     "#declare X = 1;\n"
                     "#macro Inner(Q) #declare Q = Q * 10; #end\n"
                     "#macro Outer(P) Inner(P) #end Outer(X)") == 10.0);
    // a #local of the caller passed by reference: the caller sees the change, the global does not
    auto p = parse(
        "#declare L = 1;\n"
        "#macro Set(P) #declare P = 4; #end\n"
        "#macro Caller() #local L = 2; Set(L) #declare Seen = L; #end Caller()\n"
        "sphere { 0, L } sphere { 0, Seen }");
    CHECK(radius(p.scene, 0) == 1.0);
    CHECK(radius(p.scene, 1) == 4.0);
    // a by-value parameter of the outer macro passed on: the inner changes the outer's copy only
    auto q = parse(
        "#declare X = 1;\n"
        "#macro Inner(Q) #declare Q = 8; #end\n"
        "#macro Outer(P) Inner(P) #declare Got = P; #end Outer(X + 0)\n"
        "sphere { 0, X } sphere { 0, Got }");
    CHECK(radius(q.scene, 0) == 1.0);
    CHECK(radius(q.scene, 1) == 8.0);
    // the global changed under its own name while the macro runs is seen through the parameter
    CHECK(eval_float("G", "#declare X = 1; #macro M(P) #declare X = 3; #declare G = P; #end M(X)") == 3.0);
}

TEST_CASE("macro: an identifier undefined at the call is an error there", "[directives][macros][compat]") {
    const std::string e = parse_error("#macro Set(P) #declare P = 5; #end\nSet(Nothing)");
    CHECK(e.find("test.pov:2:5:") != std::string::npos);
    CHECK(e.find("undefined identifier 'Nothing'") != std::string::npos);
}

TEST_CASE("macro: the comma between arguments may be left out, as in POV-Ray", "[directives][macros][compat]") {
    // incdemo/shapes.pov: Align_Object(Center_Object(...) -y, <0,0,0>) passes three arguments
    auto p = parse(
        "#macro Place(O, D, S) object { O translate D scale S } #end\n"
        "#macro Ball() sphere { 0, 1 } #end\n"
        "Place(Ball() -y, 2)");
    REQUIRE(p.scene.objects.size() == 1);
    const auto& o = p.scene.objects[0];
    CHECK(o.transform.point(pov::Vec3(0, 0, 0)) == pov::Vec3(0, -2, 0));
    // between floats the minus continues the expression: 3 -1 is one argument, 2
    CHECK(eval_float("R", "#macro Sub(A, B) #declare R = A - B; #end Sub(3 -1, 1)") == 1.0);
    // too many arguments are still an error at the first one too many
    const std::string e = parse_error("#macro One(A) #end\nOne(1 2)");
    CHECK(e.find("test.pov:2:7:") != std::string::npos);
}

TEST_CASE("macro: #local X = M() binds X in the caller's scope, not in M's", "[directives][macros][compat]") {
    // language/tracevines.pov: the macro's value ends with ';' inside its own body, so the
    // #local completes while M's scope is still open; the name belongs to the caller.
    CHECK(eval_float("Y",
                     "#macro Val() #local Inner = 4; Inner; #end\n"
                     "#macro Caller() #local V = Val() #declare Y = V * 2; #end\n"
                     "Caller()") == 8.0);
    // the same for #declare of a name that the inner macro has as a local
    CHECK(eval_float("Q",
                     "#declare Q = 1;\n"
                     "#macro Val() #local Q = 5; 7; #end\n"
                     "#declare Q = Val()") == 7.0);
}
