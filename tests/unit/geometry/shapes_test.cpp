// Each primitive's crossings, inside test and normal against hand-derived values.
#include <catch2/catch.hpp>

#include <cmath>

#include "scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {
void check_vec(const Vec3& a, const Vec3& b, double eps = 1e-12) {
    CHECK(a.x == Approx(b.x).margin(eps));
    CHECK(a.y == Approx(b.y).margin(eps));
    CHECK(a.z == Approx(b.z).margin(eps));
}
bool inside(const Object& o, const Vec3& p) {
    Scene sc;
    sc.objects.push_back(o);
    RenderScene rs(sc);
    return !rs.containing(p).empty();
}
}  // namespace

TEST_CASE("sphere spans, inside (strict), normal", "[geometry][shapes]") {
    const auto h = crossings_of(sphere(Vec3(0), 1.0), ray(Vec3(0, 0, -5), Vec3(0, 0, 1)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.0).epsilon(1e-15));
    CHECK(h[0].entering);
    check_vec(h[0].normal, Vec3(0, 0, -1));
    CHECK(h[1].t == Approx(6.0).epsilon(1e-15));
    CHECK_FALSE(h[1].entering);
    check_vec(h[1].normal, Vec3(0, 0, 1));
    CHECK(inside(sphere(Vec3(0), 1.0), Vec3(0, 0, 0.999)));
    CHECK_FALSE(inside(sphere(Vec3(0), 1.0), Vec3(0, 0, 1.0)));
    // grazing at impact parameter r (1 - 1e-8): half chord sqrt(2e-8 - 1e-16) r
    const double b = 1.0 - 1e-8;
    const auto g = crossings_of(sphere(Vec3(0), 1.0), ray(Vec3(-10, b, 0), Vec3(1, 0, 0)));
    REQUIRE(g.size() == 2);
    const double half = std::sqrt(1.0 - b * b);
    CHECK(g[1].t - g[0].t == Approx(2.0 * half).epsilon(1e-7));
}

TEST_CASE("box spans, faces, inclusive inside, axis-aligned rays", "[geometry][shapes]") {
    const Object b = box(Vec3(1, 2, 3), Vec3(-1, -2, -3));  // corners in any order
    auto h = crossings_of(b, ray(Vec3(-5, 0.5, 0), Vec3(1, 0, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == 4.0);
    check_vec(h[0].normal, Vec3(-1, 0, 0));
    CHECK(h[1].t == 6.0);
    check_vec(h[1].normal, Vec3(1, 0, 0));
    h = crossings_of(b, ray(Vec3(0, 0, 10), Vec3(0, 0, -1)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == 7.0);
    check_vec(h[0].normal, Vec3(0, 0, 1));
    // origin exactly on the y = 2 face plane, moving along x: inclusive, still a span
    h = crossings_of(b, ray(Vec3(-5, 2, 0), Vec3(1, 0, 0)));
    CHECK(h.size() == 2);
    // parallel and outside: nothing, no NaN
    CHECK(crossings_of(b, ray(Vec3(-5, 2.5, 0), Vec3(1, 0, 0))).empty());
    CHECK(inside(b, Vec3(1, 2, 3)));  // corner: inclusive
    CHECK_FALSE(inside(b, Vec3(1.0001, 0, 0)));
}

TEST_CASE("box: no NaN for any axis-aligned direction or zero-size boxes", "[geometry][shapes]") {
    const Vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const Object boxes[3] = {box(Vec3(-1), Vec3(1)), box(Vec3(0), Vec3(0)), box(Vec3(-1, 0, -1), Vec3(1, 0, 1))};
    for (const Object& b : boxes) {
        Scene sc;
        sc.objects.push_back(b);
        RenderScene rs(sc);
        for (const Vec3& d : dirs)
            for (double x : {-1.0, 0.0, 0.5, 1.0, 3.0})
                for (double y : {-1.0, 0.0, 1.0}) {
                    const Vec3 o = -3.0 * d + Vec3(x, y, x * y);
                    for (const auto& h : crossings(rs, Ray{o, d})) {
                        CHECK(std::isfinite(h.t));
                        CHECK(std::isfinite(h.normal.x + h.normal.y + h.normal.z));
                        CHECK(glm::length(h.normal) == Approx(1.0));
                    }
                }
    }
    // a ray through a zero-size box is no crossing at all
    CHECK(crossings_of(box(Vec3(0), Vec3(0)), ray(Vec3(-1, 0, 0), Vec3(1, 0, 0))).empty());
}

TEST_CASE("plane: half-space below, from either side", "[geometry][shapes]") {
    const Object p = object(Plane{Vec3(0, 2, 0), 1.0});  // y = 1 (POV-Ray normalises the normal)
    auto h = crossings_of(p, ray(Vec3(0, 5, 0), Vec3(0, -1, 0)));
    REQUIRE(h.size() == 1);
    CHECK(h[0].t == Approx(4.0));
    CHECK(h[0].entering);
    check_vec(h[0].normal, Vec3(0, 1, 0));
    h = crossings_of(p, ray(Vec3(0, -1, 0), Vec3(0, 1, 0)), 1e-4);
    REQUIRE(h.size() == 1);
    CHECK(h[0].t == Approx(2.0));
    CHECK_FALSE(h[0].entering);
    CHECK(inside(p, Vec3(3, 0.9, -7)));
    CHECK_FALSE(inside(p, Vec3(3, 1.1, -7)));
    CHECK(crossings_of(p, ray(Vec3(0, 0, 0), Vec3(1, 0, 0))).empty());
}

TEST_CASE("cylinder: side and caps, open cylinder is a surface", "[geometry][shapes]") {
    Cylinder c{Vec3(0), Vec3(0, 2, 0), 1.0, false};
    auto h = crossings_of(object(c), ray(Vec3(-5, 1, 0), Vec3(1, 0, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.0));
    check_vec(h[0].normal, Vec3(-1, 0, 0));
    CHECK(h[1].t == Approx(6.0));
    h = crossings_of(object(c), ray(Vec3(0.5, -5, 0), Vec3(0, 1, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(5.0));
    check_vec(h[0].normal, Vec3(0, -1, 0));
    CHECK(h[1].t == Approx(7.0));
    check_vec(h[1].normal, Vec3(0, 1, 0));
    CHECK(inside(object(c), Vec3(0.9, 1.9, 0)));
    CHECK_FALSE(inside(object(c), Vec3(0.9, 2.1, 0)));
    c.open = true;
    CHECK(crossings_of(object(c), ray(Vec3(0.5, -5, 0), Vec3(0, 1, 0))).empty());
    h = crossings_of(object(c), ray(Vec3(-5, 1, 0), Vec3(1, 0, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].surface_only);
    CHECK(h[0].t == Approx(4.0));
    CHECK_FALSE(inside(object(c), Vec3(0, 1, 0)));
    // a tilted cylinder: base (1,1,1) cap (3,3,3), radius 0.5; a ray across the axis midpoint
    const Cylinder t{Vec3(1), Vec3(3), 0.5, false};
    const Vec3 mid(2.0), across = glm::normalize(Vec3(1, -1, 0));
    h = crossings_of(object(t), Ray{mid - 5.0 * across, across});
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.5));
    check_vec(h[0].normal, -across);
}

TEST_CASE("cone: slanted side normal and radius", "[geometry][shapes]") {
    const Cone c{Vec3(0), 1.0, Vec3(0, 1, 0), 0.0, false};
    auto h = crossings_of(object(c), ray(Vec3(-5, 0.5, 0), Vec3(1, 0, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.5));
    CHECK(h[1].t == Approx(5.5));
    check_vec(h[0].normal, glm::normalize(Vec3(-1, 1, 0)));
    h = crossings_of(object(c), ray(Vec3(0.25, -5, 0), Vec3(0, 1, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(5.0));    // base cap
    CHECK(h[1].t == Approx(5.75));   // side at y = 0.75 where radius = 0.25
    CHECK(inside(object(c), Vec3(0, 0.5, 0.49)));
    CHECK_FALSE(inside(object(c), Vec3(0, 0.5, 0.51)));
    // frustum with radii 1 and 2 over height 1: at y = 0.5 the radius is 1.5
    const Cone f{Vec3(0), 1.0, Vec3(0, 1, 0), 2.0, false};
    h = crossings_of(object(f), ray(Vec3(-5, 0.5, 0), Vec3(1, 0, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(3.5));
}

TEST_CASE("torus: spans along and across, normals, far from the origin", "[geometry][shapes][torus]") {
    const Object t = object(Torus{2.0, 0.5, false});
    auto h = crossings_of(t, ray(Vec3(-5, 0, 0), Vec3(1, 0, 0)));
    REQUIRE(h.size() == 4);
    const double want[4] = {2.5, 3.5, 6.5, 7.5};
    for (int i = 0; i < 4; ++i) {
        CHECK(h[std::size_t(i)].t == Approx(want[i]).epsilon(1e-12));
        CHECK(h[std::size_t(i)].entering == (i % 2 == 0));
    }
    check_vec(h[0].normal, Vec3(-1, 0, 0));
    check_vec(h[1].normal, Vec3(1, 0, 0));
    h = crossings_of(t, ray(Vec3(2, -5, 0), Vec3(0, 1, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.5).epsilon(1e-12));
    check_vec(h[0].normal, Vec3(0, -1, 0));
    CHECK(crossings_of(t, ray(Vec3(0, 5, 0), Vec3(0, -1, 0))).empty());  // through the hole
    CHECK(inside(t, Vec3(0, 0, 2.4)));
    CHECK_FALSE(inside(t, Vec3(0, 0, 0)));
    // oblique: a ray at height y = 0.3 along x crosses the tube where (|x| - 2)^2 = 0.25 - 0.09
    h = crossings_of(t, ray(Vec3(-5, 0.3, 0), Vec3(1, 0, 0)));
    REQUIRE(h.size() == 4);
    CHECK(h[0].t == Approx(5.0 - 2.4).epsilon(1e-12));
    CHECK(h[1].t == Approx(5.0 - 1.6).epsilon(1e-12));
    // translated far away and seen from far away: same relative accuracy
    Object far = object(Torus{2.0, 0.5, false}, Transform::translate(Vec3(1e5, 0, 0)));
    h = crossings_of(far, ray(Vec3(-1e5, 0.3, 0), Vec3(1, 0, 0)));
    REQUIRE(h.size() == 4);
    CHECK(h[0].t == Approx(2e5 - 2.4).epsilon(1e-13));
    CHECK(h[3].t == Approx(2e5 + 2.4).epsilon(1e-13));
}

TEST_CASE("disc with hole is a surface", "[geometry][shapes]") {
    const Object d = object(Disc{Vec3(0), Vec3(0, 1, 0), 2.0, 1.0});
    auto h = crossings_of(d, ray(Vec3(1.5, 5, 0), Vec3(0, -1, 0)));
    REQUIRE(h.size() == 1);
    CHECK(h[0].t == Approx(5.0));
    CHECK(h[0].surface_only);
    CHECK(h[0].entering);  // meets the side the normal points to
    check_vec(h[0].normal, Vec3(0, 1, 0));
    CHECK(crossings_of(d, ray(Vec3(0.5, 5, 0), Vec3(0, -1, 0))).empty());
    CHECK(crossings_of(d, ray(Vec3(2.5, 5, 0), Vec3(0, -1, 0))).empty());
    CHECK_FALSE(inside(d, Vec3(1.5, -0.1, 0)));
}

TEST_CASE("triangle and smooth triangle", "[geometry][shapes]") {
    Triangle tr{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}};
    auto h = crossings_of(object(tr), ray(Vec3(0.2, 0.2, -1), Vec3(0, 0, 1)));
    REQUIRE(h.size() == 1);
    CHECK(h[0].t == Approx(1.0));
    check_vec(h[0].normal, Vec3(0, 0, 1));
    CHECK_FALSE(h[0].entering);  // the ray meets the back (normal side is +z)
    CHECK(crossings_of(object(tr), ray(Vec3(0.6, 0.6, -1), Vec3(0, 0, 1))).empty());
    SmoothTriangle st;
    st.p[0] = Vec3(0, 0, 0);
    st.p[1] = Vec3(1, 0, 0);
    st.p[2] = Vec3(0, 1, 0);
    st.n[0] = Vec3(0, 0, 1);
    st.n[1] = Vec3(1, 0, 0);
    st.n[2] = Vec3(0, 1, 0);
    // at barycentrics (0.5, 0.25, 0.25): n = (0.25, 0.25, 0.5) normalised
    h = crossings_of(object(st), ray(Vec3(0.25, 0.25, -1), Vec3(0, 0, 1)));
    REQUIRE(h.size() == 1);
    check_vec(h[0].normal, glm::normalize(Vec3(0.25, 0.25, 0.5)));
    check_vec(h[0].geometric_normal, Vec3(0, 0, 1));
}

TEST_CASE("polygon: even-odd with a hole", "[geometry][shapes]") {
    Polygon p;
    for (auto [x, y] : {std::pair{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}, {1, 1}, {3, 1}, {3, 3}, {1, 3}, {1, 1}})
        p.points.push_back(Vec3(x, y, 0));
    CHECK(crossings_of(object(p), ray(Vec3(0.5, 0.5, -1), Vec3(0, 0, 1))).size() == 1);
    CHECK(crossings_of(object(p), ray(Vec3(2, 2, -1), Vec3(0, 0, 1))).empty());
    CHECK(crossings_of(object(p), ray(Vec3(3.5, 2, -1), Vec3(0, 0, 1))).size() == 1);
    CHECK(crossings_of(object(p), ray(Vec3(4.5, 2, -1), Vec3(0, 0, 1))).empty());
}

TEST_CASE("quadric: ellipsoid (bounded), infinite cylinder, hyperboloid", "[geometry][shapes]") {
    const Object ell = object(Quadric{Vec3(1, 4, 1), Vec3(0), Vec3(0), -1.0});  // x^2 + 4y^2 + z^2 < 1
    auto h = crossings_of(ell, ray(Vec3(0, -5, 0), Vec3(0, 1, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.5));
    CHECK(h[1].t == Approx(5.5));
    check_vec(h[0].normal, Vec3(0, -1, 0));
    CHECK(inside(ell, Vec3(0.9, 0, 0)));
    CHECK_FALSE(inside(ell, Vec3(0, 0.6, 0)));
    // shifted ellipsoid via linear terms: (x - 3)^2 + y^2 + z^2 < 1  ->  x^2 - 6x + 8 + ...
    const Object sh = object(Quadric{Vec3(1, 1, 1), Vec3(0), Vec3(-6, 0, 0), 8.0});
    h = crossings_of(sh, ray(Vec3(0, 0, 0), Vec3(1, 0, 0)), 1e-4);
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(2.0));
    CHECK(h[1].t == Approx(4.0));
    // shapes.inc Cylinder_X: y^2 + z^2 < 1
    const Object cyl = object(Quadric{Vec3(0, 1, 1), Vec3(0), Vec3(0), -1.0});
    CHECK(crossings_of(cyl, ray(Vec3(-5, 0.5, 0), Vec3(1, 0, 0))).empty());
    CHECK(inside(cyl, Vec3(100, 0.5, 0)));
    h = crossings_of(cyl, ray(Vec3(0, -5, 0), Vec3(0, 1, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.0));
    // hyperboloid x^2 - y^2 + z^2 < 1: along y at x = 2 the line is inside for |y| > sqrt 3
    const Object hyp = object(Quadric{Vec3(1, -1, 1), Vec3(0), Vec3(0), -1.0});
    h = crossings_of(hyp, ray(Vec3(2, -5, 0), Vec3(0, 1, 0)), 1e-4);
    REQUIRE(h.size() == 2);
    CHECK_FALSE(h[0].entering);
    CHECK(h[0].t == Approx(5.0 - std::sqrt(3.0)));
    CHECK(h[1].entering);
    CHECK(h[1].t == Approx(5.0 + std::sqrt(3.0)));
    h = crossings_of(hyp, ray(Vec3(-5, 2, 0), Vec3(1, 0, 0)));
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(5.0 - std::sqrt(5.0)));
}
