// Boxes with a zero extent, as POV-Ray 3.7 draws them: a box flat in one axis is a two-sided
// rectangle enclosing nothing (its one crossing is entry and exit at once); flat in two or
// three axes no ray meets it. In CSG it follows the rules of thin surfaces, which keep its
// crossings exactly where POV-Ray's inclusive Box::Inside keeps the flat box's hits.
#include <catch2/catch.hpp>

#include "scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {
// box { <-10,0,-10>, <10,8,-10> }: a wall in the plane z = -10
Object wall() { return box(Vec3(-10, 0, -10), Vec3(10, 8, -10)); }
}  // namespace

TEST_CASE("flat box: hit from both sides inside its rectangle, missed outside", "[geometry][flat_box]") {
    Scene sc;
    sc.objects.push_back(wall());
    RenderScene rs(sc);
    SurfaceHit h;
    // from the front (z > -10) and from behind
    REQUIRE(rs.closest_hit(Ray{Vec3(1, 4, 0), Vec3(0, 0, -1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(10.0));
    CHECK(std::abs(h.normal.z) == Approx(1.0));
    REQUIRE(rs.closest_hit(Ray{Vec3(1, 4, -30), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(20.0));
    // an oblique ray
    REQUIRE(rs.closest_hit(ray(Vec3(0, 4, 0), Vec3(0.3, 0.1, -1)), 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.point.z == Approx(-10.0));
    // outside the rectangle (y > 8), and parallel to it
    CHECK_FALSE(rs.closest_hit(Ray{Vec3(1, 9, 0), Vec3(0, 0, -1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK_FALSE(rs.closest_hit(Ray{Vec3(-20, 4, -5), Vec3(1, 0, 0)}, 1e-4, 1e7, RayKind::Camera, h));
    // it casts shadows (any-hit query)
    CHECK(crossings(rs, Ray{Vec3(1, 4, 0), Vec3(0, 0, -1)}, 1e-4, 20.0).size() == 1);
    // encloses nothing
    CHECK(rs.containing(Vec3(1, 4, -10)).empty());
    // the corner order of the written box does not matter
    Scene sc2;
    sc2.objects.push_back(box(Vec3(10, 8, -10), Vec3(-10, 0, -10)));
    RenderScene rs2(sc2);
    REQUIRE(rs2.closest_hit(Ray{Vec3(1, 4, 0), Vec3(0, 0, -1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(10.0));
}

TEST_CASE("flat box: flat in two axes is never hit", "[geometry][flat_box]") {
    const auto h = crossings_of(box(Vec3(0, 0, 0), Vec3(0, 1, 0)), ray(Vec3(-5, 0.5, -5), Vec3(1, 0, 1)));
    CHECK(h.empty());
}

TEST_CASE("flat box in CSG: union keeps it, merge and intersection by the other operand", "[geometry][flat_box][csg]") {
    // a flat square in z = 0 across a unit sphere
    const Object sq = box(Vec3(-2, -2, 0), Vec3(2, 2, 0));
    const Ray along_z{Vec3(0, 0, -5), Vec3(0, 0, 1)};  // through the sphere's centre
    const Ray off{Vec3(1.5, 0, -5), Vec3(0, 0, 1)};    // through the square, beside the sphere
    {                                                  // union: sphere 4, 6 and the square at 5
        const auto h = crossings_of(csg(CsgOp::Union, {sphere(Vec3(0), 1), sq}), along_z);
        REQUIRE(h.size() == 3);
        CHECK(h[1].t == Approx(5.0));
    }
    {  // merge: the square is dropped inside the sphere, kept outside it
        const Object m = csg(CsgOp::Merge, {sphere(Vec3(0), 1), sq});
        const auto h = crossings_of(m, along_z);
        REQUIRE(h.size() == 2);
        CHECK(h[0].t == Approx(4.0));
        CHECK(h[1].t == Approx(6.0));
        const auto g = crossings_of(m, off);
        REQUIRE(g.size() == 1);
        CHECK(g[0].t == Approx(5.0));
    }
    {  // intersection: only the part of the square inside the sphere
        const Object i = csg(CsgOp::Intersection, {sphere(Vec3(0), 1), sq});
        const auto h = crossings_of(i, along_z);
        REQUIRE(h.size() == 1);
        CHECK(h[0].t == Approx(5.0));
        CHECK(crossings_of(i, off).empty());
    }
    {  // difference: the square minus the sphere is the square with a round hole
        const Object d = csg(CsgOp::Difference, {sq, sphere(Vec3(0), 1)});
        CHECK(crossings_of(d, along_z).empty());
        const auto g = crossings_of(d, off);
        REQUIRE(g.size() == 1);
        CHECK(g[0].t == Approx(5.0));
    }
    {  // the sphere minus the square: nothing is removed, the square shows inside the sphere
        // (POV-Ray keeps the inverted flat box's hits that lie inside the sphere)
        const Object d = csg(CsgOp::Difference, {sphere(Vec3(0), 1), sq});
        const auto h = crossings_of(d, along_z);
        REQUIRE(h.size() == 3);
        CHECK(h[0].t == Approx(4.0));
        CHECK(h[1].t == Approx(5.0));
        CHECK(h[2].t == Approx(6.0));
        CHECK(crossings_of(d, off).empty());
    }
}
