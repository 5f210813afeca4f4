// Bounds of volumes cut out by planes (halfspace_bounds and the CSG node boxes built with
// it): the box must hold every point of the volume (a box too small would lose surfaces),
// and it should be the polytope's own box, not the whole space as POV-Ray's rule gives.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "scene_helpers.hpp"
#include "tracer/geometry/halfspace_bounds.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
bool holds(const AABB& b, const Vec3& p) {
    return p.x >= b.lo.x && p.x <= b.hi.x && p.y >= b.lo.y && p.y <= b.hi.y && p.z >= b.lo.z && p.z <= b.hi.z;
}
Object plane(Vec3 n, double d) { return geomtest::object(Plane{n, d}); }

// The box RenderScene prepares for one object.
bool scene_box(const Object& o, AABB& box) {
    Scene sc;
    sc.objects.push_back(o);
    RenderScene rs(sc);
    return rs.bounds(box.lo, box.hi);
}
}  // namespace

TEST_CASE("halfspace_bounds: a rotated cube given by its six face planes", "[halfspace]") {
    const Transform r = Transform::rotate(Vec3(20.0, 35.0, -50.0));
    std::vector<HalfSpace> hs;
    for (int a = 0; a < 3; ++a)
        for (double s : {1.0, -1.0}) {
            Vec3 n(0.0);
            n[a] = s;
            hs.push_back(HalfSpace{r.vector(n) * 3.0, 3.0 * 2.0});  // |x_a| <= 2, normal not unit
        }
    AABB exact;
    for (int i = 0; i < 8; ++i)
        exact.extend(r.point(Vec3((i & 1) ? 2.0 : -2.0, (i & 2) ? 2.0 : -2.0, (i & 4) ? 2.0 : -2.0)));
    const AABB b = halfspace_bounds(hs, AABB::everything());
    for (int a = 0; a < 3; ++a) {
        CHECK(b.lo[a] <= exact.lo[a]);
        CHECK(b.hi[a] >= exact.hi[a]);
        CHECK(b.lo[a] > exact.lo[a] - 1e-6);
        CHECK(b.hi[a] < exact.hi[a] + 1e-6);
    }
    // a finite box to start from is cut, never widened
    const AABB within{Vec3(-10.0, 0.0, -10.0), Vec3(10.0, 10.0, 10.0)};
    const AABB c = halfspace_bounds(hs, within);
    CHECK(c.lo.y == 0.0);
    CHECK(c.hi.y == Approx(exact.hi.y).margin(1e-6));
}

TEST_CASE("halfspace_bounds: unbounded or contradictory planes keep the given box", "[halfspace]") {
    // a wedge: three planes through one line direction (z stays free)
    const std::vector<HalfSpace> wedge{{Vec3(1, 0, 0), 1.0}, {Vec3(-1, 1, 0), 1.0}, {Vec3(-1, -1, 0), 1.0}};
    CHECK(halfspace_bounds(wedge, AABB::everything()).infinite());
    const AABB within{Vec3(-3.0), Vec3(3.0)};
    const AABB w = halfspace_bounds(wedge, within);
    CHECK(w.lo.z == -3.0);
    CHECK(w.hi.z == 3.0);
    CHECK(w.hi.x == Approx(1.0).margin(1e-6));  // the finite box makes it bounded: cut in x
    // x <= -1 and x >= 1: no point; the box is kept rather than declared empty
    const std::vector<HalfSpace> none{{Vec3(1, 0, 0), -1.0}, {Vec3(-1, 0, 0), -1.0}};
    const AABB n = halfspace_bounds(none, within);
    CHECK(n.lo == within.lo);
    CHECK(n.hi == within.hi);
}

TEST_CASE("halfspace_bounds: random polytopes hold every point inside them", "[halfspace]") {
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(-1.0, 1.0), off(0.5, 2.0);
    int bounded = 0;
    long inside = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const Vec3 centre(u(rng) * 50.0, u(rng) * 50.0, u(rng) * 50.0);
        std::vector<HalfSpace> hs;
        const int m = 4 + trial % 12;
        for (int i = 0; i < m; ++i) {
            const Vec3 n = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
            hs.push_back(HalfSpace{n, glm::dot(n, centre) + off(rng)});
        }
        const AABB b = halfspace_bounds(hs, AABB::everything());
        if (b.infinite()) continue;
        ++bounded;
        // points of the polytope, by rejection in a box twice the size of the returned one
        const Vec3 mid = b.center(), half = b.hi - b.lo;
        for (int k = 0; k < 20000; ++k) {
            const Vec3 p = mid + Vec3(u(rng), u(rng), u(rng)) * half;
            bool in = true;
            for (const HalfSpace& h : hs) in = in && glm::dot(h.n, p) <= h.d;
            if (!in) continue;
            ++inside;
            if (!holds(b, p)) FAIL_CHECK("a point of the polytope outside its box");
        }
        // not the whole space: the polytope of faces at distance <= 2 from `centre` is small
        CHECK(b.hi.x - b.lo.x < 80.0);
    }
    CHECK(bounded > 20);
    CHECK(inside > 10000);  // the sample had weight (23 068 points with this seed)
}

TEST_CASE("CSG node boxes: an intersection of planes is bounded by its polytope", "[halfspace]") {
    // glass.pov's prism: a triangle (-0.6928, 0) (0.6928, 0) (0, 1.2) extruded over |z| <= 0.5
    const double c = std::sqrt(3.0) / 2.0;
    Object prism = geomtest::csg(CsgOp::Intersection,
                                 {plane(Vec3(0, 0, 1), 0.5), plane(Vec3(0, 0, -1), 0.5), plane(Vec3(0, -1, 0), 0.0),
                                  plane(Vec3(c, 0.5, 0), 0.6), plane(Vec3(-c, 0.5, 0), 0.6)});
    const Transform t = Transform::rotate(Vec3(0.0, 20.0, 0.0)).then(Transform::translate(Vec3(2.4, 0.01, -0.4)));
    prism.transform = t;
    AABB b;
    REQUIRE(scene_box(prism, b));  // finite: POV-Ray's rule would leave it unbounded
    const double x = 0.6 / c;
    AABB exact;
    for (double z : {-0.5, 0.5})
        for (const Vec3& v : {Vec3(-x, 0.0, z), Vec3(x, 0.0, z), Vec3(0.0, 1.2, z)}) {
            const Vec3 w = t.point(v);
            CHECK(holds(b, w));
            exact.extend(w);
        }
    for (int a = 0; a < 3; ++a) {
        CHECK(b.lo[a] > exact.lo[a] - 1e-5);
        CHECK(b.hi[a] < exact.hi[a] + 1e-5);
    }
    // rays through the prism still meet both of its surfaces
    const auto hits = geomtest::crossings_of(prism, geomtest::ray(t.point(Vec3(0.0, 0.5, -5.0)), t.vector(Vec3(0, 0, 1))));
    REQUIRE(hits.size() == 2);
    CHECK(hits[0].t == Approx(4.5));
    CHECK(hits[1].t == Approx(5.5));
}

TEST_CASE("CSG node boxes: subtracted planes, an inverse union and clipped_by cut the box", "[halfspace]") {
    const double c = std::sqrt(3.0) / 2.0;
    const Object prism = geomtest::csg(CsgOp::Intersection,
                                       {plane(Vec3(0, 0, 1), 0.5), plane(Vec3(0, 0, -1), 0.5), plane(Vec3(0, -1, 0), 0.0),
                                        plane(Vec3(c, 0.5, 0), 0.6), plane(Vec3(-c, 0.5, 0), 0.6)});
    // prism - (y < 0.6): the top half, y in [0.6, 1.2], x in [-0.3464, 0.3464]
    AABB b;
    REQUIRE(scene_box(geomtest::csg(CsgOp::Difference, {prism, plane(Vec3(0, 1, 0), 0.6)}), b));
    CHECK(b.lo.y == Approx(0.6).margin(1e-6));
    CHECK(b.hi.y == Approx(1.2).margin(1e-6));
    CHECK(b.hi.x == Approx(0.3 / c).margin(1e-6));
    // a big box intersected with the complement of (x < -1 or x > 1): |x| <= 1
    Object outside = geomtest::csg(CsgOp::Union, {plane(Vec3(1, 0, 0), -1.0), plane(Vec3(-1, 0, 0), -1.0)});
    outside.inverse = true;
    REQUIRE(scene_box(geomtest::csg(CsgOp::Intersection, {geomtest::box(Vec3(-5.0), Vec3(5.0)), outside}), b));
    CHECK(b.lo.x == Approx(-1.0).margin(1e-6));
    CHECK(b.hi.x == Approx(1.0).margin(1e-6));
    CHECK(b.hi.y == Approx(5.0).margin(1e-6));
    // a sphere clipped by a plane through its centre: the lower half
    Object half = geomtest::sphere(Vec3(0.0), 2.0);
    half.clipped_by.push_back(plane(Vec3(0, 1, 0), 0.0));
    REQUIRE(scene_box(half, b));
    CHECK(b.hi.y == Approx(0.0).margin(1e-6));
    CHECK(b.lo.y == Approx(-2.0).margin(1e-6));
    // an inverse intersection is not convex: it stays unbounded
    Object inv = prism;
    inv.inverse = true;
    CHECK_FALSE(scene_box(inv, b));
}
