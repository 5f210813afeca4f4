// Scenes the render fuzzer (tests/fuzz/render_fuzz.cpp) found, parsed and rendered in process:
// each must render, and no pixel may be NaN or infinite.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "parser/load_scene.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

namespace {
void require_finite_render(const std::string& text, bool antialias) {
    pov::parse::ParseOptions opts;
    opts.use_default_library = false;
    opts.message_sink = [](const std::string&) {};
    const pov::Scene scene = pov::parse::load_scene_from_string(text, "regression.pov", opts);
    const pov::trace::RenderScene prepared(scene);
    pov::trace::RenderSettings rs;
    rs.width = 8;
    rs.height = 6;
    rs.threads = 1;
    rs.progress = false;
    rs.antialias = antialias;
    const pov::trace::RenderResult r = pov::trace::render(prepared, rs);
    int bad = 0;
    for (const pov::RGB& c : r.image.color)
        for (int k = 0; k < 3; ++k) bad += std::isfinite(c[k]) ? 0 : 1;
    for (const double a : r.image.alpha) bad += std::isfinite(a) ? 0 : 1;
    CHECK(bad == 0);
}
}  // namespace

TEST_CASE("a colour of 1e125 (a list pattern's entry) renders finite pixels, not -inf", "[cli][fuzz]") {
    const std::string scene =
        "#version 3.7;\n"
        "global_settings { assumed_gamma 1.0 }\n"
        "camera { location <0, 5, -9> look_at <0, 0.4, 0.5> angle 52 }\n"
        "light_source { <-6, 10, -8> rgb 1 }\n"
        "box { <2.6, 0, 1.2>, <3.8, 2.2, 2.4> pigment { cubic translate <-3.2, -0.6, -1.8> "
        "111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111111 } }\n";
    require_finite_render(scene, false);
    require_finite_render(scene, true);
}
