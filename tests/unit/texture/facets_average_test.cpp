// The facets normal and the average normal against values computed here from POV-Ray 3.7's
// rules (texture/normal.cpp, facets and Do_Average_Normals; docs/textures.md), by other
// means than the code under test: facets' nearest point by brute force over a 9x9x9 block
// of cubes (the code searches POV-Ray's 81 "knight move" cubes), the average from each
// entry's normal on its own.
#include <catch2/catch.hpp>

#include <cmath>

#include "tracer/texture/material.hpp"
#include "tracer/texture/noise.hpp"

using namespace pov;
using namespace pov::tex;

namespace {
// POV-Ray's random point of the unit cube with corner (x, y, z): hash, then three entries
// of its table of random numbers.
Vec3 cube_point(int x, int y, int z) {
    const int h = hash3d(x & 0xFFF, y & 0xFFF, z & 0xFFF);
    return {x + pattern_rand(h), y + pattern_rand(h + 1), z + pattern_rand(h + 2)};
}

// The cube point nearest to t (Euclidean), over every cube within 4 of t's cube.
Vec3 nearest_point(const Vec3& t) {
    const int fx = int(std::floor(t.x - 1e-10)), fy = int(std::floor(t.y - 1e-10)), fz = int(std::floor(t.z - 1e-10));
    Vec3 best(0.0);
    double bd = 1e300;
    for (int x = -4; x <= 4; ++x)
        for (int y = -4; y <= 4; ++y)
            for (int z = -4; z <= 4; ++z) {
                const Vec3 c = cube_point(fx + x, fy + y, fz + z);
                const double d = glm::dot(c - t, c - t);
                if (d < bd) {
                    bd = d;
                    best = c;
                }
            }
    return best;
}

NormalPerturbation facets(double size, double coords) {
    NormalPerturbation n;
    n.pattern.type = PatternType::facets;
    n.pattern.facets_size = size;
    n.pattern.facets_coords = coords;
    return n;
}
}  // namespace

TEST_CASE("facets: the normal becomes the nearest random cube point to normal / size", "[texture][normal]") {
    TexturePool pool;
    const NormalEval& e = *pool.normal(facets(0.1, 0.0));
    const Vec3 normals[] = {{0.0, 1.0, 0.0}, glm::normalize(Vec3(0.3, 0.8, -0.5)), glm::normalize(Vec3(-0.9, 0.1, 0.4))};
    for (const Vec3& n0 : normals) {
        Vec3 n = n0;
        e.perturb(n, {0.25, 0.5, 0.75});  // the point does not matter without coords
        const Vec3 want = glm::normalize(nearest_point(n0 * 10.0));
        CHECK(glm::normalize(n).x == Approx(want.x).margin(1e-12));
        CHECK(glm::normalize(n).y == Approx(want.y).margin(1e-12));
        CHECK(glm::normalize(n).z == Approx(want.z).margin(1e-12));
        // a facet: nearby normals give the same one
        Vec3 m = glm::normalize(n0 + Vec3(1e-4, 0.0, 0.0));
        e.perturb(m, {0.0, 0.0, 0.0});
        CHECK(glm::length(glm::normalize(m) - glm::normalize(n)) < 1e-12);
    }
}

TEST_CASE("facets coords: the normal tilts by coords times DNoise across it at the nearest point", "[texture][normal]") {
    TexturePool pool;
    const NormalEval& e = *pool.normal(facets(0.5, 0.7));
    const Vec3 p(1.3, -0.2, 2.6);
    Vec3 n(0.0, 0.0, 1.0);
    e.perturb(n, p);
    const Vec3 c = nearest_point(p / 0.5);
    Vec3 d = dnoise(c);
    d -= Vec3(0.0, 0.0, 1.0) * d.z;  // the part across the normal
    const Vec3 want = glm::normalize(Vec3(0.0, 0.0, 1.0) + 0.7 * d);
    CHECK(glm::normalize(n).x == Approx(want.x).margin(1e-12));
    CHECK(glm::normalize(n).y == Approx(want.y).margin(1e-12));
    CHECK(glm::normalize(n).z == Approx(want.z).margin(1e-12));
}

TEST_CASE("average normal: the weighted mean of the entries' perturbed normals", "[texture][normal]") {
    TexturePool pool;
    auto a = std::make_shared<NormalPerturbation>();
    a->pattern.type = PatternType::gradient;
    a->pattern.gradient = {1.0, 0.0, 0.0};
    a->amount = 2.0;
    auto b = std::make_shared<NormalPerturbation>();
    b->pattern.type = PatternType::bumps;
    b->amount = 1.5;
    NormalPerturbation avg;
    avg.pattern.type = PatternType::average;
    avg.pattern.frequency = 0.0;
    avg.normals = {{1.0, a}, {3.0, b}, {2.0, nullptr}};  // a null entry leaves the normal as it is
    const Vec3 p(0.35, 0.1, -0.6);
    const Vec3 n0 = glm::normalize(Vec3(0.1, 1.0, 0.2));
    Vec3 na = n0, nb = n0;
    pool.normal(*a)->perturb(na, p);
    pool.normal(*b)->perturb(nb, p);
    const Vec3 want = (1.0 * na + 3.0 * nb + 2.0 * n0) / 6.0;
    Vec3 n = n0;
    pool.normal(avg)->perturb(n, p);
    CHECK(glm::normalize(n).x == Approx(glm::normalize(want).x).margin(1e-12));
    CHECK(glm::normalize(n).y == Approx(glm::normalize(want).y).margin(1e-12));
    CHECK(glm::normalize(n).z == Approx(glm::normalize(want).z).margin(1e-12));
    CHECK(glm::length(na - nb) > 0.05);  // the entries really differ
}
