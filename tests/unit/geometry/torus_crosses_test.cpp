// torus_crosses (the any-hit shadow test) agrees with torus_hits' spans, and
// polynomial_has_root with polynomial_roots; hand cases from the torus layout.
#include <catch2/catch.hpp>

#include <random>

#include "tracer/geometry/polynomial.hpp"
#include "tracer/geometry/torus.hpp"

using namespace pov;
using namespace pov::trace;

TEST_CASE("torus_crosses: rays through the tube and the hole of a torus R = 1, r = 0.25", "[geometry][torus]") {
    const TorusShape t{1.0, 0.25};
    const Vec3 o(-3, 0, 0), d(1, 0, 0);  // crosses the tube at x = -1.25, -0.75, 0.75, 1.25
    CHECK(torus_crosses(t, o, d, 1e-3, 10.0));
    CHECK(torus_crosses(t, o, d, 2.1, 2.4));        // the exit of the near tube at t = 2.25
    CHECK_FALSE(torus_crosses(t, o, d, 2.3, 3.7));  // inside the hole, |x| < 0.75
    CHECK_FALSE(torus_crosses(t, o, d, 1e-3, 1.7)); // short of the tube
    CHECK(torus_crosses(t, o, d, 2.3, 3.8));        // exit of the hole into the far tube at t = 3.75
    // through the hole along y: no crossing at all
    CHECK_FALSE(torus_crosses(t, Vec3(0, -3, 0), Vec3(0, 1, 0), 1e-3, 10.0));
    // above the torus
    CHECK_FALSE(torus_crosses(t, Vec3(-3, 0.3, 0), d, 1e-3, 10.0));
}

TEST_CASE("torus_crosses equals a crossing of torus_hits in (tmin, tmax) on random rays", "[geometry][torus]") {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> u(-3.0, 3.0), seg(0.0, 8.0);
    const TorusShape t{1.0, 0.3};
    int crossing = 0;
    for (int k = 0; k < 20000; ++k) {
        const Vec3 o(u(rng), u(rng) * 0.3, u(rng));
        const Vec3 d = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
        const double tmin = seg(rng) * 0.25, tmax = tmin + seg(rng);
        Hits h;
        torus_hits(t, nullptr, o, d, h);
        bool want = false;
        for (const Span& sp : h.spans)
            want = want || (sp.t0 > tmin && sp.t0 < tmax) || (sp.t1 > tmin && sp.t1 < tmax);
        crossing += want;
        REQUIRE(torus_crosses(t, o, d, tmin, tmax) == want);
    }
    CHECK(crossing > 500);  // both outcomes exercised
}

TEST_CASE("polynomial_has_root: (x - 1)(x - 2)(x - 3)(x - 4) on intervals", "[geometry][polynomial]") {
    // x^4 - 10x^3 + 35x^2 - 50x + 24
    const double c[5] = {24, -50, 35, -10, 1};
    CHECK(polynomial_has_root(c, 4, 0.0, 5.0));
    CHECK(polynomial_has_root(c, 4, 2.5, 3.5));
    CHECK_FALSE(polynomial_has_root(c, 4, 1.2, 1.8));
    CHECK_FALSE(polynomial_has_root(c, 4, 4.5, 9.0));
    CHECK(polynomial_has_root(c, 4, 3.0, 3.2));  // p(3) = 0 exactly
    // x^2 + 1: none
    const double q[3] = {1, 0, 1};
    CHECK_FALSE(polynomial_has_root(q, 2, -5.0, 5.0));
}
