// julia_fractal (docs/shapes.md): the orbit test against independently written orbits, the
// crossings of sets with a known shape, and spans against the inside test in CSG.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <random>

#include "scene_helpers.hpp"
#include "tracer/geometry/shapes.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {

Object julia(Vec4 c, bool hyper, JuliaFunc f, int iters = 20) {
    JuliaFractal j;
    j.c = c;
    j.hypercomplex = hyper;
    j.func = f;
    j.max_iteration = iters;
    return object(j);
}

bool contained(const RenderScene& rs, const Vec3& p) { return !rs.containing(p).empty(); }

// Quaternion z -> z^2 + c written directly from the quaternion square (x^2 - |v|^2, 2 x v),
// with POV-Ray's escape value (1 + |c| clipped to 2, squared; docs/shapes.md).
bool quaternion_orbit_bounded(Vec4 z, Vec4 c, int n) {
    double r = std::min(2.0, 1.0 + glm::length(c) + 1e-8);
    const double exit = r * r + 1e-8;
    for (int i = 0; i < n; ++i) {
        if (glm::dot(z, z) > exit) return false;
        const double x = z.x;
        const Vec3 v(z.y, z.z, z.w);
        const Vec3 v2 = 2.0 * x * v;
        z = Vec4(x * x - glm::dot(v, v), v2.x, v2.y, v2.z) + c;
    }
    return true;
}

// A hypercomplex map in its duplex form: two complex orbits, a = (x - w, y + z) and
// b = (x + w, y - z), each under f(.) + c's duplex parts; escape at (|a|^2 + |b|^2)/2 > 16.
template <class F>
bool duplex_orbit_bounded(Vec4 q, Vec4 c, int n, F f) {
    using C = std::complex<double>;
    C a(q.x - q.w, q.y + q.z), b(q.x + q.w, q.y - q.z);
    const C ca(c.x - c.w, c.y + c.z), cb(c.x + c.w, c.y - c.z);
    for (int i = 0; i < n; ++i) {
        if (0.5 * (std::norm(a) + std::norm(b)) > 16.0) return false;
        a = f(a) + ca;
        b = f(b) + cb;
    }
    return true;
}

}  // namespace

TEST_CASE("julia_fractal: the quaternion orbit test agrees with an independent orbit", "[geometry][julia]") {
    const Vec4 c(-0.083, 0.0, -0.83, -0.025);
    Scene sc;
    sc.objects.push_back(julia(c, false, JuliaFunc::Sqr, 8));
    RenderScene rs(sc);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    int in = 0;
    for (int k = 0; k < 4000; ++k) {
        const Vec3 p(u(rng), u(rng), u(rng));
        const bool truth = quaternion_orbit_bounded(Vec4(p, 0.0), c, 8);
        in += truth;
        CHECK(contained(rs, p) == truth);
    }
    CHECK(in > 100);  // the sample meets the set
}

TEST_CASE("julia_fractal: c = 0 squares to the unit ball", "[geometry][julia]") {
    // |z| < 1 stays bounded, |z| > 1 escapes (quickly enough for 20 squarings beyond 1 + 1e-5)
    const Object o = julia(Vec4(0.0), false, JuliaFunc::Sqr, 20);
    const auto h = crossings_of(o, Ray{Vec3(0.2, 0.1, -3.0), Vec3(0, 0, 1)});
    REQUIRE(h.size() == 1);  // alone: POV-Ray's first hit only
    const double z = std::sqrt(1.0 - 0.04 - 0.01);
    CHECK(h[0].t == Approx(3.0 - z).margin(1e-4));
    CHECK(h[0].entering);
    const Vec3 n = glm::normalize(h[0].normal);
    CHECK(n.x == Approx(0.2).margin(1e-3));
    CHECK(n.z == Approx(-z).margin(1e-3));
    // in a CSG the whole line counts: both crossings, the ball's span
    const Object both = csg(CsgOp::Intersection, {o, box(Vec3(-5), Vec3(5))});
    const auto hc = crossings_of(both, Ray{Vec3(0.2, 0.1, -3.0), Vec3(0, 0, 1)});
    REQUIRE(hc.size() == 2);
    CHECK(hc[0].t == Approx(3.0 - z).margin(1e-4));
    CHECK(hc[1].t == Approx(3.0 + z).margin(1e-4));
    CHECK(!hc[1].entering);
}

TEST_CASE("julia_fractal: hypercomplex sqr and exp agree with their duplex orbits", "[geometry][julia]") {
    const Vec4 c(0.2, -0.3, 0.1, 0.0), ce(-1.0, 0.0, 0.0, 0.0);  // exp(z) - 1 keeps Re z < 0 near 0
    Scene sq, ex;
    sq.objects.push_back(julia(c, true, JuliaFunc::Sqr, 10));
    ex.objects.push_back(julia(ce, true, JuliaFunc::Exp, 10));
    RenderScene rsq(sq), rex(ex);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    int in_sq = 0, in_ex = 0;
    for (int k = 0; k < 3000; ++k) {
        const Vec3 p(u(rng), u(rng), u(rng));
        const bool t_sq = duplex_orbit_bounded(Vec4(p, 0.0), c, 10, [](std::complex<double> a) { return a * a; });
        // POV-Ray 3.7 starts its function iterations from z = y (docs/shapes.md)
        const bool t_ex = duplex_orbit_bounded(Vec4(p.x, p.y, p.y, 0.0), ce, 10,
                                               [](std::complex<double> a) { return std::exp(a); });
        in_sq += t_sq;
        in_ex += t_ex;
        CHECK(contained(rsq, p) == t_sq);
        CHECK(contained(rex, p) == t_ex);
    }
    CHECK(in_sq > 50);
    CHECK(in_ex > 50);
}

TEST_CASE("julia_fractal: CSG spans agree with the orbit test along random lines", "[geometry][julia]") {
    const Object o = csg(CsgOp::Difference, {julia(Vec4(-0.083, 0.0, -0.83, -0.025), false, JuliaFunc::Sqr, 6),
                                            sphere(Vec3(0.6, 0.0, 0.0), 0.5)});
    Scene sc;
    sc.objects.push_back(o);
    RenderScene rs(sc);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int hit_lines = 0;
    for (int k = 0; k < 150; ++k) {
        Vec3 dir = glm::normalize(Vec3(u(rng), u(rng), u(rng)) + Vec3(1e-3));
        const Ray r{Vec3(u(rng), u(rng), u(rng)) * 0.5 - 4.0 * dir, dir};
        const auto h = crossings(rs, r, 0.0, 8.0);
        hit_lines += !h.empty();
        bool inside = false;
        double t_prev = 0.0;
        for (std::size_t i = 0; i <= h.size(); ++i) {
            const double t_next = i < h.size() ? h[i].t : 8.0;
            if (t_next - t_prev > 1e-5) CHECK(contained(rs, r.origin + 0.5 * (t_prev + t_next) * r.dir) == inside);
            if (i < h.size()) {
                CHECK(h[i].entering == !inside);
                inside = h[i].entering;
                t_prev = h[i].t;
            }
        }
        CHECK(!inside);
    }
    CHECK(hit_lines > 30);
}
