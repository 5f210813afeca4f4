// +AM3 (povtrace's error-driven supersampling, tracer/render/renderer.cpp): which pixels it
// refines and what refined pixels converge to. Expected values by hand: an orthographic
// camera with one world unit per pixel looks at a white (ambient 1) box edge over black.
#include <catch2/catch.hpp>

#include "tests/unit/render/scene_helpers.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

using namespace pov;
using namespace pov::trace;
using namespace render_test;

namespace {

// 8 x 4 pixels; pixel column x covers world x in [x - 4, x - 3]. The box fills x < edge.
Scene edge_scene(double edge) {
    Scene s;
    Camera c;
    c.kind = Camera::Kind::Orthographic;
    c.location = {0, 0, -5};
    c.right = {8, 0, 0};
    c.up = {0, 4, 0};
    s.camera = c;
    s.background = RGBFT(RGB(0.0));
    s.objects.push_back(box({-10, -10, 0}, {edge, 10, 1}, texture(RGBFT(RGB(1.0)), ambient_only(1.0))));
    return s;
}

RenderSettings am3(int depth) {
    RenderSettings s;
    s.width = 8;
    s.height = 4;
    s.progress = false;
    s.antialias = true;
    s.aa_method = AaMethod::ErrorDriven;
    s.aa_threshold = 0.3;
    s.aa_depth = depth;
    s.jitter = false;
    return s;
}

}  // namespace

TEST_CASE("+AM3: a flat image takes one sample per pixel") {
    Scene s = edge_scene(100.0);  // the box covers the whole view
    RenderScene rs(s);
    const RenderResult r = render(rs, am3(3));
    CHECK(r.rays.camera == uint64_t(8 * 4));
    for (const RGB& c : r.image.color) CHECK(c.r == 1.0);
}

TEST_CASE("+AM3: an edge pixel converges to its covered fraction, its neighbours stay exact") {
    // Edge at world x = 0.3: pixel 4 ([0, 1]) is 30% white, its centre (0.5) black.
    Scene s = edge_scene(0.3);
    RenderScene rs(s);
    const RenderResult r = render(rs, am3(4));
    for (int y = 0; y < 4; ++y) {
        const RGB* row = &r.image.color[size_t(y) * 8];
        CHECK(row[0].r == 1.0);  // far from the edge: the centre sample alone
        CHECK(row[3].r == 1.0);  // refined (its right neighbour differs), all samples white
        CHECK(row[4].r == Approx(0.3).margin(0.02));
        CHECK(row[5].r == 0.0);  // black like both neighbours: not refined
        CHECK(row[7].r == 0.0);
    }
    // Only columns 3 and 4 are refined, each to at most 4^4 samples.
    CHECK(r.rays.camera > uint64_t(8 * 4 + 2 * 4 * 16));
    CHECK(r.rays.camera <= uint64_t(8 * 4 + 2 * 4 * 255));
}

TEST_CASE("+AM3: +R bounds the samples, a larger budget lowers the error") {
    Scene s = edge_scene(0.3);
    RenderScene rs(s);
    const RenderResult r1 = render(rs, am3(1));  // at most 4 samples per pixel
    CHECK(r1.rays.camera <= uint64_t(8 * 4 + 2 * 4 * 3));
    const RenderResult r5 = render(rs, am3(5));
    const double e1 = std::abs(r1.image.color[4].r - 0.3);
    const double e5 = std::abs(r5.image.color[4].r - 0.3);
    CHECK(e5 < e1);
    CHECK(e5 < 0.02);
}
