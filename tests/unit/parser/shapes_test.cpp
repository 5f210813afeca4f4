// poly, cubic, quartic, polynomial and superellipsoid as written: POV-Ray's coefficient order,
// the term form of polynomial, and the errors for wrong counts and orders.
#include <algorithm>

#include <catch2/catch.hpp>

#include "helpers.hpp"

using namespace test_parser;

namespace {
const pov::Poly& poly_of(const Parsed& p) {
    REQUIRE(p.scene.objects.size() == 1);
    return std::get<pov::Poly>(p.scene.objects[0].geometry);
}
double coeff(const pov::Poly& p, int i, int j, int k) {
    for (const auto& t : p.terms)
        if (t.i == i && t.j == j && t.k == k) return t.c;
    return 0.0;
}
}  // namespace

TEST_CASE("poly coefficients in POV-Ray's order", "[objects][poly]") {
    // order 2: x^2, xy, xz, x, y^2, yz, y, z^2, z, 1
    auto p = parse("poly { 2, <1, 2, 3, 4, 5, 6, 7, 8, 9, 10> sturm }");
    const auto& q = poly_of(p);
    CHECK(q.order == 2);
    CHECK(q.sturm);
    CHECK(coeff(q, 2, 0, 0) == 1);
    CHECK(coeff(q, 1, 1, 0) == 2);
    CHECK(coeff(q, 1, 0, 1) == 3);
    CHECK(coeff(q, 1, 0, 0) == 4);
    CHECK(coeff(q, 0, 2, 0) == 5);
    CHECK(coeff(q, 0, 1, 1) == 6);
    CHECK(coeff(q, 0, 1, 0) == 7);
    CHECK(coeff(q, 0, 0, 2) == 8);
    CHECK(coeff(q, 0, 0, 1) == 9);
    CHECK(coeff(q, 0, 0, 0) == 10);
}

TEST_CASE("quartic: shapesq.inc's torus, cubic's 20 terms", "[objects][poly]") {
    auto p = parse("quartic {< 1, 0, 0, 0, 2, 0, 0, 2, 0, -104, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,"
                   " 1, 0, 0, 2, 0, 56, 0, 0, 0, 0, 1, 0, -104, 0, 784> }");
    const auto& q = poly_of(p);
    CHECK(q.order == 4);
    CHECK(coeff(q, 4, 0, 0) == 1);
    CHECK(coeff(q, 2, 2, 0) == 2);
    CHECK(coeff(q, 2, 0, 2) == 2);
    CHECK(coeff(q, 2, 0, 0) == -104);
    CHECK(coeff(q, 0, 4, 0) == 1);
    CHECK(coeff(q, 0, 2, 2) == 2);
    CHECK(coeff(q, 0, 2, 0) == 56);
    CHECK(coeff(q, 0, 0, 4) == 1);
    CHECK(coeff(q, 0, 0, 2) == -104);
    CHECK(coeff(q, 0, 0, 0) == 784);
    CHECK(q.terms.size() == 10);
    auto c = parse("cubic {<1, 0,0,0, 0,0,0,0,0,0, 0,0,0,0,0,0, 0,0,0, -1>}");
    CHECK(coeff(poly_of(c), 3, 0, 0) == 1);
    CHECK(coeff(poly_of(c), 0, 0, 0) == -1);
}

TEST_CASE("polynomial { N, xyz(i,j,k): c }", "[objects][poly]") {
    auto p = parse("polynomial { 4, xyz(4,0,0): 1, xyz(0,0,0): -1, xyz(4,0,0): 0.5 xyz(1,2,1): 3 }");
    const auto& q = poly_of(p);
    CHECK(q.order == 4);
    CHECK(coeff(q, 4, 0, 0) == 1.5);  // repeated terms add up
    CHECK(coeff(q, 1, 2, 1) == 3);
    CHECK(coeff(q, 0, 0, 0) == -1);
}

TEST_CASE("poly errors: coefficient count, order, term degree", "[objects][poly]") {
    CHECK(parse_error("poly { 2, <1, 2, 3> }").find("needs 10 coefficients, not 3") != std::string::npos);
    CHECK(parse_error("quartic { <1, 2> }").find("needs 35 coefficients") != std::string::npos);
    CHECK(parse_error("poly { 9, <1> }").find("needs 220 coefficients, not 1") != std::string::npos);
    CHECK(parse_error("poly { 1, <1> }").find("order of a poly") != std::string::npos);
    CHECK(parse_error("polynomial { 3, xyz(2,2,0): 1 }").find("higher degree") != std::string::npos);
}

TEST_CASE("superellipsoid { <e, n> }", "[objects][superellipsoid]") {
    auto p = parse("superellipsoid { <0.25, 1.5> }");
    REQUIRE(p.scene.objects.size() == 1);
    const auto& s = std::get<pov::Superellipsoid>(p.scene.objects[0].geometry);
    CHECK(s.e == 0.25);
    CHECK(s.n == 1.5);
    CHECK(parse_error("superellipsoid { <0, 1> }").find("must be positive") != std::string::npos);
}

TEST_CASE("sor { n, <r, y>... [open] } and POV-Ray's checks", "[objects][sor]") {
    auto p = parse("sor { 4, <0, 0>, <1, 0.5>, <0.5, 1>, <0, 2> open }");
    REQUIRE(p.scene.objects.size() == 1);
    const auto& s = std::get<pov::Sor>(p.scene.objects[0].geometry);
    CHECK(s.points.size() == 4);
    CHECK(s.open);
    CHECK(parse_error("sor { 3, <0, 0>, <1, 1>, <0, 2> }").find("at least four points") != std::string::npos);
    CHECK(parse_error("sor { 5, <0, 0>, <1, 1>, <1, 2>, <1, 1.5>, <0, 3> }").find("incorrect point") != std::string::npos);
    CHECK(parse_error("sor { 4, <0, 0>, <-1, 1>, <1, 2>, <0, 3> }").find("incorrect point") != std::string::npos);
}
