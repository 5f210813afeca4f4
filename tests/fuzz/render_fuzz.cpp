// libFuzzer target for the whole program but its output: each input is parsed and, when it
// parses, prepared and rendered at 8x6 on one thread. Any input must render or raise
// pov::SceneError; crashes, hangs, leaks, sanitizer reports and a NaN or infinite pixel are
// findings.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_common.hpp"
#include "scene/diagnostic.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

namespace {
// The work one render may cause, as the token budget bounds the parse: the recursion depth
// (2^depth rays through glass when adc_bailout is 0), area-light grids and focal-blur samples
// are clamped, and so are photon and radiosity sample counts. The clamps change the picture, never whether the code paths run.
void bound_work(pov::Scene& scene) {
    scene.settings.max_trace_level = std::min(scene.settings.max_trace_level, 6);
    for (pov::Light& l : scene.lights) {
        l.area_light.size1 = std::min(l.area_light.size1, 4);
        l.area_light.size2 = std::min(l.area_light.size2, 4);
        l.area_light.adaptive = std::min(l.area_light.adaptive, 2);
    }
    scene.camera.blur_samples_min = std::min(scene.camera.blur_samples_min, 4);
    scene.camera.blur_samples_max = std::min(scene.camera.blur_samples_max, 8);
    // Photon density (spacing 0.02 on a unit sphere shoots ~10^5 photons: 20 s under ASan)
    // and the radiosity gather, whose rays multiply per bounce.
    scene.settings.photons.spacing = std::max(scene.settings.photons.spacing, 0.2);
    scene.settings.photons.count = std::min(scene.settings.photons.count, 2000);
    scene.settings.photons.media_steps = std::min(scene.settings.photons.media_steps, 8);
    scene.settings.radiosity.count = std::min(scene.settings.radiosity.count, 20);
    scene.settings.radiosity.recursion_limit = std::min(scene.settings.radiosity.recursion_limit, 2);
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    povtrace_fuzz::initialize("povtrace_render_fuzz");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        pov::Scene scene = pov::parse::load_scene_from_string(text, "fuzz.pov", povtrace_fuzz::parse_options());
        bound_work(scene);
        const pov::trace::RenderScene prepared(scene);
        pov::trace::RenderSettings rs;
        rs.width = 8;
        rs.height = 6;
        rs.threads = 1;
        rs.progress = false;
        rs.antialias = (size & 1) != 0;  // half the inputs with +A0.3: its code runs too
        const pov::trace::RenderResult r = pov::trace::render(prepared, rs);
        for (const pov::RGB& px : r.image.color)
            for (int c = 0; c < 3; ++c)
                if (!std::isfinite(px[c])) {  // a NaN or inf must never reach a pixel
                    std::fprintf(stderr, "render_fuzz: pixel %zu channel %d is %g\n", static_cast<std::size_t>(&px - r.image.color.data()), c, px[c]);
                    std::abort();
                }
        for (const double a : r.image.alpha)
            if (!std::isfinite(a)) std::abort();
    } catch (const pov::SceneError&) {
    }
    povtrace_fuzz::empty_scratch();
    return 0;
}
