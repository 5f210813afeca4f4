// Item 1: no leaks through closed solids (see leaks.hpp for the counts).
// 10^6 rays per solid, spread over offsets {1, 1e3, 1e6} x scales {1e-3, 1, 1e3} x 4 random
// rotations; the 10^7 figures come from `povtrace_stress_report --rays 10000000`.
#include <catch2/catch.hpp>

#include <cstdio>

#include "leaks.hpp"

using namespace stress;

TEST_CASE("no ray from inside a closed solid escapes it", "[stress][leaks]") {
    for (const SolidCase& sc : closed_solids()) {
        const LeakFigures f = run_leak_case(sc, 1000000, 1234, 2);
        std::printf("FIGURE leaks %-22s rays %llu  leaks %llu  wrong_side %llu  false_exit %llu  (bound 0)\n",
                    sc.name.c_str(), (unsigned long long)f.rays, (unsigned long long)f.leaks,
                    (unsigned long long)f.wrong_side, (unsigned long long)f.false_exit);
        INFO(sc.name);
        CHECK(f.leaks == 0);
        CHECK(f.wrong_side == 0);
        CHECK(f.false_exit == 0);
    }
}

TEST_CASE("the tessellated sphere's faces are at least 0.99 from its centre (used by its truth test)",
          "[stress][leaks]") {
    for (const auto& pl : uv_sphere().planes) CHECK(pl[3] >= 0.99L);
}
