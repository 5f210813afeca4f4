// parametric { ... }: hits found through trace() at parse time against the analytic surface
// (a unit sphere and a plane written parametrically), precompute, and bad input.
#include <catch2/catch.hpp>

#include <cmath>

#include "helpers.hpp"

using test_parser::eval_vec;
using test_parser::parse_error;

namespace {
const std::string kSphere =
    "#declare S = parametric {\n"
    "  function { cos(u) * cos(v) } function { sin(v) } function { sin(u) * cos(v) }\n"
    "  <0, -pi/2>, <2*pi, pi/2>\n"
    "  contained_by { box { -1.01, 1.01 } } max_gradient 1.5 accuracy 0.001 }\n"
    "#declare N = <0, 0, 0>;\n";
}  // namespace

TEST_CASE("parametric hits lie on the analytic surface", "[parametric]") {
    // straight at the sphere from -z: the hit is <0, 0, -1>, the normal -z
    const pov::Vec3 p = eval_vec("trace(S, <0, 0, -5>, z, N)", kSphere);
    CHECK(p.x == Approx(0.0).margin(2e-3));
    CHECK(p.y == Approx(0.0).margin(2e-3));
    CHECK(p.z == Approx(-1.002150191).margin(1e-8));  // as POV-Ray 3.7 prints
    const pov::Vec3 n = eval_vec("N", kSphere + "#declare Q = trace(S, <0, 0, -5>, z, N);\n");
    CHECK(std::abs(n.z) == Approx(1.0).margin(1e-3));
    // rays from several places towards the centre and off-centre: |hit| = 1
    const char* rays[] = {"<3, 1, -4>, <-3, -1, 4>", "<0, 5, 0>, -y", "<-4, 2, 2>, <4, -2, -2>",
                          "<0.5, 0.3, -5>, z", "<2, -3, 1>, <-2, 3, -1>"};
    for (const char* r : rays) {
        // POV-Ray's search stops within a few accuracies of the surface (its bounds are
        // shifted by -accuracy): it prints |hit| from 1.00015 to 1.00608 for these rays
        const pov::Vec3 h = eval_vec("trace(S, " + std::string(r) + ")", kSphere);
        CHECK(glm::length(h) == Approx(1.0).margin(1e-2));
    }
    // and the same points as POV-Ray 3.7 prints (vstr(3, trace(...), ",", 0, 9))
    const pov::Vec3 a = eval_vec("trace(S, <-4, 2, 2>, <4, -2, -2>)", kSphere);
    CHECK(a.x == Approx(-0.821459540).margin(1e-8));
    CHECK(a.y == Approx(0.410729770).margin(1e-8));
    CHECK(a.z == Approx(0.410729770).margin(1e-8));
    const pov::Vec3 b = eval_vec("trace(S, <0.5, 0.3, -5>, z)", kSphere);
    CHECK(b.z == Approx(-0.814435773).margin(1e-8));
    // a ray past the sphere inside the container misses: <0, 0, 0>
    CHECK(eval_vec("trace(S, <0.999, 1.0, -5>, z)", kSphere) == pov::Vec3(0.0));
}

TEST_CASE("parametric plane, with and without precompute", "[parametric]") {
    // the plane y = 0.25 u over u, v in [-1, 1]: a vertical ray at x = 0.5 meets it at y = 0.125
    for (const char* pre : {"", "precompute 8 x, y, z", "precompute 12 y"}) {
        const std::string d = std::string("#declare P = parametric { function { u } function { 0.25 * u } function { v }\n"
                                          "  <-1, -1>, <1, 1> contained_by { box { <-1, -0.5, -1>, <1, 0.5, 1> } } ") +
                              pre + " }\n";
        const pov::Vec3 h = eval_vec("trace(P, <0.5, 3, 0.2>, -y)", d);
        CHECK(h.x == Approx(0.5).margin(1e-9));
        CHECK(h.y == Approx(0.125).margin(2e-3));
        CHECK(h.z == Approx(0.2).margin(1e-9));
    }
}

TEST_CASE("bad parametrics", "[parametric]") {
    CHECK_THAT(parse_error("parametric { function { u } function { v } <0,0>, <1,1> }\n"),
               Catch::Contains("expected"));
    CHECK_THAT(parse_error("parametric { function { u } function { v } function { 0 } <0,0>, <1,1> precompute 25 x }\n"),
               Catch::Contains("precompute: the depth must be 1 to 20"));
    CHECK_THAT(parse_error("parametric { function { u } function { v } function { 0 } <0,0>, <1,1> accuracy 0 }\n"),
               Catch::Contains("accuracy must be positive"));
}
