// Wide CSG nodes (CsgTree::kWideChildren operands or more) take their operands from a BVH:
// the crossings must be those of the same volume built from small nodes (plain loop), and
// the inside/outside they imply must agree with point classification (CsgTree::inside).
#include <catch2/catch.hpp>

#include <random>

#include "scene_helpers.hpp"

using namespace pov;
using namespace pov::trace;
using namespace geomtest;

namespace {

std::vector<Object> random_spheres(int n, std::mt19937& rng) {
    std::uniform_real_distribution<double> pos(-1.2, 1.2), rad(0.15, 0.45);
    std::vector<Object> out;
    for (int i = 0; i < n; ++i) out.push_back(sphere(Vec3(pos(rng), pos(rng), pos(rng)), rad(rng)));
    return out;
}

// op{first, rest...} with at most `per_node` operands after `first` per node, nested left to
// right: difference{difference{A, B1..B5}, B6..B10} is A - B1 - ... - B10.
Object chained(CsgOp op, Object first, const std::vector<Object>& rest, std::size_t per_node) {
    Object acc = std::move(first);
    for (std::size_t i = 0; i < rest.size(); i += per_node) {
        std::vector<Object> kids{acc};
        for (std::size_t j = i; j < std::min(rest.size(), i + per_node); ++j) kids.push_back(rest[j]);
        acc = csg(op, std::move(kids));
    }
    return acc;
}

void compare(const Object& wide, const Object& small) {
    Scene a, b;
    a.objects.push_back(wide);
    b.objects.push_back(small);
    RenderScene ra(a), rb(b);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int crossings_seen = 0;
    for (int i = 0; i < 3000; ++i) {
        const Vec3 o(u(rng) * 4.0, u(rng) * 4.0, -6.0);
        const Ray r = ray(o, Vec3(u(rng) * 0.3, u(rng) * 0.3, 1.0) - Vec3(o.x, o.y, 0.0) * 0.15);
        const auto ha = crossings(ra, r), hb = crossings(rb, r);
        REQUIRE(ha.size() == hb.size());
        crossings_seen += int(ha.size());
        for (std::size_t k = 0; k < ha.size(); ++k) {
            CHECK(ha[k].t == Approx(hb[k].t).margin(1e-12));
            CHECK(ha[k].entering == hb[k].entering);
            CHECK(glm::dot(ha[k].normal, hb[k].normal) == Approx(1.0).margin(1e-12));
            // between two crossings the point is inside exactly when the first one enters
            if (k + 1 < ha.size() && ha[k + 1].t - ha[k].t > 1e-6) {
                const Vec3 mid = r.origin + 0.5 * (ha[k].t + ha[k + 1].t) * r.dir;
                CHECK(!ra.containing(mid).empty() == ha[k].entering);
            }
        }
    }
    CHECK(crossings_seen > 1000);  // the rays do meet the solids
}

}  // namespace

TEST_CASE("a wide difference gives the crossings of the same difference built from small nodes", "[geometry][csg]") {
    std::mt19937 rng(11);
    const std::vector<Object> holes = random_spheres(40, rng);
    const Object block = box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
    std::vector<Object> kids{block};
    kids.insert(kids.end(), holes.begin(), holes.end());
    compare(csg(CsgOp::Difference, kids), chained(CsgOp::Difference, block, holes, 5));
}

TEST_CASE("a wide merge gives the crossings of the same merge built from small nodes", "[geometry][csg]") {
    std::mt19937 rng(12);
    const std::vector<Object> balls = random_spheres(30, rng);
    const std::vector<Object> rest(balls.begin() + 1, balls.end());
    compare(csg(CsgOp::Merge, balls), chained(CsgOp::Merge, balls[0], rest, 5));
}
