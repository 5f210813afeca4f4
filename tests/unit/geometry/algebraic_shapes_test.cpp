// poly/quartic and superellipsoid spans against shapes with known crossings: a poly of
// order 2 or a polynomial of order 4 that is a sphere or a torus must give the sphere's or
// the torus's spans; superellipsoid <1, 1> is the unit sphere, <2, 2> the octahedron
// |x| + |y| + |z| < 1.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "tracer/geometry/shapes.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
Hits hits_of(const Shape& s, const Vec3& o, const Vec3& d) {
    Hits h;
    shape_hits(s, nullptr, o, d, -kInf, kInf, h);
    return h;
}
PolyShape sphere_poly(double r) {
    PolyShape p;
    p.order = 2;
    p.terms = {{2, 0, 0, 1.0}, {0, 2, 0, 1.0}, {0, 0, 2, 1.0}, {0, 0, 0, -r * r}};
    return p;
}
// (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2), expanded
PolyShape torus_poly(double R, double r) {
    const double k = R * R - r * r;
    PolyShape p;
    p.order = 4;
    p.terms = {{4, 0, 0, 1}, {0, 4, 0, 1}, {0, 0, 4, 1}, {2, 2, 0, 2}, {2, 0, 2, 2}, {0, 2, 2, 2},
               {2, 0, 0, 2 * k - 4 * R * R}, {0, 2, 0, 2 * k}, {0, 0, 2, 2 * k - 4 * R * R}, {0, 0, 0, k * k}};
    return p;
}
}  // namespace

TEST_CASE("poly: a sphere written as a poly has the sphere's spans", "[geometry][poly]") {
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    const Shape poly = sphere_poly(1.3);
    const Shape sph = SphereShape{Vec3(0.0), 1.3};
    for (int i = 0; i < 2000; ++i) {
        const Vec3 o(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
        const Hits a = hits_of(poly, o, d), b = hits_of(sph, o, d);
        REQUIRE(a.spans.size() == b.spans.size());
        for (std::size_t k = 0; k < a.spans.size(); ++k) {
            CHECK(a.spans[k].t0 == Approx(b.spans[k].t0).margin(1e-9));
            CHECK(a.spans[k].t1 == Approx(b.spans[k].t1).margin(1e-9));
        }
    }
}

TEST_CASE("poly: a torus written as a quartic has the torus's spans", "[geometry][poly]") {
    std::mt19937_64 rng(41);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    const Shape poly = torus_poly(1.0, 0.3);
    const Shape tor = TorusShape{1.0, 0.3};
    int spans = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 o(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
        const Hits a = hits_of(poly, o, d), b = hits_of(tor, o, d);
        REQUIRE(a.spans.size() == b.spans.size());
        spans += int(a.spans.size());
        for (std::size_t k = 0; k < a.spans.size(); ++k) {
            CHECK(a.spans[k].t0 == Approx(b.spans[k].t0).margin(1e-8));
            CHECK(a.spans[k].t1 == Approx(b.spans[k].t1).margin(1e-8));
        }
    }
    CHECK(spans > 300);
    // through both tubes: two spans, and the hole between them is outside
    const Hits h = hits_of(poly, Vec3(-3, 0, 0), Vec3(1, 0, 0));
    REQUIRE(h.spans.size() == 2);
    CHECK(h.spans[0].t0 == Approx(1.7));
    CHECK(h.spans[0].t1 == Approx(2.3));
    CHECK(h.spans[1].t0 == Approx(3.7));
    CHECK(h.spans[1].t1 == Approx(4.3));
    CHECK(shape_inside(poly, Vec3(1, 0, 0)));
    CHECK_FALSE(shape_inside(poly, Vec3(0, 0, 0)));
}

TEST_CASE("poly: unbounded inside (x^3 + y^2 + z^2 < 1 runs to x = -inf)", "[geometry][poly]") {
    PolyShape p;
    p.order = 3;
    p.terms = {{3, 0, 0, 1.0}, {0, 2, 0, 1.0}, {0, 0, 2, 1.0}, {0, 0, 0, -1.0}};
    const Hits h = hits_of(p, Vec3(0, 0, 0), Vec3(1, 0, 0));
    REQUIRE(h.spans.size() == 1);
    CHECK(h.spans[0].t0 == -kInf);
    CHECK(h.spans[0].t1 == Approx(1.0));
}

TEST_CASE("superellipsoid <1,1> is the unit sphere, <2,2> the octahedron", "[geometry][superellipsoid]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    const Shape se = make_superellipsoid(1.0, 1.0), oct = make_superellipsoid(2.0, 2.0);
    const Shape sph = SphereShape{Vec3(0.0), 1.0};
    int n_oct = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 o(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
        const Hits a = hits_of(se, o, d), b = hits_of(sph, o, d);
        REQUIRE(a.spans.size() == b.spans.size());
        for (std::size_t k = 0; k < a.spans.size(); ++k) {
            CHECK(a.spans[k].t0 == Approx(b.spans[k].t0).margin(1e-9));
            CHECK(a.spans[k].t1 == Approx(b.spans[k].t1).margin(1e-9));
        }
        // the octahedron: each span end satisfies |x| + |y| + |z| = 1
        const Hits h = hits_of(oct, o, d);
        REQUIRE(h.spans.size() <= 1);
        for (const Span& s : h.spans) {
            ++n_oct;
            for (double t : {s.t0, s.t1}) {
                const Vec3 p = o + t * d;
                CHECK(std::abs(p.x) + std::abs(p.y) + std::abs(p.z) == Approx(1.0).margin(1e-9));
            }
            CHECK(shape_inside(oct, o + 0.5 * (s.t0 + s.t1) * d));
        }
    }
    CHECK(n_oct > 100);
}

TEST_CASE("superellipsoid <3,3>: a pinched star, two spans along a line past its waist", "[geometry][superellipsoid]") {
    // in z = 0 the star is the astroid |x|^(2/3) + |y|^(2/3) < 1; the line x + y = 0.8 runs
    // through the arm along y, out past the waist at (0.4, 0.4), into the arm along x
    const Shape star = make_superellipsoid(3.0, 3.0);
    const Vec3 o(-0.5, 1.3, 0), d(1, -1, 0);
    const Hits h = hits_of(star, o, d);
    REQUIRE(h.spans.size() == 2);
    for (const Span& s : h.spans)
        for (double t : {s.t0, s.t1}) {
            const Vec3 p = o + t * d;
            CHECK(std::pow(std::abs(p.x), 2.0 / 3) + std::pow(std::abs(p.y), 2.0 / 3) == Approx(1.0).margin(1e-9));
        }
    CHECK(h.spans[0].t1 < 0.9);  // the waist (t = 0.9) is outside
    CHECK(h.spans[1].t0 > 0.9);
    CHECK_FALSE(shape_inside(star, Vec3(0.4, 0.4, 0)));
    CHECK(shape_inside(star, Vec3(0.8, 0.0, 0)));
}

TEST_CASE("sor: a cylinder r = 1 between y = 0 and 1 (r^2 constant), with caps", "[geometry][sor]") {
    const Shape s = make_sor({{1, -1}, {1, 0}, {1, 1}, {1, 2}}, false);
    const Hits h = hits_of(s, Vec3(-3, 0.5, 0), Vec3(1, 0, 0));
    REQUIRE(h.spans.size() == 1);
    CHECK(h.spans[0].t0 == Approx(2.0));
    CHECK(h.spans[0].t1 == Approx(4.0));
    const Hits v = hits_of(s, Vec3(0.3, -2, 0), Vec3(0, 1, 0));  // through both caps
    REQUIRE(v.spans.size() == 1);
    CHECK(v.spans[0].t0 == Approx(2.0));
    CHECK(v.spans[0].t1 == Approx(3.0));
    CHECK(shape_inside(s, Vec3(0.5, 0.5, 0)));
    CHECK_FALSE(shape_inside(s, Vec3(0.5, 1.5, 0)));
    const Shape open = make_sor({{1, -1}, {1, 0}, {1, 1}, {1, 2}}, true);
    const Hits o = hits_of(open, Vec3(0.3, -2, 0), Vec3(0, 1, 0));
    CHECK(o.spans.empty());
    CHECK(o.sheets.empty());  // the open tube is not crossed along its axis
    CHECK(hits_of(open, Vec3(-3, 0.5, 0), Vec3(1, 0, 0)).sheets.size() == 2);
}
