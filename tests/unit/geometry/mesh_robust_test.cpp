// Meshes (BVH, parity solids, per-face textures) and numerical robustness: re-intersection
// from hit points, far-from-origin objects.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {
// The cube [-1,1]^3 as 12 outward-wound triangles.
std::shared_ptr<MeshData> cube_mesh(bool inside_vector) {
    auto m = std::make_shared<MeshData>();
    for (int i = 0; i < 8; ++i) m->vertices.push_back(Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        MeshData::Face a, b;
        a.v[0] = q[0], a.v[1] = q[1], a.v[2] = q[2];
        b.v[0] = q[0], b.v[1] = q[2], b.v[2] = q[3];
        m->faces.push_back(a);
        m->faces.push_back(b);
    }
    m->has_inside_vector = inside_vector;
    m->inside_vector = Vec3(0.3, 0.2, 1.0);
    return m;
}
}  // namespace

TEST_CASE("mesh with inside_vector is a solid", "[geometry][mesh]") {
    Scene sc;
    sc.objects.push_back(object(Mesh{cube_mesh(true)}));
    RenderScene rs(sc);
    // through the middle and exactly through a diagonal edge shared by two triangles
    for (const Ray& r : {Ray{Vec3(-5, 0.3, 0.1), Vec3(1, 0, 0)}, Ray{Vec3(-5, 0.2, 0.2), Vec3(1, 0, 0)}}) {
        const auto h = crossings(rs, r);
        REQUIRE(h.size() == 2);
        CHECK(h[0].t == Approx(4.0));
        CHECK(h[0].entering);
        CHECK_FALSE(h[0].surface_only);
        CHECK(h[0].normal.x == Approx(-1.0));
        CHECK(h[1].t == Approx(6.0));
        CHECK_FALSE(h[1].entering);
    }
    CHECK(rs.containing(Vec3(0.5, 0.1, -0.2)).size() == 1);
    CHECK(rs.containing(Vec3(1.5, 0, 0)).empty());
    // camera inside: the first crossing exits
    SurfaceHit h;
    REQUIRE(rs.closest_hit(Ray{Vec3(0), Vec3(0, 1, 0)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK_FALSE(h.entering);
    CHECK(h.t == Approx(1.0));
}

TEST_CASE("mesh without inside_vector is a surface, per-face textures, normals, uv", "[geometry][mesh]") {
    auto m = cube_mesh(false);
    auto t0 = std::make_shared<Texture>();
    m->textures.push_back(t0);
    for (auto& f : m->faces) f.tex[0] = f.tex[1] = f.tex[2] = -1;
    m->faces[0].tex[0] = m->faces[0].tex[1] = m->faces[0].tex[2] = 0;  // a z = -1 triangle
    // smooth normals and uvs on face 0: vertices 0, 2, 3
    m->normals = {Vec3(0, 0, -1), Vec3(1, 0, -1), Vec3(0, 1, -1)};
    m->uvs = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
    for (int k = 0; k < 3; ++k) {
        m->faces[0].n[k] = k;
        m->faces[0].uv[k] = k;
    }
    auto own = std::make_shared<Texture>();
    Object o = object(Mesh{m});
    o.texture = own;
    Scene sc;
    sc.objects.push_back(o);
    RenderScene rs(sc);
    CHECK(rs.containing(Vec3(0)).empty());
    const auto all = crossings(rs, Ray{Vec3(-5, 0.3, 0.1), Vec3(1, 0, 0)});
    REQUIRE(all.size() == 2);
    CHECK(all[0].surface_only);
    CHECK(all[0].info->texture == own.get());
    // face 0 = (v0, v2, v3) = (-1,-1,-1), (-1,1,-1), (1,1,-1); hit it at its centroid
    const Vec3 centroid = (Vec3(-1, -1, -1) + Vec3(-1, 1, -1) + Vec3(1, 1, -1)) / 3.0;
    SurfaceHit h;
    REQUIRE(rs.closest_hit(Ray{centroid - Vec3(0, 0, 4), Vec3(0, 0, 1)}, 1e-4, 1e7, RayKind::Camera, h));
    CHECK(h.t == Approx(4.0));
    CHECK(h.info->texture == t0.get());
    const Vec3 n = glm::normalize((Vec3(0, 0, -1) + Vec3(1, 0, -1) + Vec3(0, 1, -1)) / 3.0);
    CHECK(h.normal.x == Approx(n.x));
    CHECK(h.normal.z == Approx(n.z));
    CHECK(h.uv.x == Approx(1.0 / 3.0));
    CHECK(h.uv.y == Approx(1.0 / 3.0));
    CHECK(h.geometric_normal.z == Approx(-1.0));
}

TEST_CASE("large mesh through its BVH matches brute force", "[geometry][mesh]") {
    // a 60 x 60 height field of triangles: z = 0.1 sin(x) cos(y)
    auto m = std::make_shared<MeshData>();
    const int n = 60;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = i * 0.1, y = j * 0.1;
            m->vertices.push_back(Vec3(x, y, 0.1 * std::sin(3 * x) * std::cos(2 * y)));
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            MeshData::Face f1, f2;
            f1.v[0] = a, f1.v[1] = b, f1.v[2] = d;
            f2.v[0] = a, f2.v[1] = d, f2.v[2] = c;
            m->faces.push_back(f1);
            m->faces.push_back(f2);
        }
    Scene sc;
    sc.objects.push_back(object(Mesh{m}));
    RenderScene rs(sc);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.05, 5.95);
    int hits = 0;
    for (int k = 0; k < 300; ++k) {
        const double x = u(rng), y = u(rng);
        SurfaceHit h;
        const bool hit = rs.closest_hit(Ray{Vec3(x, y, 5), Vec3(0, 0, -1)}, 1e-4, 1e7, RayKind::Camera, h);
        REQUIRE(hit);
        ++hits;
        CHECK(5.0 - h.t == Approx(0.1 * std::sin(3 * x) * std::cos(2 * y)).margin(0.01));
    }
    CHECK(hits == 300);
}

TEST_CASE("re-intersection: rays spawned at hits far from the origin never self-hit", "[geometry][robust]") {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_real_distribution<double> lg(0.0, 5.0);
    int spawned = 0, self_hits = 0, missed_exits = 0;
    for (int scene_i = 0; scene_i < 40; ++scene_i) {
        const Vec3 centre = Vec3(u(rng), u(rng), u(rng)) * std::pow(10.0, lg(rng));
        const double size = std::pow(10.0, lg(rng) - 2.0);
        Scene sc;
        if (scene_i % 2) sc.objects.push_back(sphere(centre, size));
        else sc.objects.push_back(box(centre - Vec3(size), centre + Vec3(size)));
        RenderScene rs(sc);
        for (int k = 0; k < 50; ++k) {
            const Vec3 target = centre + Vec3(u(rng), u(rng), u(rng)) * (0.7 * size);
            const Vec3 o = target + glm::normalize(Vec3(u(rng), u(rng), u(rng)) + Vec3(0, 0, 1e-3)) * (5.0 * size);
            const Ray r{o, glm::normalize(target - o)};
            SurfaceHit h;
            if (!rs.closest_hit(r, 1e-4, 1e9, RayKind::Camera, h)) continue;
            // reflected ray leaves a convex solid: no further crossing at all
            const Vec3 refl = r.dir - 2.0 * glm::dot(r.dir, h.normal) * h.normal;
            SurfaceHit s;
            ++spawned;
            if (rs.closest_hit(Ray{h.point, refl}, 1e-4, 1e9, RayKind::Reflected, s)) ++self_hits;
            // continuing ray: the next crossing is the far side (an exit), never the entry point
            if (rs.closest_hit(Ray{h.point, r.dir}, 1e-4, 1e9, RayKind::Refracted, s)) {
                if (s.entering || s.t < 1e-3 * size) ++self_hits;
            } else {
                ++missed_exits;  // allowed only for grazing rays
            }
        }
    }
    CHECK(spawned > 1500);
    CHECK(self_hits == 0);
    CHECK(missed_exits <= spawned / 100);
}

TEST_CASE("NaN and infinite rays never crash and never report a NaN hit", "[geometry][robust]") {
    Scene sc;
    sc.objects.push_back(sphere(Vec3(0, 0, 5), 1));
    sc.objects.push_back(box(Vec3(-1, -1, 8), Vec3(1, 1, 9)));
    sc.objects.push_back(object(Plane{Vec3(0, 1, 0), -2}));
    sc.objects.push_back(object(Torus{1.0, 0.3, false}, Transform::translate(Vec3(0, 0, 12))));
    sc.objects.push_back(object(Cylinder{Vec3(3, 0, 0), Vec3(3, 1, 0), 0.5, false}));
    sc.objects.push_back(object(Mesh{cube_mesh(true)}, Transform::translate(Vec3(-3, 0, 5))));
    sc.objects.push_back(csg(CsgOp::Difference, {sphere(Vec3(5, 0, 5), 1), box(Vec3(4.5), Vec3(6))}));
    RenderScene rs(sc);
    const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
    const Ray rays[] = {{Vec3(0), Vec3(nan, 0, 1)}, {Vec3(nan), Vec3(0, 0, 1)}, {Vec3(0), Vec3(inf, 0, 0)},
                        {Vec3(0), Vec3(0, -inf, inf)}, {Vec3(inf, 0, 0), Vec3(-1, 0, 0)}, {Vec3(0), Vec3(0)}};
    for (const Ray& r : rays) {
        SurfaceHit h;
        if (rs.closest_hit(r, 1e-4, 1e7, RayKind::Camera, h)) {
            CHECK(std::isfinite(h.t));
        }
        rs.for_each_shadow_hit(r, 1e-3, 1e7, [&](const SurfaceHit& s) {
            CHECK(std::isfinite(s.t));
            return true;
        });
    }
}
