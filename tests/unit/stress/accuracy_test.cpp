// Items 3 and 4: accuracy of t (sphere, torus), grazing rays, and the quartic solver.
#include <catch2/catch.hpp>

#include <cstdio>

#include "quartic.hpp"

using namespace stress;

TEST_CASE("t of sphere and torus crossings against __float128 truth, D/r = 1.5 .. 1e7", "[stress][accuracy]") {
    for (int shape = 0; shape < 3; ++shape) {
        const bool torus = shape == 2, transformed = shape == 1;
        const char* name = torus ? "torus" : transformed ? "sphere(scaled)" : "sphere";
        for (double ratio : {1.5, 10.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7}) {
            const AccuracyFigures f = t_accuracy(torus, ratio, torus ? 300 : 3000, 99 + uint64_t(ratio), transformed);
            std::printf("FIGURE t_accuracy %-15s D/r %-8g rays %llu  max|dt|/t %.3g  max|dt|/r %.3g  count_mismatch %llu\n",
                        name, ratio, (unsigned long long)f.rays, f.max_rel_t, f.max_err_over_r,
                        (unsigned long long)f.count_mismatch);
            INFO(name << " D/r " << ratio);
            CHECK(f.count_mismatch == 0);
            CHECK(f.max_rel_t <= 1e-12);
        }
    }
}

TEST_CASE("grazing rays: no false hits or misses for impact r(1 -+ delta), delta 1e-2 .. 1e-12",
          "[stress][accuracy]") {
    for (int torus = 0; torus < 2; ++torus)
        for (double delta = 1e-2; delta >= 1e-12 * 0.999; delta *= 0.1) {
            const GrazingFigures g = grazing(torus != 0, delta, torus ? 2000 : 4000, 7 + uint64_t(1.0 / delta));
            std::printf("FIGURE grazing %-6s delta %-6g rays %llu  false_hits %llu  false_misses %llu\n",
                        torus ? "torus" : "sphere", delta, (unsigned long long)g.rays, (unsigned long long)g.false_hits,
                        (unsigned long long)g.false_misses);
            INFO((torus ? "torus" : "sphere") << " delta " << delta);
            CHECK(g.false_hits == 0);
            CHECK(g.false_misses == 0);
        }
}

TEST_CASE("quartic solver: roots from known roots (CGAL exact coefficients)", "[stress][quartic]") {
    for (const char* fam : {"separated", "spread", "double", "cluster"}) {
        const QuarticFigures f = quartic_family(fam, 20000, 4242);
        std::printf("FIGURE quartic %-10s polys %llu roots %llu  missed %llu  spurious %llu  max_rel_err %.3g  "
                    "max_rel_err_vs_known %.3g\n",
                    fam, (unsigned long long)f.polys, (unsigned long long)f.roots, (unsigned long long)f.missed,
                    (unsigned long long)f.spurious, f.max_rel_err, f.max_rel_err_known);
        INFO(fam);
        if (std::string(fam) == "separated" || std::string(fam) == "spread") {
            CHECK(f.missed == 0);
            CHECK(f.spurious == 0);
            CHECK(f.max_rel_err <= 1e-10);
            CHECK(f.max_rel_err_known <= 1e-10);
        }
    }
}
