// Vertex-coloured mesh faces (three texture indices): the hit reports the three corner
// surfaces and barycentric weights worked out by hand.
#include <catch2/catch.hpp>

#include "tests/unit/geometry/scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {
// Corners A(-1,-1) B(3,-1) C(-1,3) in z = 0: the origin is 0.5 A + 0.25 B + 0.25 C.
Object corner_mesh(int ta, int tb, int tc) {
    auto m = std::make_shared<MeshData>();
    m->vertices = {Vec3(-1, -1, 0), Vec3(3, -1, 0), Vec3(-1, 3, 0)};
    for (int i = 0; i < 3; ++i) m->textures.push_back(std::make_shared<Texture>());
    MeshData::Face f;
    f.v[0] = 0, f.v[1] = 1, f.v[2] = 2;
    f.tex[0] = ta, f.tex[1] = tb, f.tex[2] = tc;
    m->faces.push_back(f);
    return object(Mesh{m});
}
}  // namespace

TEST_CASE("mesh face with three textures reports corner surfaces and weights", "[geometry][mesh]") {
    Scene sc;
    sc.objects.push_back(corner_mesh(0, 1, 2));
    RenderScene rs(sc);
    SurfaceHit h;
    REQUIRE(rs.closest_hit(Ray{Vec3(0, 0, -4), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Camera, h));
    REQUIRE(h.corner_count == 3);
    CHECK(h.corner_weight[0] == Approx(0.5));
    CHECK(h.corner_weight[1] == Approx(0.25));
    CHECK(h.corner_weight[2] == Approx(0.25));
    CHECK(h.corner_info[0] == h.info);
    CHECK(h.corner_info[0] != h.corner_info[1]);
    CHECK(h.corner_info[1] != h.corner_info[2]);
    // At corner B the weights are (0, 1, 0).
    REQUIRE(rs.closest_hit(Ray{Vec3(2.999, -0.9995, -4), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.corner_weight[1] == Approx(1.0).margin(1e-3));
}

TEST_CASE("mesh face with one texture index has no corner blend", "[geometry][mesh]") {
    Scene sc;
    sc.objects.push_back(corner_mesh(1, 1, 1));
    RenderScene rs(sc);
    SurfaceHit h;
    REQUIRE(rs.closest_hit(Ray{Vec3(0, 0, -4), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.corner_count == 0);
}
