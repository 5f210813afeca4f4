// Vertex colours (mesh2 faces with three texture indices): POV-Ray 3.7 shades the hit with
// each corner's texture and blends the results with the barycentric weights. Expected values
// by hand; the finish case was checked against POV-Ray 3.7 (a white face whose corners differ
// only in ambient 1 / 0 / 0 is as bright as corner A's weight).
#include <catch2/catch.hpp>

#include "tests/unit/render/scene_helpers.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

using namespace pov;
using namespace pov::trace;
using namespace render_test;

namespace {

// A one-pixel render along +z through the origin at a triangle in z = 0 with corners A, B, C
// and one texture per corner.
RGB centre_pixel(Vec3 a, Vec3 b, Vec3 c, std::shared_ptr<Texture> ta, std::shared_ptr<Texture> tb,
                 std::shared_ptr<Texture> tc) {
    auto m = std::make_shared<MeshData>();
    m->vertices = {a, b, c};
    m->textures = {ta, tb, tc};
    MeshData::Face f;
    f.v[0] = 0, f.v[1] = 1, f.v[2] = 2;
    f.tex[0] = 0, f.tex[1] = 1, f.tex[2] = 2;
    m->faces.push_back(f);
    Scene s;
    s.camera = camera_z({0, 0, -5});
    s.background = RGBFT(RGB(0.0));
    Object o;
    o.geometry = Mesh{m};
    s.objects.push_back(o);
    RenderScene rs(s);
    RenderSettings st;
    st.width = st.height = 1;
    st.progress = false;
    return render(rs, st).image.color[0];
}

}  // namespace

TEST_CASE("vertex colours: red/green/blue corners give a third each at the centroid") {
    const RGB p = centre_pixel({-1, -1, 0}, {2, -1, 0}, {-1, 2, 0},  // centroid at the origin
                               texture(RGBFT(RGB(1, 0, 0)), ambient_only()),
                               texture(RGBFT(RGB(0, 1, 0)), ambient_only()),
                               texture(RGBFT(RGB(0, 0, 1)), ambient_only()));
    CHECK(p.r == Approx(1.0 / 3.0));
    CHECK(p.g == Approx(1.0 / 3.0));
    CHECK(p.b == Approx(1.0 / 3.0));
}

TEST_CASE("vertex colours: off-centre weights 1/2, 1/4, 1/4") {
    const RGB p = centre_pixel({-1, -1, 0}, {3, -1, 0}, {-1, 3, 0},  // origin = A/2 + B/4 + C/4
                               texture(RGBFT(RGB(1, 0, 0)), ambient_only()),
                               texture(RGBFT(RGB(0, 1, 0)), ambient_only()),
                               texture(RGBFT(RGB(0, 0, 1)), ambient_only()));
    CHECK(p.r == Approx(0.5));
    CHECK(p.g == Approx(0.25));
    CHECK(p.b == Approx(0.25));
}

TEST_CASE("vertex colours: whole textures blend, finishes included") {
    const RGB p = centre_pixel({-1, -1, 0}, {3, -1, 0}, {-1, 3, 0},
                               texture(RGBFT(RGB(1.0)), ambient_only(1.0)),
                               texture(RGBFT(RGB(1.0)), ambient_only(0.0)),
                               texture(RGBFT(RGB(1.0)), ambient_only(0.0)));
    CHECK(p.r == Approx(0.5));
    CHECK(p.g == Approx(0.5));
}
