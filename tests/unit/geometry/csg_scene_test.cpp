// CSG through RenderScene: operators, inverse, clipped_by, bounded_by, nested glass,
// transforms, push-down, ray kinds.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {
void check_vec(const Vec3& a, const Vec3& b, double eps = 1e-9) {
    CHECK(a.x == Approx(b.x).margin(eps));
    CHECK(a.y == Approx(b.y).margin(eps));
    CHECK(a.z == Approx(b.z).margin(eps));
}
const Ray kAlongX = Ray{Vec3(-5, 0, 0), Vec3(1, 0, 0)};
}  // namespace

TEST_CASE("merge removes internal surfaces and reports the merge as the solid", "[geometry][csg]") {
    Scene sc;
    sc.objects.push_back(csg(CsgOp::Merge, {sphere(Vec3(-0.5, 0, 0), 1), sphere(Vec3(0.5, 0, 0), 1)}));
    RenderScene rs(sc);
    CHECK(rs.solid_count() == 1);
    const auto h = crossings(rs, kAlongX);
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(3.5));
    CHECK(h[1].t == Approx(6.5));
    CHECK(h[0].solid_id == h[1].solid_id);
}

TEST_CASE("top-level union is split into solids and keeps internal surfaces", "[geometry][csg]") {
    Scene sc;
    sc.objects.push_back(csg(CsgOp::Union, {sphere(Vec3(-0.5, 0, 0), 1), sphere(Vec3(0.5, 0, 0), 1)}));
    RenderScene rs(sc);
    CHECK(rs.solid_count() == 2);
    const auto h = crossings(rs, kAlongX);
    REQUIRE(h.size() == 4);
    CHECK(h[0].t == Approx(3.5));
    CHECK(h[1].t == Approx(4.5));
    CHECK(h[1].solid_id != h[0].solid_id);
    CHECK(h[2].t == Approx(5.5));
    CHECK_FALSE(h[2].entering);
}

TEST_CASE("union of touching boxes inside a merge has no internal face", "[geometry][csg]") {
    Scene sc;
    sc.objects.push_back(csg(CsgOp::Merge, {box(Vec3(-1), Vec3(0, 1, 1)), box(Vec3(0, -1, -1), Vec3(1))}));
    RenderScene rs(sc);
    const auto h = crossings(rs, kAlongX);
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == 4.0);
    CHECK(h[1].t == 6.0);
}

TEST_CASE("intersection: lens of two spheres", "[geometry][csg]") {
    Scene sc;
    sc.objects.push_back(csg(CsgOp::Intersection, {sphere(Vec3(-0.5, 0, 0), 1), sphere(Vec3(0.5, 0, 0), 1)}));
    RenderScene rs(sc);
    const auto h = crossings(rs, kAlongX);
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(4.5));  // surface of the right sphere
    check_vec(h[0].normal, Vec3(-1, 0, 0));
    CHECK(h[1].t == Approx(5.5));
    CHECK(rs.containing(Vec3(0)).size() == 1);
    CHECK(rs.containing(Vec3(0.9, 0, 0)).empty());
}

TEST_CASE("difference: box minus sphere, subtracted normals point out of the result", "[geometry][csg]") {
    Scene sc;
    sc.objects.push_back(csg(CsgOp::Difference, {box(Vec3(-1), Vec3(1)), sphere(Vec3(0), 0.5)}));
    RenderScene rs(sc);
    const auto h = crossings(rs, kAlongX);
    REQUIRE(h.size() == 4);
    CHECK(h[0].t == 4.0);
    CHECK(h[0].entering);
    CHECK(h[1].t == Approx(4.5));
    CHECK_FALSE(h[1].entering);
    check_vec(h[1].normal, Vec3(1, 0, 0));  // into the hole, i.e. out of the result
    CHECK(h[2].t == Approx(5.5));
    CHECK(h[2].entering);
    check_vec(h[2].normal, Vec3(-1, 0, 0));
    CHECK(h[3].t == 6.0);
    CHECK(rs.containing(Vec3(0)).empty());
    CHECK(rs.containing(Vec3(0.75, 0, 0)).size() == 1);
    // a ray missing the first operand: nothing (early out), even through the subtracted sphere
    CHECK(crossings(rs, Ray{Vec3(-5, 3, 0), Vec3(1, 0, 0)}).empty());
}

TEST_CASE("difference with a coincident face removes the face", "[geometry][csg]") {
    Scene sc;
    // box [-1,1]^3 minus box [0,1]x[-1,1]^2 sharing the x = 1 face: the result is [-1,0]
    sc.objects.push_back(csg(CsgOp::Difference, {box(Vec3(-1), Vec3(1)), box(Vec3(0, -1, -1), Vec3(1))}));
    RenderScene rs(sc);
    const auto h = crossings(rs, Ray{Vec3(-5, 0.5, 0.5), Vec3(1, 0, 0)});
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == 4.0);
    CHECK(h[1].t == 5.0);
    check_vec(h[1].normal, Vec3(1, 0, 0));
}

TEST_CASE("inverse sphere: the outside is the solid", "[geometry][csg]") {
    Scene sc;
    Object o = sphere(Vec3(0), 1);
    o.inverse = true;
    sc.objects.push_back(o);
    RenderScene rs(sc);
    SurfaceHit h;
    REQUIRE(rs.closest_hit(kAlongX, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(4.0));
    CHECK_FALSE(h.entering);              // the camera is inside the inverse
    check_vec(h.normal, Vec3(1, 0, 0));   // points out of the inverse = into the sphere
    CHECK(rs.containing(Vec3(-5, 0, 0)).size() == 1);
    CHECK(rs.containing(Vec3(0)).empty());
}

TEST_CASE("inverse of a CSG and intersection with an inverse plane", "[geometry][csg]") {
    Scene sc;
    Object plane = object(Plane{Vec3(1, 0, 0), 0.0});  // x < 0
    plane.inverse = true;                              // x > 0
    sc.objects.push_back(csg(CsgOp::Intersection, {sphere(Vec3(0), 1), plane}));
    RenderScene rs(sc);
    const auto h = crossings(rs, kAlongX);
    REQUIRE(h.size() == 2);
    CHECK(h[0].t == Approx(5.0));
    check_vec(h[0].normal, Vec3(-1, 0, 0));  // the flipped plane normal
    CHECK(h[1].t == Approx(6.0));
}

TEST_CASE("clipped_by leaves the object open", "[geometry][csg]") {
    Scene sc;
    Object s = sphere(Vec3(0), 1);
    s.clipped_by.push_back(object(Plane{Vec3(0, 1, 0), 0.0}));  // keep y < 0
    sc.objects.push_back(s);
    RenderScene rs(sc);
    const auto h = crossings(rs, Ray{Vec3(0, 5, 0), Vec3(0, -1, 0)});
    REQUIRE(h.size() == 1);  // the top half and the cut are gone
    CHECK(h[0].t == Approx(6.0));
    CHECK_FALSE(h[0].entering);
    CHECK(rs.containing(Vec3(0, -0.5, 0)).size() == 1);
    CHECK(rs.containing(Vec3(0, 0.5, 0)).empty());
}

TEST_CASE("clipped top-level union: every child clipped", "[geometry][csg]") {
    Scene sc;
    Object u = csg(CsgOp::Union, {sphere(Vec3(-2, 0, 0), 1), sphere(Vec3(2, 0, 0), 1)});
    u.clipped_by.push_back(object(Plane{Vec3(1, 0, 0), 2.0}));  // x < 2
    sc.objects.push_back(u);
    RenderScene rs(sc);
    const auto h = crossings(rs, Ray{Vec3(-5, 0, 0), Vec3(1, 0, 0)});
    REQUIRE(h.size() == 3);
    CHECK(h[0].t == Approx(2.0));
    CHECK(h[1].t == Approx(4.0));
    CHECK(h[2].t == Approx(6.0));
}

TEST_CASE("bounded_by: the object is skipped when the ray misses the bound", "[geometry][csg]") {
    Scene sc;
    Object s = sphere(Vec3(0), 1);
    s.bounded_by.push_back(box(Vec3(-1, -1, -1), Vec3(1, 0.5, 1)));
    sc.objects.push_back(s);
    RenderScene rs(sc);
    CHECK(crossings(rs, kAlongX).size() == 2);
    CHECK(crossings(rs, Ray{Vec3(-5, 0.8, 0), Vec3(1, 0, 0)}).empty());
}

TEST_CASE("nested glass spheres: entering flags and containing", "[geometry][csg]") {
    Scene sc;
    sc.objects.push_back(sphere(Vec3(0), 2));
    sc.objects.push_back(sphere(Vec3(0), 1));
    RenderScene rs(sc);
    auto in = rs.containing(Vec3(0));
    REQUIRE(in.size() == 2);
    SurfaceHit h;
    // camera at the centre: exits the small sphere, then the big one
    REQUIRE(rs.closest_hit(Ray{Vec3(0), Vec3(1, 0, 0)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(1.0));
    CHECK_FALSE(h.entering);
    CHECK(h.solid_id == 1);
    REQUIRE(rs.closest_hit(Ray{h.point, Vec3(1, 0, 0)}, 1e-4, 1e7, RayKind::Refracted, h));
    CHECK(h.t == Approx(1.0));
    CHECK_FALSE(h.entering);
    CHECK(h.solid_id == 0);
    // from outside: enter big, enter small, exit small, exit big
    const auto x = crossings(rs, kAlongX);
    REQUIRE(x.size() == 4);
    CHECK((x[0].entering && x[1].entering && !x[2].entering && !x[3].entering));
    CHECK((x[0].solid_id == 0 && x[1].solid_id == 1 && x[2].solid_id == 1 && x[3].solid_id == 0));
}

TEST_CASE("transforms: non-uniform scale, rotation, nested CSG transforms", "[geometry][transform]") {
    Scene sc;
    // unit sphere scaled <2,1,1> then moved to z = 10
    sc.objects.push_back(
        object(Sphere{Vec3(0), 1.0}, Transform::scale(Vec3(2, 1, 1)).then(Transform::translate(Vec3(0, 0, 10)))));
    RenderScene rs(sc);
    SurfaceHit h;
    REQUIRE(rs.closest_hit(Ray{Vec3(0), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(9.0));
    REQUIRE(rs.closest_hit(Ray{Vec3(-5, 0, 10), Vec3(1, 0, 0)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(3.0));
    // ellipsoid x^2/4 + y^2 = 1 at x = sqrt 2: y = sqrt 0.5, normal ~ (x/4, y, 0)
    const double x = std::sqrt(2.0), y = std::sqrt(0.5);
    REQUIRE(rs.closest_hit(Ray{Vec3(x, 5, 10), Vec3(0, -1, 0)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(5.0 - y));
    check_vec(h.normal, glm::normalize(Vec3(x / 4.0, y, 0.0)));

    // a box rotated 45 degrees about y, inside a merge translated by x = 3
    Scene s2;
    Object b = box(Vec3(-1), Vec3(1));
    b.transform = Transform::rotate(Vec3(0, 45, 0));
    Object m = csg(CsgOp::Merge, {b});
    m.transform = Transform::translate(Vec3(3, 0, 0));
    s2.objects.push_back(m);
    RenderScene r2(s2);
    REQUIRE(r2.closest_hit(Ray{Vec3(-5, 0, 0), Vec3(1, 0, 0)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(8.0 - std::sqrt(2.0)));
    check_vec(h.normal, glm::normalize(Vec3(-1, 0, 1)), 1e-9);  // one of the two edge faces
    CHECK(std::abs(h.normal.x) == Approx(std::sqrt(0.5)));
}

TEST_CASE("push-down of texture, interior and flags, default texture", "[geometry][pushdown]") {
    auto tex_u = std::make_shared<Texture>();
    auto tex_c = std::make_shared<Texture>();
    auto interior = std::make_shared<Interior>();
    interior->ior = 1.5;
    Object a = sphere(Vec3(-2, 0, 0), 1);
    Object c = sphere(Vec3(2, 0, 0), 1);
    c.texture = tex_c;
    Object u = csg(CsgOp::Union, {a, c});
    u.texture = tex_u;
    u.interior = interior;
    u.flags.no_shadow = true;
    Scene sc;
    sc.objects.push_back(u);
    sc.objects.push_back(sphere(Vec3(0, 5, 0), 1));  // no texture anywhere
    RenderScene rs(sc);
    SurfaceHit h;
    REQUIRE(rs.closest_hit(Ray{Vec3(-5, 0, 0), Vec3(1, 0, 0)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.info->texture == tex_u.get());
    CHECK(h.info->interior == interior.get());
    CHECK(h.info->flags.no_shadow);
    REQUIRE(rs.closest_hit(Ray{Vec3(5, 0, 0), Vec3(-1, 0, 0)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.info->texture == tex_c.get());
    CHECK(h.info->interior == interior.get());
    // no_shadow on the union: shadow rays see neither child
    CHECK(crossings(rs, Ray{Vec3(-5, 0, 0), Vec3(1, 0, 0)}).empty());
    REQUIRE(rs.closest_hit(Ray{Vec3(0, 0, 0), Vec3(0, 1, 0)}, 1e-4, 1e7, RayKind::Camera, h));
    REQUIRE(h.info->texture);
    REQUIRE(h.info->texture->layers.size() == 1);
    CHECK(h.info->texture->layers[0].pigment->color.rgb == RGB(0.0));
    CHECK(h.info->interior->ior == 1.0);
}

TEST_CASE("ray kinds: no_image, no_reflection, shadow visits stop", "[geometry][flags]") {
    Scene sc;
    Object a = sphere(Vec3(0, 0, 5), 1);
    a.flags.no_image = true;
    Object b = sphere(Vec3(0, 0, 10), 1);
    b.flags.no_reflection = true;
    sc.objects.push_back(a);
    sc.objects.push_back(b);
    RenderScene rs(sc);
    const Ray r{Vec3(0), Vec3(0, 0, 1)};
    SurfaceHit h;
    REQUIRE(rs.closest_hit(r, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(9.0));
    REQUIRE(rs.closest_hit(r, 1e-4, 1e7, RayKind::Reflected, h));
    CHECK(h.t == Approx(4.0));
    REQUIRE(rs.closest_hit(Ray{Vec3(0, 0, 7), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK_FALSE(rs.closest_hit(Ray{Vec3(0, 0, 7), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Reflected, h));
    int seen = 0;
    CHECK(rs.for_each_shadow_hit(r, 1e-3, 100.0, [&](const SurfaceHit&) { return ++seen, true; }));
    CHECK(seen == 4);
    seen = 0;
    CHECK_FALSE(rs.for_each_shadow_hit(r, 1e-3, 100.0, [&](const SurfaceHit&) { return ++seen, false; }));
    CHECK(seen == 1);
    // tmax limits: only the first sphere's two crossings before t = 8
    CHECK(crossings(rs, r, 1e-3, 8.0).size() == 2);
}

TEST_CASE("flush CSG faces through rounding transforms: no skins, no cracks", "[geometry][csg]") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Transform spin = Transform::axis_rotate(Vec3(0.3, 1.0, 0.2), 33.0).then(Transform::translate(Vec3(0.1, 0.7, 3.3)));
    // a box [-1,1]^3 drilled along y by a cylinder whose caps lie exactly on the box faces,
    // the cylinder written with its own (different) transform chain
    Object drill = object(Cylinder{Vec3(0, -0.5, 0), Vec3(0, 0.5, 0), 0.5, false});
    drill.transform = Transform::scale(Vec3(1, 2, 1));
    Object d = csg(CsgOp::Difference, {box(Vec3(-1), Vec3(1)), drill});
    d.transform = spin;
    // two boxes touching at x = 0.3 merged, each moved by a different route
    Object left = box(Vec3(-1), Vec3(0.3 / 0.7, 1, 1));
    left.transform = Transform::scale(Vec3(0.7, 1, 1));
    Object right = box(Vec3(0, -1, -1), Vec3(0.7, 1, 1));
    right.transform = Transform::translate(Vec3(0.3, 0, 0));
    Object m = csg(CsgOp::Merge, {left, right});
    m.transform = spin;
    Scene s1, s2;
    s1.objects.push_back(d);
    s2.objects.push_back(m);
    RenderScene rd(s1), rm(s2);
    int skins = 0, cracks = 0;
    for (int k = 0; k < 500; ++k) {
        // down the hole, in object space, at radius < 0.45
        const Vec3 p(0.45 * u(rng) / std::sqrt(2.0), 0.0, 0.45 * u(rng) / std::sqrt(2.0));
        const Vec3 o = spin.point(p + Vec3(0, 5, 0)), dir = glm::normalize(spin.vector(Vec3(0, -1, 0)));
        if (!crossings(rd, Ray{o, dir}).empty()) ++skins;
        // along x through the shared face of the merged boxes: exactly 2 crossings
        const Vec3 q(0.0, 0.9 * u(rng), 0.9 * u(rng));
        const Vec3 o2 = spin.point(q + Vec3(-5, 0, 0)), dir2 = glm::normalize(spin.vector(Vec3(1, 0, 0)));
        if (crossings(rm, Ray{o2, dir2}).size() != 2) ++cracks;
    }
    CHECK(skins == 0);
    CHECK(cracks == 0);
}
