// isosurface: spans agree with the inside test, roots are within the accuracy of the exact
// surface, container walls close the volume (and are invisible when open).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "scene/function.hpp"
#include "tracer/function/program.hpp"
#include "tracer/geometry/isosurface.hpp"

using namespace pov;
using namespace pov::trace;

namespace {

// function { internal(n)(x, y, z, params...) } as the parser builds it
std::shared_ptr<const fn::Program> internal_fn(int n, std::vector<double> params) {
    auto body = std::make_shared<fn::Node>();
    body->op = fn::Op::Internal;
    body->index = n;
    for (int i = 0; i < 3; ++i) {
        auto v = std::make_shared<fn::Node>();
        v->op = fn::Op::Var;
        v->slot = i;
        body->args.push_back(v);
    }
    for (double p : params) {
        auto c = std::make_shared<fn::Node>();
        c->op = fn::Op::Const;
        c->value = p;
        body->args.push_back(c);
    }
    fn::Function f;
    f.params = {"x", "y", "z"};
    f.body = body;
    return fn::compile(f);
}

IsosurfaceShape make(std::shared_ptr<const fn::Program> f, double max_gradient) {
    IsosurfaceShape s;
    s.f = std::move(f);
    s.max_gradient = max_gradient;
    s.lo = Vec3(-1.0);
    s.hi = Vec3(1.0);
    s.stats = std::make_shared<IsosurfaceStats>();
    s.stats->max_gradient = max_gradient;
    return s;
}

// Every span's middle is inside, every gap's middle is outside, and each end on the function's
// surface is within the accuracy of it.
void check_consistent(const IsosurfaceShape& s, int rays, int& spans_seen) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < rays; ++i) {
        const Vec3 o(3.0 * u(rng), 3.0 * u(rng), -3.0);
        const Vec3 target(0.9 * u(rng), 0.9 * u(rng), 0.9 * u(rng));
        const Vec3 d = (target - o) * (0.5 + std::abs(u(rng)));  // not unit: t is the world parameter
        Hits h;
        s.hits(nullptr, o, d, -kInf, kInf, h);
        for (std::size_t k = 0; k < h.spans.size(); ++k) {
            const Span& sp = h.spans[k];
            REQUIRE(sp.t0 < sp.t1);
            CHECK(s.inside(o + 0.5 * (sp.t0 + sp.t1) * d));
            for (double t : {sp.t0, sp.t1}) {
                const Vec3 p = o + t * d;
                const bool wall = std::abs(std::abs(p.x) - 1) < 1e-9 || std::abs(std::abs(p.y) - 1) < 1e-9 ||
                                  std::abs(std::abs(p.z) - 1) < 1e-9;
                if (!wall) CHECK(std::abs(s.value(p)) < 2.0 * s.accuracy * s.max_gradient * glm::length(d));
            }
            if (k + 1 < h.spans.size()) CHECK_FALSE(s.inside(o + 0.5 * (sp.t1 + h.spans[k + 1].t0) * d));
            ++spans_seen;
        }
    }
}

}  // namespace

TEST_CASE("isosurface of f_sphere: roots within the accuracy of the sphere", "[isosurface]") {
    const IsosurfaceShape s = make(internal_fn(61, {0.8}), 1.1);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int hit = 0;
    for (int i = 0; i < 500; ++i) {
        const Vec3 o(2.0 * u(rng), 2.0 * u(rng), -4.0);
        const Vec3 d = glm::normalize(Vec3(0.3 * u(rng), 0.3 * u(rng), 1.0)) * 2.0;
        Hits h;
        s.hits(nullptr, o, d, -kInf, kInf, h);
        double t0, t1;
        const bool exact = sphere_roots(SphereShape{Vec3(0.0), 0.8}, o, d, t0, t1);
        // a chord shorter than the accuracy may be missed, as in POV-Ray
        if (exact && (t1 - t0) * glm::length(d) > 0.01) {
            REQUIRE(h.spans.size() == 1);
            CHECK(std::abs(h.spans[0].t0 - t0) * glm::length(d) < s.accuracy);
            CHECK(std::abs(h.spans[0].t1 - t1) * glm::length(d) < s.accuracy);
            ++hit;
        } else if (!exact) {
            CHECK(h.spans.empty());
        }
    }
    CHECK(hit > 40);
    // f_sphere's gradient is 1 everywhere: the largest slope seen is 1 (up to rounding)
    CHECK(s.stats->max_found.load() == Approx(1.0).epsilon(1e-2));
    CHECK(isosurface_gradient_warning(*s.stats).empty());
}

TEST_CASE("isosurface spans agree with its inside test", "[isosurface]") {
    int spans = 0;
    check_consistent(make(internal_fn(70, {0.6, 0.25}), 1.1), 400, spans);  // f_torus: two spans per ray often
    check_consistent(make(internal_fn(60, {0.2, 0.8, 0.6, 0.7}), 1.1), 400, spans);  // f_rounded_box
    CHECK(spans > 300);
}

TEST_CASE("a closed isosurface is cut by its container, an open one has no wall", "[isosurface]") {
    // f = x + 10: inside everywhere in the box
    IsosurfaceShape s = make(internal_fn(61, {5.0}), 1.1);  // sphere of radius 5 covers the box
    Hits h;
    s.hits(nullptr, Vec3(0, 0, -3), Vec3(0, 0, 1), -kInf, kInf, h);
    REQUIRE(h.spans.size() == 1);
    CHECK(h.spans[0].t0 == Approx(2.0));
    CHECK(h.spans[0].t1 == Approx(4.0));
    CHECK(h.spans[0].b0.part == 1);
    Vec2 uv;
    CHECK(s.normal(Vec3(0, 0, -1), 1, uv) == Vec3(0, 0, -1));
    s.open = true;
    h.clear();
    s.hits(nullptr, Vec3(0, 0, -3), Vec3(0, 0, 1), -kInf, kInf, h);
    REQUIRE(h.spans.size() == 1);
    CHECK(h.spans[0].b0.leaf == nullptr);  // no visible surface at the container
}

TEST_CASE("a too small max_gradient is reported as POV-Ray does", "[isosurface]") {
    // f_sphere scaled by 4 through f_ellipsoid: gradient 4
    IsosurfaceShape s = make(internal_fn(17, {4.0, 4.0, 4.0}), 2.5);
    s.threshold = 2.0;
    Hits h;
    for (int i = 0; i < 20; ++i) s.hits(nullptr, Vec3(0.01 * i, 0, -3), Vec3(0, 0, 1), -kInf, kInf, h);
    const std::string w = isosurface_gradient_warning(*s.stats);
    CHECK_THAT(w, Catch::Contains("The maximum gradient found was 4.000") &&
                      Catch::Contains("set to 2.500. The isosurface may contain holes!"));
}

// Robustness of the lone query (POV-Ray's first-root search): from random points inside a
// closed f_sphere isosurface in random directions, the first crossing is always the exit and
// lies within the accuracy outside the exact sphere (the root is the far end of an interval
// shorter than the accuracy on which the searched sign drops below 0); from random points
// outside, aimed at the sphere, the first crossing is the entry, within the accuracy inside. Figures in tests/stress/RESULTS.md.
TEST_CASE("a lone isosurface has no leaks from inside and every root within the accuracy", "[isosurface][stress]") {
    const double radius = 0.8;
    IsosurfaceShape s = make(internal_fn(61, {radius}), 1.1);
    s.lone = true;
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto direction = [&] {
        for (;;) {
            const Vec3 v(u(rng), u(rng), u(rng));
            const double l = glm::length(v);
            if (l > 0.1 && l <= 1.0) return v / l;
        }
    };
    const int rays = 1000000;
    long leaks = 0, wrong_side = 0, off_surface = 0;
    double worst = 0.0;
    for (int i = 0; i < rays; ++i) {
        const bool from_inside = (i & 1) == 0;
        Vec3 o, d;
        if (from_inside) {
            do o = Vec3(u(rng), u(rng), u(rng)) * radius;
            while (glm::length(o) > radius - 0.01);
            d = direction();
        } else {
            o = direction() * 3.0;
            d = glm::normalize(direction() * (radius * 0.9) * std::abs(u(rng)) - o);
        }
        Hits h;
        s.hits(nullptr, o, d, 1e-9, kInf, h);
        // the first crossing after the origin, and whether it is an entry (the lone query's
        // span from inside starts before the origin; one from outside starts at the entry)
        if (h.spans.empty()) {
            ++leaks;  // inside: no exit; outside: every ray is aimed into the sphere
            continue;
        }
        const Span& sp = h.spans[0];
        const bool entry = sp.t0 > 0.0;
        const double t = entry ? sp.t0 : sp.t1;
        if (entry == from_inside) ++wrong_side;
        const double miss = radius - glm::length(o + t * d);
        worst = std::max(worst, std::abs(miss));
        // the root is the far end of its interval: just inside at an entry, just outside at an exit
        if (!(entry ? miss >= 0.0 && miss <= s.accuracy : miss <= 0.0 && miss >= -s.accuracy)) ++off_surface;
    }
    std::printf("FIGURE isosurface_sphere lone rays %d  leaks %ld  wrong_side %ld  off_surface %ld  worst %.3g (bound 0, accuracy %g)\n",
                rays, leaks, wrong_side, off_surface, worst, s.accuracy);
    CHECK(leaks == 0);
    CHECK(wrong_side == 0);
    CHECK(off_surface == 0);
}
