// Root finder vs polynomials built from known roots.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "tracer/geometry/polynomial.hpp"

using namespace pov::trace;

namespace {
// Coefficients (ascending) of lead * prod (x - r_i).
std::vector<double> from_roots(const std::vector<double>& roots, double lead = 1.0) {
    std::vector<double> c{lead};
    for (double r : roots) {
        std::vector<double> n(c.size() + 1, 0.0);
        for (std::size_t i = 0; i < c.size(); ++i) {
            n[i + 1] += c[i];
            n[i] -= r * c[i];
        }
        c = n;
    }
    return c;
}

std::vector<double> solve(const std::vector<double>& c, double lo, double hi) {
    double r[kMaxPolyDegree];
    const int n = polynomial_roots(c.data(), int(c.size()) - 1, lo, hi, r);
    return std::vector<double>(r, r + n);
}

double rel_err(double got, double want) { return std::abs(got - want) / std::max(std::abs(want), 1e-300); }
}  // namespace

TEST_CASE("quartic with well separated roots: every root, relative error <= 1e-10", "[geometry][poly]") {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> mag(-3.0, 3.0);  // log10 of |root|
    std::uniform_int_distribution<int> sign(0, 1);
    double worst = 0.0;
    int cases = 0;
    while (cases < 2000) {
        std::vector<double> roots;
        for (int i = 0; i < 4; ++i) roots.push_back((sign(rng) ? 1 : -1) * std::pow(10.0, mag(rng)));
        std::sort(roots.begin(), roots.end());
        // well separated: neighbours differ by at least 20% of the larger magnitude
        bool ok = true;
        for (int i = 0; i < 3; ++i)
            if (roots[i + 1] - roots[i] < 0.2 * std::max(std::abs(roots[i]), std::abs(roots[i + 1]))) ok = false;
        if (!ok) continue;
        ++cases;
        const auto got = solve(from_roots(roots), -2000.0, 2000.0);
        REQUIRE(got.size() == 4);
        for (int i = 0; i < 4; ++i) worst = std::max(worst, rel_err(got[std::size_t(i)], roots[std::size_t(i)]));
    }
    std::printf("quartic solver: max relative error over %d well separated cases: %.3g\n", cases, worst);
    CHECK(worst <= 1e-10);
}

TEST_CASE("quartic roots restricted to an interval", "[geometry][poly]") {
    const auto c = from_roots({-3.0, -1.0, 0.5, 2.0});
    const auto got = solve(c, -1.5, 1.0);
    REQUIRE(got.size() == 2);
    CHECK(got[0] == Approx(-1.0).epsilon(1e-14));
    CHECK(got[1] == Approx(0.5).epsilon(1e-14));
    CHECK(solve(c, 2.5, 10.0).empty());
}

TEST_CASE("double roots are tangencies: the simple roots are still exact", "[geometry][poly]") {
    const auto got = solve(from_roots({-2.0, 1.0, 1.0, 3.0}), -10.0, 10.0);
    // the sign changes only at -2 and 3; the double root at 1 is reported only if p is
    // exactly 0 at the critical point (here it is: all coefficients are exact)
    REQUIRE(got.size() >= 2);
    CHECK(got.front() == Approx(-2.0).epsilon(1e-13));
    CHECK(got.back() == Approx(3.0).epsilon(1e-13));
    for (double x : got)
        if (x > -1.0 && x < 2.0) CHECK(x == Approx(1.0).epsilon(1e-6));
    // a double root pair at the torus-like tangency with inexact coefficients
    const auto g2 = solve(from_roots({-0.7, 0.3, 0.3, 1.9}), -10.0, 10.0);
    REQUIRE(g2.size() >= 2);
    CHECK(g2.front() == Approx(-0.7).epsilon(1e-12));
    CHECK(g2.back() == Approx(1.9).epsilon(1e-12));
}

TEST_CASE("clustered roots are all found", "[geometry][poly]") {
    const std::vector<double> roots{1.0, 1.0 + 1e-5, 2.0, 3.0};
    const auto got = solve(from_roots(roots), 0.0, 4.0);
    REQUIRE(got.size() == 4);
    for (int i = 0; i < 4; ++i) CHECK(std::abs(got[std::size_t(i)] - roots[std::size_t(i)]) < 1e-9);
}

TEST_CASE("wide spread and non-unit leading coefficient", "[geometry][poly]") {
    const std::vector<double> roots{-1e3, 1e-3, 1.0, 1e3};
    const auto got = solve(from_roots(roots, -2.5), -1e4, 1e4);
    REQUIRE(got.size() == 4);
    for (int i = 0; i < 4; ++i) CHECK(rel_err(got[std::size_t(i)], roots[std::size_t(i)]) <= 1e-10);
}

TEST_CASE("lower degrees and degenerate input", "[geometry][poly]") {
    CHECK(solve({-6.0, 1.0}, -10, 10) == std::vector<double>{6.0});
    const auto q = solve(from_roots({-1e-8, 1e8}), -1e9, 1e9);
    REQUIRE(q.size() == 2);
    CHECK(rel_err(q[0], -1e-8) < 1e-14);
    CHECK(rel_err(q[1], 1e8) < 1e-14);
    const auto cub = solve(from_roots({-2.0, 0.25, 5.0}), -10, 10);
    REQUIRE(cub.size() == 3);
    CHECK(cub[1] == Approx(0.25).epsilon(1e-14));
    CHECK(solve({1.0, 0.0, 1.0}, -10, 10).empty());   // x^2 + 1
    CHECK(solve({1.0, 0.0, 0.0, 0.0, 0.0}, -1, 1).empty());  // constant
    // leading zeros are dropped: 0 x^4 + 0 x^3 + (x - 2)(x + 3)
    const auto z = solve({-6.0, 1.0, 1.0, 0.0, 0.0}, -10, 10);
    REQUIRE(z.size() == 2);
    CHECK(z[0] == Approx(-3.0));
    CHECK(z[1] == Approx(2.0));
}
