// Items 5 and 7: coincident surfaces and far/thin objects render without speckles
// (rule in speckle.hpp). POV-Ray's counts on the same scenes: povtrace_stress_report.
#include <catch2/catch.hpp>

#include <cstdio>

#include "render_util.hpp"

using namespace stress;

TEST_CASE("coincident surfaces and far/thin objects: 0 speckle pixels", "[stress][speckle]") {
    for (const char* name : {"coincident_difference.pov", "coincident_union.pov", "coincident_merge.pov",
                             "thin_torus_far.pov", "thin_torus_far_lit.pov", "far_objects.pov", "far_torus_edge.pov"}) {
        const RgbImage im = to_rgb(render_file(stress_scene(name), 320, 240));
        const int n = count_speckles(im);
        std::printf("FIGURE speckles %-26s povtrace %d  (bound 0)\n", name, n);
        INFO(name);
        CHECK(n == 0);
    }
}

TEST_CASE("the coincident-surface rule: the first-written operand's surface wins", "[stress][speckle]") {
    // merge of coincident spheres (left) and the same pair as two top-level solids (right):
    // red, the first-written sphere, everywhere
    const RgbImage m = to_rgb(render_file(stress_scene("coincident_merge.pov"), 320, 240));
    int red = 0, other = 0;
    for (int y = 0; y < m.h; ++y)
        for (int x = 0; x < m.w; ++x) {
            const float* p = m.at(x, y);
            if (p[0] > 0.5f && p[1] < 0.5f && p[2] < 0.5f) ++red;
            else if (p[0] + p[1] + p[2] > 0.1f) ++other;
        }
    CHECK(red > 2000);
    CHECK(other == 0);
}

TEST_CASE("the speckle counter finds isolated pixels and ignores edges", "[stress][speckle]") {
    RgbImage im;
    im.w = 8;
    im.h = 8;
    im.rgb.assign(3 * 64, 0.0f);
    for (int y = 0; y < 8; ++y)
        for (int x = 4; x < 8; ++x) im.rgb[3 * (y * 8 + x)] = 1.0f;  // an edge: no speckle
    CHECK(count_speckles(im) == 0);
    im.rgb[3 * (2 * 8 + 1) + 1] = 1.0f;  // one green pixel in the black half
    CHECK(count_speckles(im) == 1);
}
