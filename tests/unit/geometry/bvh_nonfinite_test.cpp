// A BVH over boxes of which some are infinite or NaN: a mesh vertex written as N / (I - 1)
// with I = 1 is infinite (POV-Ray warns "Divide by zero" and goes on). Found by the render
// fuzzer: the build converted a NaN bin position to int (UB, caught by the sanitizer pass).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "tracer/geometry/bvh.hpp"

using namespace pov;
using namespace pov::trace;

TEST_CASE("BVH with infinite and NaN boxes still finds the finite ones", "[geometry][bvh]") {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<AABB> boxes;
    for (int i = 0; i < 40; ++i)  // unit boxes along x at 0, 3, 6, ...
        boxes.push_back(AABB{Vec3(3.0 * i, -0.5, -0.5), Vec3(3.0 * i + 1.0, 0.5, 0.5)});
    boxes.push_back(AABB{Vec3(-inf, 0, 0), Vec3(inf, 1, 1)});
    boxes.push_back(AABB{Vec3(2, 2, 2), Vec3(inf, 3, 3)});
    boxes.push_back(AABB{Vec3(nan, 0, 0), Vec3(1, 1, 1)});
    Bvh bvh;
    bvh.build(boxes, 2);
    std::vector<int> seen(boxes.size(), 0);
    for (int k : bvh.order()) ++seen[std::size_t(k)];
    for (int c : seen) REQUIRE(c == 1);  // order is a permutation
    // A ray along +y through box 7 (x in [21, 22]) must visit it.
    const RaySlab slab(Vec3(21.5, -10, 0), Vec3(0, 1, 0));
    double thi = inf;
    bool found = false;
    bvh.traverse(slab, 0.0, thi, [&](int prim) {
        if (prim == 7) found = true;
        return true;
    });
    CHECK(found);
}
