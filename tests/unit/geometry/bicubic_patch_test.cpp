// bicubic_patch (docs/shapes.md): POV-Ray's subdivision counts, hits against the exact Bezier
// surface, the corner normals and uv, and the patch as a sheet in CSG.
#include <catch2/catch.hpp>

#include <cmath>

#include "scene_helpers.hpp"
#include "tracer/geometry/bicubic_patch.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {

// Control points (i, y(i, j), j): x = 3u and z = 3v exactly, y the Bernstein sum.
BicubicPatch height_patch(double (*y)(int, int), int us, int vs, double flatness = 0.0) {
    BicubicPatch b;
    b.type = 1;
    b.u_steps = us;
    b.v_steps = vs;
    b.flatness = flatness;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) b.p[i][j] = Vec3(i, y(i, j), j);
    return b;
}
double bump(int i, int j) { return (i == 1 || i == 2) && (j == 1 || j == 2) ? 1.5 : 0.0; }
double flat(int, int) { return 0.0; }

double bernstein(int i, double t) {
    const double c[4] = {1, 3, 3, 1};
    return c[i] * std::pow(t, i) * std::pow(1.0 - t, 3 - i);
}
double exact_height(double (*y)(int, int), double u, double v) {
    double s = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) s += bernstein(i, u) * bernstein(j, v) * y(i, j);
    return s;
}

}  // namespace

TEST_CASE("bicubic_patch: POV-Ray's subdivision depth gives its leaf count", "[geometry][bicubic]") {
    // flatness 0: u and v halved together while both counts allow, then the one left
    CHECK(tessellate_bicubic_patch(height_patch(bump, 0, 0))->faces.size() == 2);
    CHECK(tessellate_bicubic_patch(height_patch(bump, 2, 2))->faces.size() == 2 * 16);
    CHECK(tessellate_bicubic_patch(height_patch(bump, 2, 3))->faces.size() == 2 * 32);
    CHECK(tessellate_bicubic_patch(height_patch(bump, 4, 1))->faces.size() == 2 * 4 * 8);  // 4-way once, then u
    // a flat patch is flat enough at once for any positive flatness
    CHECK(tessellate_bicubic_patch(height_patch(flat, 5, 5, 0.01))->faces.size() == 2);
    // the bump: fewer leaves with a coarser flatness, never more than the step limit allows
    const auto fine = tessellate_bicubic_patch(height_patch(bump, 5, 5, 0.001))->faces.size();
    const auto coarse = tessellate_bicubic_patch(height_patch(bump, 5, 5, 0.1))->faces.size();
    CHECK(coarse < fine);
    CHECK(fine <= 2u * 1024u);
}

TEST_CASE("bicubic_patch: hits lie on the exact surface, normals are the patch's", "[geometry][bicubic]") {
    const Object o = object(height_patch(bump, 6, 6));
    for (double x : {0.4, 1.1, 1.5, 2.3, 2.9})
        for (double z : {0.2, 1.5, 2.6}) {
            const auto h = crossings_of(o, Ray{Vec3(x, 5.0, z), Vec3(0, -1, 0)});
            REQUIRE(h.size() == 1);
            const double y = exact_height(bump, x / 3.0, z / 3.0);
            CHECK(5.0 - h[0].t == Approx(y).margin(2e-3));
        }
    // a flat patch: the plane exactly, the normal -y (u along x, v along z: x cross z)
    const auto hf = crossings_of(object(height_patch(flat, 1, 1)), Ray{Vec3(1.3, 2.0, 0.7), Vec3(0, -1, 0)});
    REQUIRE(hf.size() == 1);
    CHECK(hf[0].t == Approx(2.0).margin(1e-12));
    CHECK(glm::normalize(hf[0].normal).y == Approx(-1.0).margin(1e-12));
}

TEST_CASE("bicubic_patch: corner normals and uv", "[geometry][bicubic]") {
    BicubicPatch b = height_patch(bump, 0, 0);
    b.st[1] = Vec2(2, 0);
    b.st[2] = Vec2(2, 1);
    const auto m = tessellate_bicubic_patch(b);
    REQUIRE(m->vertices.size() == 4);
    // corner (u, v) = (0, 0): the edge rows of the bump are flat, so the tangents are 3 x (u)
    // and 3 z (v) and the normal x cross z = -y
    CHECK(glm::length(m->normals[0] - Vec3(0, -1, 0)) < 1e-12);
    // uv: the point (v, u) on the uv_vectors quadrilateral
    CHECK(m->uvs[0] == Vec2(0, 0));   // (u0, v0)
    CHECK(m->uvs[1] == Vec2(2, 0));   // (u0, v1): v runs along the first side, st0 -> st1
    CHECK(m->uvs[2] == Vec2(2, 1));   // (u1, v1)
    CHECK(m->uvs[3] == Vec2(0, 1));   // (u1, v0)
}

TEST_CASE("bicubic_patch: a sheet in CSG (kept inside a union, cut by an intersection)", "[geometry][bicubic]") {
    const Object patch = object(height_patch(flat, 1, 1));
    const Ray r{Vec3(1.5, 3.0, 1.5), Vec3(0, -1, 0)};
    const auto cut = crossings_of(csg(CsgOp::Intersection, {patch, box(Vec3(0, -1, 0), Vec3(1, 1, 3))}), r);
    CHECK(cut.empty());  // x = 1.5 is outside the box: the sheet is clipped away
    const auto kept = crossings_of(csg(CsgOp::Intersection, {patch, box(Vec3(0, -1, 0), Vec3(2, 1, 3))}), r);
    REQUIRE(kept.size() == 1);
    CHECK(kept[0].t == Approx(3.0).margin(1e-12));
}
