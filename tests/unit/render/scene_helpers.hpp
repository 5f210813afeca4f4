#pragma once
// Small builders for hand-made scenes in the render tests (no parser involved).
#include <memory>

#include "scene/scene.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/renderer.hpp"

namespace render_test {

using namespace pov;

inline std::shared_ptr<Texture> texture(RGBFT colour, const Finish& finish = Finish()) {
    auto t = std::make_shared<Texture>();
    TextureLayer l;
    auto p = std::make_shared<Pigment>();
    p->color = colour;
    l.pigment = p;
    l.finish = std::make_shared<Finish>(finish);
    t->layers.push_back(l);
    return t;
}

inline Finish ambient_only(double a = 1.0) {
    Finish f;
    f.ambient = RGB(a);
    f.diffuse = 0.0;
    return f;
}

inline Object sphere(Vec3 c, double r, std::shared_ptr<Texture> t,
                     std::shared_ptr<Interior> in = nullptr) {
    Object o;
    o.geometry = Sphere{c, r};
    o.texture = std::move(t);
    o.interior = std::move(in);
    return o;
}

inline Object plane(Vec3 n, double d, std::shared_ptr<Texture> t) {
    Object o;
    o.geometry = Plane{n, d};
    o.texture = std::move(t);
    return o;
}

inline Object box(Vec3 a, Vec3 b, std::shared_ptr<Texture> t) {
    Object o;
    o.geometry = Box{a, b};
    o.texture = std::move(t);
    return o;
}

// A camera at `loc` looking along +z with POV-Ray's default right/up lengths.
inline Camera camera_z(Vec3 loc) {
    Camera c;
    c.location = loc;
    return c;
}

// The green channel of the one pixel of a 1x1 render of `s`: what its camera ray sees.
inline double one_pixel_green(const Scene& s) {
    const trace::RenderScene rs(s);
    trace::RenderSettings st;
    st.width = st.height = 1;
    st.progress = false;
    return trace::render(rs, st).image.color[0].g;
}

}  // namespace render_test
