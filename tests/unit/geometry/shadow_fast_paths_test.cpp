// The shadow query's fast paths: the BVH's sign-indexed box test against RaySlab::enter
// (the reference slab test), and the SurfaceHit fields shadow_hits fills for filtering
// solids. Expected crossings from the scene layout, by hand.
#include <catch2/catch.hpp>

#include <random>

#include "tests/unit/geometry/scene_helpers.hpp"
#include "tracer/geometry/bvh.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {

BvhNode node_of(const AABB& b) {
    BvhNode n;
    for (int i = 0; i < 3; ++i) {
        n.b[i] = b.lo[i];
        n.b[3 + i] = b.hi[i];
    }
    return n;
}

}  // namespace

TEST_CASE("BvhRay::enter gives RaySlab::enter's distance bit for bit", "[geometry][bvh]") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> u(-10.0, 10.0), ext(0.0, 4.0);
    std::uniform_int_distribution<int> pick(0, 3);
    int hits = 0;
    for (int k = 0; k < 20000; ++k) {
        const Vec3 lo(u(rng), u(rng), u(rng));
        const AABB box{lo, lo + Vec3(ext(rng), ext(rng), ext(rng))};
        Vec3 o(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
        // axis-aligned and flat directions, and origins on a box side
        for (int i = 0; i < 3; ++i) {
            if (pick(rng) == 0) d[i] = 0.0;
            if (pick(rng) == 0) o[i] = pick(rng) < 2 ? box.lo[i] : box.hi[i];
        }
        if (d == Vec3(0.0)) d.x = 1.0;
        const RaySlab slab(o, d);
        const BvhRay br(slab);
        const double tlo = pick(rng) == 0 ? -kInf : 1e-3, thi = pick(rng) == 0 ? kInf : 7.5;
        const double want = slab.enter(box, tlo, thi), got = br.enter(node_of(box), tlo, thi);
        if (want != kInf) ++hits;
        REQUIRE(got == want);
    }
    CHECK(hits > 200);  // both outcomes exercised (random boxes of side <= 4 in a 20-wide cube)
}

TEST_CASE("BvhRay::enter: a ray along +x through a unit box", "[geometry][bvh]") {
    const AABB box{Vec3(2, -1, -1), Vec3(4, 1, 1)};
    const BvhRay r(RaySlab(Vec3(0), Vec3(1, 0, 0)));
    CHECK(r.enter(node_of(box), 0.0, 10.0) == 2.0);
    CHECK(r.enter(node_of(box), 3.0, 10.0) == 3.0);  // starts inside
    CHECK(r.enter(node_of(box), 0.0, 1.5) == kInf);  // ends short
    const BvhRay back(RaySlab(Vec3(6, 0, 0), Vec3(-1, 0, 0)));
    CHECK(back.enter(node_of(box), 0.0, 10.0) == 2.0);
    const BvhRay off(RaySlab(Vec3(0, 1.5, 0), Vec3(1, 0, 0)));
    CHECK(off.enter(node_of(box), 0.0, 10.0) == kInf);
}

TEST_CASE("shadow_hits reports a filtering sphere's crossings with outward normals", "[geometry][shadow]") {
    // sphere of radius 1 at x = 3, pigment with filter 0.5: crossings at t = 2 (entering,
    // normal -x) and t = 4 (leaving, normal +x) along +x from the origin
    Scene sc;
    Object s = sphere(Vec3(3, 0, 0), 1);
    auto t = std::make_shared<Texture>();
    auto p = std::make_shared<Pigment>();
    p->color = RGBFT(RGB(1), 0.5);
    t->layers.push_back(TextureLayer{p, std::make_shared<Finish>(), nullptr});
    s.texture = t;
    sc.objects.push_back(s);
    RenderScene rs(sc);
    std::vector<SurfaceHit> seen;
    CHECK(rs.shadow_hits(Ray{Vec3(0), Vec3(1, 0, 0)}, 1e-3, 10.0, [&](const SurfaceHit& h) {
        seen.push_back(h);
        return true;
    }, nullptr));
    REQUIRE(seen.size() == 2);
    std::sort(seen.begin(), seen.end(), [](const SurfaceHit& a, const SurfaceHit& b) { return a.t < b.t; });
    CHECK(seen[0].t == Approx(2.0));
    CHECK(seen[0].point.x == Approx(2.0));
    CHECK(seen[0].normal.x == Approx(-1.0));
    CHECK(seen[0].entering);
    CHECK_FALSE(seen[0].surface_only);
    CHECK(seen[1].t == Approx(4.0));
    CHECK(seen[1].normal.x == Approx(1.0));
    CHECK_FALSE(seen[1].entering);
    for (const SurfaceHit& h : seen) {
        CHECK(h.info != nullptr);
        CHECK(h.solid_id == 0);
        CHECK(h.geometric_normal == h.normal);
    }
}
