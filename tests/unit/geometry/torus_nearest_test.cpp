// torus_nearest (the closest-hit query that searches one root) gives, bit for bit, the first
// crossing in (tmin, tmax) of torus_hits' spans as emit_crossings passes it; the pieces and
// piece roots of polynomial_pieces are polynomial_roots' own.
#include <catch2/catch.hpp>

#include <random>

#include "tracer/geometry/polynomial.hpp"
#include "tracer/geometry/torus.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
// The first crossing of torus_hits' spans with tmin < t < tmax, in emit_crossings' order.
bool first_crossing(const TorusShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax, double& t,
                    bool& entering) {
    Hits h;
    torus_hits(s, nullptr, o, d, h);
    for (const Span& sp : h.spans) {
        if (sp.t0 >= tmax) break;
        if (sp.t0 > tmin) {
            t = sp.t0;
            entering = true;
            return true;
        }
        if (sp.t1 > tmin && sp.t1 < tmax) {
            t = sp.t1;
            entering = false;
            return true;
        }
    }
    return false;
}
}  // namespace

TEST_CASE("torus_nearest: the tube crossings of a line through a torus R = 1, r = 0.25", "[geometry][torus]") {
    const TorusShape s{1.0, 0.25};
    const Vec3 o(-3, 0, 0), d(1, 0, 0);  // crosses at t = 1.75, 2.25, 3.75, 4.25
    double t = 0.0;
    bool entering = false;
    REQUIRE(torus_nearest(s, o, d, 1e-3, 10.0, t, entering) == 1);
    CHECK(t == Approx(1.75).epsilon(1e-12));
    CHECK(entering);
    REQUIRE(torus_nearest(s, o, d, 2.0, 10.0, t, entering) == 1);  // inside the near tube
    CHECK(t == Approx(2.25).epsilon(1e-12));
    CHECK_FALSE(entering);
    REQUIRE(torus_nearest(s, o, d, 2.3, 10.0, t, entering) == 1);  // in the hole
    CHECK(t == Approx(3.75).epsilon(1e-12));
    CHECK(entering);
    CHECK(torus_nearest(s, o, d, 2.3, 3.7, t, entering) == 0);
    CHECK(torus_nearest(s, Vec3(0, -3, 0), Vec3(0, 1, 0), 1e-3, 10.0, t, entering) == 0);  // the hole's axis
}

TEST_CASE("torus_nearest equals torus_hits' first crossing bit for bit on random lines", "[geometry][torus]") {
    std::mt19937_64 rng(20);
    std::uniform_real_distribution<double> u(-1.0, 1.0), seg(0.0, 1.0);
    int found = 0, none = 0, fallback = 0, inside = 0;
    for (int k = 0; k < 60000; ++k) {
        const TorusShape s{1.0 + 0.5 * seg(rng), 0.1 + 0.4 * seg(rng)};
        // origins around the torus and (every third line) in its tube, aimed at the torus
        Vec3 o(3.0 * u(rng), 1.5 * u(rng), 3.0 * u(rng));
        if (k % 3 == 0) {
            const double a = 6.283185307179586 * seg(rng);
            o = Vec3(std::cos(a) * s.R, 0.0, std::sin(a) * s.R) + 0.9 * s.r * Vec3(u(rng), u(rng), u(rng)) / std::sqrt(3.0);
        }
        const Vec3 target(1.5 * u(rng), 0.5 * u(rng), 1.5 * u(rng));
        Vec3 d = target - o;
        if (k % 2 == 0) d = glm::normalize(d);  // also unnormalised directions, as object space gives
        if (glm::dot(d, d) == 0.0) continue;
        const double tmin = (k % 5 == 0) ? 1e-4 : seg(rng) * 0.5;
        const double tmax = (k % 7 == 0) ? tmin + 2.0 * seg(rng) : 1e30;
        double t1 = 0.0, t2 = 0.0;
        bool e1 = false, e2 = false;
        const bool want = first_crossing(s, o, d, tmin, tmax, t1, e1);
        const int got = torus_nearest(s, o, d, tmin, tmax, t2, e2);
        if (got < 0) {
            ++fallback;  // the caller then uses torus_hits itself
            continue;
        }
        REQUIRE((got == 1) == want);
        if (want) {
            REQUIRE(t2 == t1);  // the same bits
            REQUIRE(e2 == e1);
            ++found;
            inside += !e1;
        } else {
            ++none;
        }
    }
    CHECK(found > 10000);
    CHECK(none > 5000);
    CHECK(inside > 5000);  // exits from inside the tube exercised
    CHECK(fallback < 10);
}

TEST_CASE("polynomial_pieces and polynomial_piece_root reproduce polynomial_roots", "[geometry][polynomial]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < 20000; ++k) {
        const int degree = 3 + k % 4;
        double c[kMaxPolyDegree + 1];
        for (int i = 0; i <= degree; ++i) c[i] = u(rng);
        const double lo = -3.0 + u(rng), hi = 3.0 + u(rng);
        double roots[kMaxPolyDegree];
        const int n = polynomial_roots(c, degree, lo, hi, roots);
        double x[kMaxPolyDegree + 1], f[kMaxPolyDegree + 1];
        const int np = polynomial_pieces(c, degree, lo, hi, x, f);
        REQUIRE(np >= 2);
        REQUIRE(x[0] == lo);
        REQUIRE(x[np - 1] == hi);
        int m = 0;
        for (int i = 0; i + 1 < np; ++i) {
            REQUIRE(x[i] < x[i + 1]);
            REQUIRE(f[i] == poly_eval(c, degree, x[i]));
            if (f[i] != 0.0 && f[i + 1] != 0.0 && (f[i] < 0.0) != (f[i + 1] < 0.0)) {
                REQUIRE(m < n);
                REQUIRE(polynomial_piece_root(c, degree, x[i], x[i + 1], f[i], f[i + 1]) == roots[m]);
                ++m;
            }
        }
        REQUIRE(m == n);  // random coefficients: no exact zeros at the piece ends
    }
}
