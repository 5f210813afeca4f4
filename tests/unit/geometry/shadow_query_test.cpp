// RenderScene::shadow_hits (opaque solids end the query, others are visited), the
// lone-mesh nearest-hit path and the CSG operand skips. Expected values from the scene
// layouts, worked out by hand.
#include <catch2/catch.hpp>

#include "tests/unit/geometry/scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {

std::shared_ptr<const Texture> texture_with(const std::vector<RGBFT>& layer_colours) {
    auto t = std::make_shared<Texture>();
    for (const RGBFT& c : layer_colours) {
        auto p = std::make_shared<Pigment>();
        p->color = c;
        t->layers.push_back(TextureLayer{p, std::make_shared<Finish>(), nullptr});
    }
    return t;
}

Object textured(Object o, std::shared_ptr<const Texture> t) {
    o.texture = std::move(t);
    return o;
}

// Two triangles in z = 1 and z = 2 covering the origin's x, y (a surface mesh).
Object two_layer_mesh() {
    auto m = std::make_shared<MeshData>();
    m->vertices = {Vec3(-1, -1, 2), Vec3(3, -1, 2), Vec3(-1, 3, 2), Vec3(-1, -1, 1), Vec3(3, -1, 1), Vec3(-1, 3, 1)};
    MeshData::Face f;
    f.v[0] = 0, f.v[1] = 1, f.v[2] = 2;
    m->faces.push_back(f);
    f.v[0] = 3, f.v[1] = 4, f.v[2] = 5;
    m->faces.push_back(f);
    return object(Mesh{m});
}

struct Visits {
    int count = 0;
    std::vector<double> t;
};

}  // namespace

TEST_CASE("opacity for shadows follows the filter and transmit of every layer", "[geometry][shadow]") {
    Scene sc;
    sc.objects.push_back(sphere(Vec3(0), 1));                                                   // default: black
    sc.objects.push_back(textured(sphere(Vec3(3, 0, 0), 1), texture_with({RGBFT(RGB(1), 0.5)})));  // filter
    sc.objects.push_back(textured(sphere(Vec3(6, 0, 0), 1), texture_with({RGBFT(RGB(1), 0, 0.3)})));  // transmit
    // a clear layer over an opaque one: the product over layers is black
    sc.objects.push_back(
        textured(sphere(Vec3(9, 0, 0), 1), texture_with({RGBFT(RGB(1), 0.0, 1.0), RGBFT(RGB(0.5))})));
    Object glass_inside = textured(sphere(Vec3(12, 0, 0), 1), texture_with({RGBFT(RGB(0.2))}));
    glass_inside.interior_texture = texture_with({RGBFT(RGB(1), 0.9)});
    sc.objects.push_back(glass_inside);
    sc.objects.push_back(textured(sphere(Vec3(15, 0, 0), 1), std::make_shared<Texture>()));  // no layer
    RenderScene rs(sc);
    CHECK(rs.opaque_for_shadows(0));
    CHECK_FALSE(rs.opaque_for_shadows(1));
    CHECK_FALSE(rs.opaque_for_shadows(2));
    CHECK(rs.opaque_for_shadows(3));
    CHECK_FALSE(rs.opaque_for_shadows(4));
    CHECK_FALSE(rs.opaque_for_shadows(5));
}

TEST_CASE("shadow_hits stops at an opaque solid and visits transparent ones", "[geometry][shadow]") {
    // along +x from the origin: a filtering sphere at x = 3 (crossings 2 and 4), an opaque
    // box spanning 6 <= x <= 7
    Scene sc;
    sc.objects.push_back(textured(sphere(Vec3(3, 0, 0), 1), texture_with({RGBFT(RGB(1), 0.5)})));
    sc.objects.push_back(box(Vec3(6, -1, -1), Vec3(7, 1, 1)));
    RenderScene rs(sc);
    const Ray r{Vec3(0), Vec3(1, 0, 0)};
    Visits v;
    auto visit = [&](const SurfaceHit& h) {
        ++v.count;
        v.t.push_back(h.t);
        return true;
    };
    int blocker = -1;
    CHECK_FALSE(rs.shadow_hits(r, 1e-3, 10.0, visit, &blocker));
    CHECK(blocker == 1);
    // the cached blocker is tested first: blocked again, and the sphere may or may not be seen
    CHECK_FALSE(rs.shadow_hits(r, 1e-3, 10.0, visit, &blocker));
    // short of the box: the two sphere crossings only
    v = Visits{};
    CHECK(rs.shadow_hits(r, 1e-3, 5.0, visit, &blocker));
    REQUIRE(v.count == 2);
    std::sort(v.t.begin(), v.t.end());
    CHECK(v.t[0] == Approx(2.0));
    CHECK(v.t[1] == Approx(4.0));
    // a stale cache entry naming a transparent solid is ignored
    blocker = 0;
    CHECK(rs.shadow_hits(r, 1e-3, 5.0, visit, &blocker));
    // visit returning false ends the query
    CHECK_FALSE(rs.shadow_hits(r, 1e-3, 5.0, [](const SurfaceHit&) { return false; }, nullptr));
    // the box is found without a cache too (its face x = 6 is at t = 6); a segment
    // ending before it is clear
    CHECK_FALSE(rs.shadow_hits(r, 1e-3, 6.5, visit, nullptr));
    CHECK(rs.shadow_hits(r, 1e-3, 5.999, visit, nullptr));
}

TEST_CASE("a lone surface mesh gives its nearest triangle, and blocks shadows", "[geometry][mesh][shadow]") {
    Scene sc;
    sc.objects.push_back(two_layer_mesh());
    RenderScene rs(sc);
    SurfaceHit h;
    REQUIRE(rs.closest_hit(Ray{Vec3(0, 0, -4), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(5.0));
    CHECK(h.point.z == Approx(1.0));
    REQUIRE(rs.closest_hit(Ray{Vec3(0, 0, 5), Vec3(0, 0, -1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(3.0));
    // from between the layers towards +z: the z = 2 triangle, 0.5 away
    REQUIRE(rs.closest_hit(Ray{Vec3(0, 0, 1.5), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(0.5));
    CHECK_FALSE(rs.closest_hit(Ray{Vec3(0, 0, -4), Vec3(0, 0, 1)}, 1e-4, 4.5, RayKind::Camera, h));
    CHECK_FALSE(rs.shadow_hits(Ray{Vec3(0, 0, -4), Vec3(0, 0, 1)}, 1e-3, 10.0, [](const SurfaceHit&) { return true; },
                               nullptr));
    CHECK(rs.shadow_hits(Ray{Vec3(0, 0, -4), Vec3(0, 0, 1)}, 1e-3, 4.9, [](const SurfaceHit&) { return true; },
                         nullptr));
}

TEST_CASE("CSG operands that the line meets away from the result", "[geometry][csg]") {
    // spheres of radius 1 at x = 0 and x = 5; a line along x meets both boxes, apart
    const Object a = sphere(Vec3(0), 1), b = sphere(Vec3(5, 0, 0), 1);
    const Ray r{Vec3(-3, 0, 0), Vec3(1, 0, 0)};
    Scene inter;
    inter.objects.push_back(csg(CsgOp::Intersection, {a, b}));
    SurfaceHit h;
    CHECK_FALSE(RenderScene(inter).closest_hit(r, 1e-4, 1e7, RayKind::Camera, h));
    // A - B is A: entered at x = -1, left at x = 1
    const auto xs = crossings_of(csg(CsgOp::Difference, {a, b}), r);
    REQUIRE(xs.size() == 2);
    CHECK(xs[0].t == Approx(2.0));
    CHECK(xs[0].entering);
    CHECK(xs[1].t == Approx(4.0));
    CHECK_FALSE(xs[1].entering);
    // B - A from x = 10 going -x: B alone, entered at x = 6 (t = 4), left at x = 4 (t = 6)
    const auto ys = crossings_of(csg(CsgOp::Difference, {b, a}), Ray{Vec3(10, 0, 0), Vec3(-1, 0, 0)});
    REQUIRE(ys.size() == 2);
    CHECK(ys[0].t == Approx(4.0));
    CHECK(ys[1].t == Approx(6.0));
}
