// Item 2: re-intersection from hit points (see reintersect.hpp).
#include <catch2/catch.hpp>

#include <cstdio>

#include "reintersect.hpp"

using namespace stress;

TEST_CASE("secondary rays from hit points: no false self-hits", "[stress][reintersect]") {
    for (const SolidCase& sc : closed_solids()) {
        if (sc.bake) continue;
        const ReintersectFigures f = reintersect_case(sc, 400, 555);
        std::printf("FIGURE reintersect %-22s hits %llu  reflected_self %llu  refracted_self %llu  shadow_self %llu  "
                    "(bound 0)  refracted_missed_exit %llu  tolerance_skips %llu\n",
                    sc.name.c_str(), (unsigned long long)f.hits, (unsigned long long)f.reflected_self,
                    (unsigned long long)f.refracted_self, (unsigned long long)f.shadow_self,
                    (unsigned long long)f.refracted_missed, (unsigned long long)f.tolerance_skips);
        INFO(sc.name);
        CHECK(f.hits > 1000);
        CHECK(f.reflected_self == 0);
        CHECK(f.refracted_self == 0);
        CHECK(f.shadow_self == 0);
    }
}

TEST_CASE("parallel faces a gap g apart: smallest reliably hit g / |p|", "[stress][reintersect]") {
    for (double p : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
        const double g = smallest_gap(p, 200, 77);
        std::printf("FIGURE gap |p| %-6g smallest reliable g/|p| %g  (g = %g)\n", p, g, g * p);
        // the fixed 1e-4 tolerance: every gap above it is seen
        if (p >= 1.0) {
            CHECK(g > 0.0);
            CHECK(g * p <= 1e-3);
        }
    }
}
