// The 27 tilings of the tiling pattern against values POV-Ray 3.7.0.10 itself computed:
// povray_tiling_values.txt, made by make_povray_tiling_values.sh from povray_tiling_values.pov
// (60 random points per tiling, read through a pigment function, so in single precision).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "tracer/texture/pattern_eval.hpp"

using namespace pov;
using namespace pov::tex;

TEST_CASE("tiling patterns match POV-Ray 3.7's values", "[texture][patterns][tiling]") {
    std::ifstream in(POVTRACE_SOURCE_DIR "/tests/unit/texture/povray_tiling_values.txt");
    REQUIRE(in.good());
    std::string line;
    int n = 0, counts[28] = {};
    double worst = 0.0;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        int t;
        Vec3 p;
        double want;
        REQUIRE(bool(ls >> t >> p.x >> p.y >> p.z >> want));
        REQUIRE(t >= 1);
        REQUIRE(t <= 27);
        Pattern pat;
        pat.type = PatternType::tiling;
        pat.tiling = t;
        const double got = PatternEval(pat, 2)(p);
        INFO("tiling " << t << " at " << p.x << " " << p.y << " " << p.z);
        CHECK(got == Approx(want).margin(1e-6));
        worst = std::max(worst, std::abs(got - want));
        ++counts[t];
        ++n;
    }
    CHECK(n == 27 * 60);
    for (int t = 1; t <= 27; ++t) CHECK(counts[t] == 60);
    INFO("largest difference " << worst);
    CHECK(worst < 1e-6);
}

TEST_CASE("tiling ignores y and the Penrose centre is 1", "[texture][patterns][tiling]") {
    Pattern pat;
    pat.type = PatternType::tiling;
    for (int t : {1, 5, 17, 24, 26}) {
        pat.tiling = t;
        const PatternEval e(pat, 2);
        CHECK(e({0.37, 0.0, -1.21}) == e({0.37, 5.5, -1.21}));
    }
    for (int t : {25, 26, 27}) {
        pat.tiling = t;
        CHECK(PatternEval(pat, 2)({0.0, 0.0, 0.0}) == 1.0);
    }
    pat.tiling = 1;  // the square tiling: 0 in the middle of a tile, 1 on its edge
    CHECK(PatternEval(pat, 2)({0.5, 0.0, 0.5}) == 0.0);
    CHECK(PatternEval(pat, 2)({1.0, 0.0, 0.25}) == Approx(1.0));
}
