#pragma once
// Renders a scene file in-process (parser + RenderScene + the Whitted integrator).
#include <fstream>
#include <sstream>
#include <string>

#include "parser/load_scene.hpp"
#include "speckle.hpp"
#include "tracer/render/renderer.hpp"

namespace stress {

inline pov::parse::ParseOptions quiet_parse_options(int w, int h) {
    pov::parse::ParseOptions po;
    po.image_width = w;
    po.image_height = h;
    po.message_sink = [](const std::string&) {};
    return po;
}

// w x h on 2 threads, default settings otherwise (no anti-aliasing), no progress output
inline pov::trace::Image render_scene(const pov::Scene& sc, int w, int h) {
    pov::trace::RenderScene rs(sc);
    pov::trace::RenderSettings s;
    s.width = w;
    s.height = h;
    s.threads = 2;
    s.progress = false;
    return pov::trace::render(rs, s).image;
}

inline pov::trace::Image render_text(const std::string& text, const std::string& name, int w, int h) {
    return render_scene(pov::parse::load_scene_from_string(text, name, quiet_parse_options(w, h)), w, h);
}

inline pov::trace::Image render_file(const std::string& path, int w, int h) {
    return render_scene(pov::parse::load_scene(path, quiet_parse_options(w, h)), w, h);
}

inline RgbImage to_rgb(const pov::trace::Image& im) {
    RgbImage r;
    r.w = im.width;
    r.h = im.height;
    for (const auto& c : im.color) {
        r.rgb.push_back(float(c.r));
        r.rgb.push_back(float(c.g));
        r.rgb.push_back(float(c.b));
    }
    return r;
}

inline std::string stress_scene(const std::string& name) {
    return std::string(POVTRACE_SOURCE_DIR) + "/tests/stress/scenes/" + name;
}

}  // namespace stress
