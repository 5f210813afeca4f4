#pragma once
// Small builders for geometry tests.
#include <algorithm>
#include <memory>
#include <vector>

#include "scene/scene.hpp"
#include "tracer/geometry/aabb.hpp"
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

namespace geomtest {

// Every crossing along the whole line of `r` within (tmin, tmax), sorted by t.
inline std::vector<pov::trace::SurfaceHit> crossings(const pov::trace::RenderScene& rs, const pov::trace::Ray& r,
                                                     double tmin = -1e9, double tmax = 1e9) {
    std::vector<pov::trace::SurfaceHit> out;
    rs.for_each_shadow_hit(r, tmin, tmax, [&](const pov::trace::SurfaceHit& h) {
        out.push_back(h);
        return true;
    });
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
    return out;
}

inline std::vector<pov::trace::SurfaceHit> crossings_of(const pov::Object& o, const pov::trace::Ray& r,
                                                        double tmin = -1e9, double tmax = 1e9) {
    pov::Scene sc;
    sc.objects.push_back(o);
    pov::trace::RenderScene rs(sc);
    return crossings(rs, r, tmin, tmax);
}

}  // namespace geomtest
