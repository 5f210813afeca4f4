// mandel, julia and magnet against values POV-Ray 3.7.0.10 itself computed:
// povray_fractal_values.txt, made by make_povray_fractal_values.sh from
// povray_fractal_values.pov (function { pattern { ... } } at 40 points per configuration).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "tracer/texture/material.hpp"

using namespace pov;
using namespace pov::tex;

namespace {
// The configurations of povray_fractal_values.pov, in its order.
Pattern config(int i) {
    Pattern p;
    FractalParams& f = p.fractal;
    auto set = [&](PatternType t, int iters, int exponent, int ext, double ef, int in, double inf) {
        p.type = t;
        f.iterations = iters;
        f.exponent = exponent;
        f.exterior = ext;
        f.efactor = ef;
        f.interior = in;
        f.ifactor = inf;
    };
    switch (i) {
        case 0: set(PatternType::mandel, 30, 2, 1, 1, 0, 1); break;
        case 1: set(PatternType::mandel, 25, 3, 6, 0.3, 1, 1); break;
        case 2: set(PatternType::mandel, 20, 4, 2, 0.5, 4, 2); break;
        case 3: set(PatternType::mandel, 15, 5, 5, 4, 6, 0.5); break;
        case 4: set(PatternType::julia, 40, 2, 1, 1, 5, 2); f.c = {0.353, 0.288}; break;
        case 5: set(PatternType::julia, 30, 3, 3, 1.5, 0, 1); f.c = {-0.75, 0.11}; break;
        case 6: set(PatternType::julia, 30, 4, 1, 1, 2, 1); f.c = {0.3, -0.5}; break;
        case 7: set(PatternType::julia, 20, 6, 0, 0.35, 0, 1); f.c = {0.2, 0.1}; break;
        case 8: set(PatternType::magnet, 30, 2, 1, 1, 0, 1); f.magnet = 1; break;
        case 9: set(PatternType::magnet, 25, 2, 4, 1, 3, 2); f.magnet = 2; break;
        case 10: set(PatternType::magnet, 30, 2, 1, 1, 6, 0.5); f.magnet = 1; f.julia = true; f.c = {0.6, 1.1}; break;
        default: set(PatternType::magnet, 30, 2, 0, 0.7, 1, 1); f.magnet = 2; f.julia = true; f.c = {1.2, 0.3}; break;
    }
    return p;
}
}  // namespace

TEST_CASE("fractal patterns match POV-Ray 3.7's values", "[texture][patterns][fractal]") {
    std::ifstream in(POVTRACE_SOURCE_DIR "/tests/unit/texture/povray_fractal_values.txt");
    REQUIRE(in.good());
    std::string line;
    int n = 0;
    double worst = 0.0;
    int counts[12] = {};
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        int c;
        Vec3 p;
        double want;
        REQUIRE(bool(ls >> c >> p.x >> p.y >> p.z >> want));
        REQUIRE(c >= 0);
        REQUIRE(c < 12);
        const double got = PatternEval(config(c), 2)(p);
        INFO("configuration " << c << " at " << p.x << " " << p.y << " " << p.z);
        CHECK(got == Approx(want).margin(1e-12));
        worst = std::max(worst, std::abs(got - want));
        ++counts[c];
        ++n;
    }
    CHECK(n == 480);
    for (int k : counts) CHECK(k == 40);
    INFO("largest difference " << worst);
    CHECK(worst < 1e-12);
}

TEST_CASE("fractal exterior types 7 and 8 and the escape count", "[texture][patterns][fractal]") {
    // z = 1.5: |z|^2 = 2.25 -> z^2 + c = 3.75, 16.3 > 4 on the first step (index 0)
    Pattern p = config(0);
    CHECK(PatternEval(p, 2)({1.5, 0.0, 0.0}) == 0.0);
    // the origin never escapes: interior type 0 gives its factor (1, then fmod(1, 1.00001))
    CHECK(PatternEval(p, 2)({0.0, 0.0, 0.0}) == Approx(1.0));
    // exterior 7: (iterations mod factor) / factor; point 0.3 + 0.6i escapes after 10 steps
    Pattern q = config(0);
    q.fractal.exterior = 7;
    q.fractal.efactor = 4;
    q.fractal.iterations = 100;
    Pattern count = config(0);
    count.fractal.iterations = 100;
    const double steps = std::round(PatternEval(count, 2)({0.3, 0.6, 0.0}) * 100.0);
    REQUIRE(steps > 0.0);
    CHECK(PatternEval(q, 2)({0.3, 0.6, 0.0}) == Approx(std::fmod(steps, 4.0) / 4.0));
    q.fractal.exterior = 8;  // (iterations mod (1 + factor)) / factor
    CHECK(PatternEval(q, 2)({0.3, 0.6, 0.0}) == Approx(std::fmod(steps, 5.0) / 4.0));
}
