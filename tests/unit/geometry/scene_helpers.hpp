#pragma once
// Small builders for geometry tests.
#include <memory>

#include "scene/scene.hpp"
#include "tracer/geometry/render_scene.hpp"

namespace geomtest {

inline pov::Object object(pov::Geometry g, pov::Transform t = {}) {
    pov::Object o;
    o.geometry = std::move(g);
    o.transform = t;
    return o;
}

inline pov::Object sphere(pov::Vec3 c, double r) { return object(pov::Sphere{c, r}); }
inline pov::Object box(pov::Vec3 a, pov::Vec3 b) { return object(pov::Box{a, b}); }

inline pov::Object csg(pov::CsgOp op, std::vector<pov::Object> children) {
    pov::Csg c;
    c.op = op;
    c.children = std::move(children);
    return object(std::move(c));
}

inline pov::trace::Ray ray(pov::Vec3 o, pov::Vec3 d) { return {o, glm::normalize(d)}; }

}  // namespace geomtest
