// POV-Ray's table-driven sampling numbers. Expected values come from a separate Python
// evaluation of the documented recipe (state = state * 1812433253 + 12345 mod 2^32 from 0,
// j = bits 16..27, swap entries 4095 down to 0; jitter = table[perm[(perm[a] ^ b) & 4095]
// & 255]) and, for the seed, by hand.
#include <catch2/catch.hpp>

#include <vector>

#include "tracer/render/pov_random.hpp"

using namespace pov::trace;

TEST_CASE("POV-Ray permutation: a shuffle of 0..4095, entries as the LCG recipe gives") {
    std::vector<int> seen(4096, 0);
    for (int v = 0; v < 4096; ++v) {
        const int p = povrand::permutation(v);
        REQUIRE(p >= 0);
        REQUIRE(p < 4096);
        ++seen[p];
    }
    for (int c : seen) REQUIRE(c == 1);

    CHECK(povrand::permutation(0) == 2291);
    CHECK(povrand::permutation(1) == 2574);
    CHECK(povrand::permutation(2) == 3654);
    CHECK(povrand::permutation(5) == 3388);
    CHECK(povrand::permutation(4095) == 3088);
    // Only the low 12 bits count; negative values wrap as two's complement (-596 -> 3500).
    CHECK(povrand::permutation(4096 + 1) == 2574);
    CHECK(povrand::permutation(-596) == povrand::permutation(3500));
    CHECK(povrand::permutation(3500) == 3074);
}

TEST_CASE("POV-Ray Jitter2d: table values through the permutation, in [-0.5, 0.5]") {
    double jx, jy;
    povrand::jitter2d(0.0, 0.0, jx, jy);
    CHECK(jx == Approx(0.084015).epsilon(1e-6));
    CHECK(jy == Approx(0.084015).epsilon(1e-6));
    // int() truncates toward zero: (0.3, -0.7) -> (306, -713) and (305, -714).
    povrand::jitter2d(0.3, -0.7, jx, jy);
    CHECK(jx == Approx(0.470703).epsilon(1e-6));
    CHECK(jy == Approx(-0.294922).epsilon(1e-6));
    povrand::jitter2d(57.5, 96.5, jx, jy);
    CHECK(jx == Approx(0.462921).epsilon(1e-6));
    CHECK(jy == Approx(-0.050751).epsilon(1e-6));
    for (double x = -3.0; x < 3.0; x += 0.0137) {
        povrand::jitter2d(x, 1.7 * x, jx, jy);
        REQUIRE(jx >= -0.5);
        REQUIRE(jx <= 0.5);
        REQUIRE(jy >= -0.5);
        REQUIRE(jy <= 0.5);
    }
}

TEST_CASE("focal blur seed: int(313 x + 11) + int(311 y + 17)") {
    CHECK(povrand::focal_seed(0.0, 0.0) == 28);
    CHECK(povrand::focal_seed(-1.0, -1.0) == -302 - 294);
    CHECK(povrand::focal_seed(1.5, 2.25) == 480 + 716);
}
