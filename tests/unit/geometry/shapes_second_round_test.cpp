// height_field, blob, prism and lathe (docs/shapes.md): crossings against analytic values,
// the spans against the inside test on random lines, and each in CSG.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "scene_helpers.hpp"
#include "tracer/geometry/shapes.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {

Object blob_of(std::vector<BlobComponent> comps, double threshold) {
    Blob b;
    b.components = std::move(comps);
    b.threshold = threshold;
    return object(b);
}
BlobComponent ball(Vec3 c, double r, double s) {
    BlobComponent k;
    k.a = c;
    k.radius = r;
    k.strength = s;
    return k;
}
Object prism_of(SplineType t, bool conic, double h1, double h2, std::vector<Vec2> pts) {
    Prism p;
    p.spline = t;
    p.conic = conic;
    p.h1 = h1;
    p.h2 = h2;
    p.points = std::move(pts);
    return object(p);
}
Object lathe_of(SplineType t, std::vector<Vec2> pts) {
    Lathe l;
    l.spline = t;
    l.points = std::move(pts);
    return object(l);
}

// Along random lines through the object's neighbourhood: between consecutive crossings, a
// point is inside the solid exactly when the crossing before it was an entry (and outside
// before the first crossing). Returns the number of lines with at least one crossing.
int check_spans_against_inside(const Object& o, double extent, unsigned seed, int lines = 300) {
    Scene sc;
    sc.objects.push_back(o);
    RenderScene rs(sc);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int hit_lines = 0;
    for (int k = 0; k < lines; ++k) {
        const Vec3 target(u(rng) * extent, u(rng) * extent, u(rng) * extent);
        Vec3 dir(u(rng), u(rng), u(rng));
        if (glm::length(dir) < 1e-3) continue;
        dir = glm::normalize(dir);
        const Ray r{target - 4.0 * extent * dir, dir};
        const auto h = crossings(rs, r, 0.0, 8.0 * extent);
        if (!h.empty()) ++hit_lines;
        bool inside = false;
        double t_prev = 0.0;
        for (std::size_t i = 0; i <= h.size(); ++i) {
            const double t_next = i < h.size() ? h[i].t : 8.0 * extent;
            if (t_next - t_prev > 1e-6) {
                const Vec3 mid = r.origin + 0.5 * (t_prev + t_next) * r.dir;
                INFO("line " << k << " gap " << i << " of " << h.size());
                CHECK(!rs.containing(mid).empty() == inside);
            }
            if (i < h.size()) {
                // an entry comes after outside, an exit after inside
                CHECK(h[i].entering == !inside);
                // the normal points out of the solid: against the ray where it enters
                CHECK((glm::dot(h[i].geometric_normal, r.dir) < 0.0) == h[i].entering);
                inside = h[i].entering;
                t_prev = h[i].t;
            }
        }
        CHECK(!inside);
    }
    return hit_lines;
}

}  // namespace

TEST_CASE("blob: one sphere component has POV-Ray's field radius", "[geometry][blob]") {
    // s (1 - d^2/r^2)^2 = t  =>  d = r sqrt(1 - sqrt(t / s))
    const double r = 2.0, s = 1.5, t = 0.6;
    const double d = r * std::sqrt(1.0 - std::sqrt(t / s));
    const auto h = crossings_of(blob_of({ball(Vec3(0.0), r, s)}, t), Ray{Vec3(-5, 0, 0), Vec3(1, 0, 0)});
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(5.0 - d).epsilon(1e-12));
    CHECK(h[1].t == Approx(5.0 + d).epsilon(1e-12));
    CHECK(h[0].normal.x == Approx(-1.0));
}

TEST_CASE("blob: a cylinder component is a capsule of the same field", "[geometry][blob]") {
    BlobComponent c;
    c.cylinder = true;
    c.a = Vec3(0, -1, 0);
    c.b = Vec3(0, 1, 0);
    c.radius = 1.0;
    c.strength = 1.0;
    const double t = 0.25, d = std::sqrt(1.0 - std::sqrt(t));
    const Object o = blob_of({c}, t);
    const auto side = crossings_of(o, Ray{Vec3(-5, 0.3, 0), Vec3(1, 0, 0)});
    REQUIRE(side.size() == 2);
    CHECK(side[0].t == Approx(5.0 - d).epsilon(1e-12));
    const auto along = crossings_of(o, Ray{Vec3(0, -5, 0), Vec3(0, 1, 0)});
    REQUIRE(along.size() == 2);
    CHECK(along[0].t == Approx(4.0 - d).epsilon(1e-12));
    CHECK(along[1].t == Approx(6.0 + d).epsilon(1e-12));
}

TEST_CASE("blob: a scaled component is an ellipsoid", "[geometry][blob]") {
    BlobComponent c = ball(Vec3(0.0), 1.0, 1.0);
    c.transform = Transform::scale(Vec3(2, 1, 1));
    const double t = 0.25, d = std::sqrt(1.0 - std::sqrt(t));
    const auto h = crossings_of(blob_of({c}, t), Ray{Vec3(-5, 0, 0), Vec3(1, 0, 0)});
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(5.0 - 2.0 * d).epsilon(1e-12));
}

TEST_CASE("blob: spans agree with the inside test (several overlapping components)", "[geometry][blob]") {
    BlobComponent cyl;
    cyl.cylinder = true;
    cyl.a = Vec3(-1, -1, 0.5);
    cyl.b = Vec3(1, 1, 0.5);
    cyl.radius = 0.6;
    cyl.strength = 1.5;
    BlobComponent e = ball(Vec3(0.2, 0, 0), 1.0, 1.0);
    e.transform = Transform::rotate(Vec3(20, 30, 0)).then(Transform::scale(Vec3(1.5, 1, 1)));
    const Object o = blob_of({ball(Vec3(-0.8, 0, 0), 1.2, 1.0), ball(Vec3(0.8, 0, 0), 1.2, 1.0), cyl, e,
                              ball(Vec3(0, 0.5, 0), 0.6, -0.8)},
                             0.6);
    CHECK(check_spans_against_inside(o, 2.0, 1) > 50);
}

TEST_CASE("prism: a linear square is the box, conic sweep scales with y", "[geometry][prism]") {
    const Object sq = prism_of(SplineType::Linear, false, 0, 1, {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}});
    const auto h = crossings_of(sq, Ray{Vec3(-5, 0.5, 0.2), Vec3(1, 0, 0)});
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.0));
    CHECK(h[1].t == Approx(6.0));
    CHECK(h[0].normal.x == Approx(-1.0));
    CHECK(h[1].normal.x == Approx(1.0));
    const auto v = crossings_of(sq, Ray{Vec3(0.3, 5, 0.1), Vec3(0, -1, 0)});
    REQUIRE(v.size() == 2);
    CHECK(v[0].t == Approx(4.0));
    CHECK(v[0].normal.y == Approx(1.0));
    const Object cone = prism_of(SplineType::Linear, true, 0.5, 1, {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}});
    const auto c = crossings_of(cone, Ray{Vec3(-5, 0.75, 0), Vec3(1, 0, 0)});
    REQUIRE(c.size() == 2);
    CHECK(c[0].t == Approx(5.0 - 0.75));
    CHECK(c[1].t == Approx(5.0 + 0.75));
}

TEST_CASE("prism: spans agree with the inside test for every spline and sweep", "[geometry][prism]") {
    // a square with a square hole (two outlines), and curved outlines
    CHECK(check_spans_against_inside(prism_of(SplineType::Linear, false, -0.5, 1,
                                              {{-2, -2}, {2, -2}, {2, 2}, {-2, 2}, {-2, -2}, {-1, -1}, {1, -1}, {0, 1}, {-1, -1}}),
                                     2.5, 2) > 50);
    CHECK(check_spans_against_inside(prism_of(SplineType::Quadratic, false, 0, 1,
                                              {{0, -1}, {1, 0}, {0, 1.5}, {-1, 0}, {0, -1}, {1, 0}, {0, 1.5}}),
                                     1.8, 3) > 50);
    CHECK(check_spans_against_inside(prism_of(SplineType::Cubic, true, 0.2, 1,
                                              {{0, -1}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}, {0, 1}}),
                                     1.2, 4) > 50);
    CHECK(check_spans_against_inside(prism_of(SplineType::Bezier, false, 0, 1,
                                              {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 1}, {-1, 1}, {-1, 0}, {0, 0}}),
                                     1.5, 5) > 50);
}

TEST_CASE("lathe: a linear profile of a cylinder", "[geometry][lathe]") {
    const Object o = lathe_of(SplineType::Linear, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    const auto h = crossings_of(o, Ray{Vec3(-5, 0.5, 0), Vec3(1, 0, 0)});
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.0));
    CHECK(h[1].t == Approx(6.0));
    CHECK(h[0].normal.x == Approx(-1.0));
    const auto v = crossings_of(o, Ray{Vec3(0.5, -5, 0.2), Vec3(0, 1, 0)});
    REQUIRE(v.size() == 2);
    CHECK(v[0].t == Approx(5.0));
    CHECK(v[1].t == Approx(6.0));
    CHECK(v[0].normal.y == Approx(-1.0));
    // a horizontal line (d.y = 0) meets the wall circle
    const auto s = crossings_of(o, Ray{Vec3(-5, 0.25, 0.6), Vec3(1, 0, 0)});
    REQUIRE(s.size() == 2);
    CHECK(s[0].t == Approx(5.0 - 0.8));
}

TEST_CASE("lathe: spans agree with the inside test for every spline", "[geometry][lathe]") {
    CHECK(check_spans_against_inside(lathe_of(SplineType::Quadratic, {{0, -0.5}, {0, 0}, {1, 0.5}, {0.4, 1.5}, {0, 2}, {0, 2.5}}),
                                     1.5, 6) > 50);
    CHECK(check_spans_against_inside(
              lathe_of(SplineType::Cubic, {{0, -0.1}, {0, 0}, {1, 0.5}, {0.5, 1.5}, {1, 2.5}, {0, 2.5}, {0, 2}}), 1.5, 7) > 50);
    CHECK(check_spans_against_inside(
              lathe_of(SplineType::Bezier, {{0, 0}, {1, 0}, {1.5, 1}, {1, 2}, {1, 2}, {0.5, 2.5}, {0.3, 2.5}, {0, 2}}), 1.8, 8) > 50);
}

TEST_CASE("height_field: a plateau and a ramp, spans against the inside test", "[geometry][height_field]") {
    // 3 x 3 grid, all at half height: the surface is y = 32768 (grid units)
    const HeightFieldShape flat{make_height_field(3, 3, std::vector<double>(9, 32768.0), 0.0, false)};
    Hits h;
    flat.hits(nullptr, Vec3(1.0, 60000.0, 0.7), Vec3(0.0, -1.0, 0.0), -kInf, kInf, h);
    REQUIRE(h.spans.size() == 1);
    CHECK(h.spans[0].t0 == Approx(60000.0 - 32768.0));
    CHECK(h.spans[0].t1 == kInf);  // inside is unbounded below, as POV-Ray's test
    // a ramp rising along x, seen along random lines: the spans agree with inside()
    std::vector<double> rows;
    for (int z = 0; z < 5; ++z)
        for (int x = 0; x < 6; ++x) rows.push_back(x * 10000.0 + ((x * 7 + z * 3) % 5) * 1500.0);
    const HeightFieldShape ramp{make_height_field(6, 5, rows, 0.1, true)};
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int spans = 0;
    for (int k = 0; k < 400; ++k) {
        const Vec3 a(u(rng) * 6 - 0.5, u(rng) * 70000, u(rng) * 5 - 0.5), b(u(rng) * 6 - 0.5, u(rng) * 70000, u(rng) * 5 - 0.5);
        const Vec3 d = b - a;
        Hits hh;
        ramp.hits(nullptr, a, d, -kInf, kInf, hh);
        spans += int(hh.spans.size());
        for (int j = 0; j <= 200; ++j) {
            const double t = -1.0 + 3.0 * j / 200.0;
            bool near_end = false;
            for (const Span& s : hh.spans)
                near_end = near_end || std::abs(t - s.t0) < 1e-7 || std::abs(t - s.t1) < 1e-7;
            if (near_end) continue;
            INFO("line " << k << " t " << t);
            CHECK(in_spans(hh.spans, t) == ramp.inside(a + t * d));
        }
    }
    CHECK(spans > 100);
}

TEST_CASE("the new shapes in CSG: box minus prism, lathe and blob intersected with a box", "[geometry][csg]") {
    const Object hole = prism_of(SplineType::Linear, false, -1, 2, {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}});
    const auto h = crossings_of(csg(CsgOp::Difference, {box(Vec3(-2, 0, -2), Vec3(2, 1, 2)), hole}),
                                Ray{Vec3(-5, 0.5, 0.1), Vec3(1, 0, 0)});
    REQUIRE(h.size() == 4);
    CHECK(h[1].t == Approx(4.0));
    CHECK_FALSE(h[1].entering);
    CHECK(h[1].normal.x == Approx(1.0));  // out of the result, into the hole
    CHECK(h[2].t == Approx(6.0));
    CHECK(h[2].entering);
    const Object vase = lathe_of(SplineType::Linear, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    const auto l = crossings_of(csg(CsgOp::Intersection, {vase, box(Vec3(0, -1, -1), Vec3(2, 2, 1))}),
                                Ray{Vec3(-5, 0.5, 0), Vec3(1, 0, 0)});
    REQUIRE(l.size() == 2);
    CHECK(l[0].t == Approx(5.0));
    CHECK(l[1].t == Approx(6.0));
    CHECK(check_spans_against_inside(csg(CsgOp::Difference, {box(Vec3(-1.5), Vec3(1.5)),
                                                             blob_of({ball(Vec3(-0.5, 0, 0), 1, 1), ball(Vec3(0.5, 0, 0), 1, 1)}, 0.5)}),
                                     1.8, 10) > 50);
}
