// Item 6: NaN and Inf. Axis-aligned directions, zero-size boxes, degenerate triangles and
// zero scale: no crash, and every pixel finite.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "render_util.hpp"
#include "stress_common.hpp"

using namespace stress;

namespace {
int non_finite(const pov::trace::Image& im) {
    int n = 0;
    for (const auto& c : im.color)
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b)) ++n;
    for (double a : im.alpha)
        if (!std::isfinite(a)) ++n;
    return n;
}
}  // namespace

TEST_CASE("degenerate geometry renders with finite pixels", "[stress][nan]") {
    const char* scenes[] = {
        // orthographic camera: every camera ray has direction exactly +z (two zero components)
        R"(camera { orthographic location <0,0,-5> look_at <0,0,0> right x*4 up y*3 }
           light_source { <1,2,-3> rgb 1 }
           box { <-1,-1,-1>, <1,1,1> pigment { rgb 1 } finish { reflection 0.5 } }
           box { <-2,0,0>, <2,0,0> pigment { rgb <1,0,0> } }
           box { <0.5,0.5,0.5>, <0.5,0.5,0.5> pigment { rgb 1 } }
           triangle { <0,0,-2>, <1,1,-2>, <2,2,-2> pigment { rgb 1 } }
           triangle { <0,0,-2>, <0,0,-2>, <0,0,-2> pigment { rgb 1 } }
           sphere { 0, 1 scale <1,0,1> pigment { rgb 1 } }
           torus { 1, 0.2 scale 0 pigment { rgb 1 } }
           cylinder { <0,-1,0>, <0,1,0>, 0 pigment { rgb 1 } }
           plane { y, -1 pigment { rgb 1 } finish { reflection 0.3 } })",
        // rays along every axis from a camera inside glass, mirrors facing each other
        R"(camera { location <0,0,0> look_at <0,0,1> angle 90 }
           light_source { <0,0,0> rgb 1 }
           sphere { 0, 5 pigment { rgbf <1,1,1,0.9> } interior { ior 1.5 } }
           box { <-1e-300,-1e-300,-1e-300>, <1e-300,1e-300,1e-300> pigment { rgb 1 } }
           box { <-3,-3,4>, <3,3,4> pigment { rgb 1 } finish { reflection 1 } }
           triangle { <-1,-1,3>, <1,-1,3>, <1,-1,3> pigment { rgb 1 } }
           smooth_triangle { <-1,-1,2>, <0,0,0>, <1,-1,2>, <0,0,0>, <0,1,2>, <0,0,0> pigment { rgb 1 } }
           disc { <0,0,3.5>, z, 0 pigment { rgb 1 } }
           plane { x, 1e300 pigment { rgb 1 } })",
    };
    int k = 0;
    for (const char* s : scenes) {
        INFO("scene " << k);
        pov::trace::Image im;
        try {
            im = render_text(s, "nan_scene_" + std::to_string(k) + ".pov", 64, 48);
        } catch (const pov::SceneError& e) {
            // a clean error for input that cannot be rendered is fine; a crash is not
            std::printf("FIGURE nan_inf scene %d: SceneError %s\n", k, e.what());
            ++k;
            continue;
        }
        const int bad = non_finite(im);
        std::printf("FIGURE nan_inf scene %d: pixels %d  non-finite %d  (bound 0)\n", k, im.width * im.height, bad);
        CHECK(im.width * im.height == 64 * 48);
        CHECK(bad == 0);
        ++k;
    }
}

TEST_CASE("axis-aligned and degenerate rays on every primitive give finite hits", "[stress][nan]") {
    using pov::Vec3;
    std::vector<pov::Object> objs = {
        obj(pov::Sphere{Vec3(0), 1.0}),
        box(Vec3(-1), Vec3(1)),
        box(Vec3(0), Vec3(0)),
        obj(pov::Torus{1.0, 0.25, false}),
        cylinder(Vec3(0, -1, 0), Vec3(0, 1, 0), 1.0),
        obj(pov::Cone{Vec3(0, -1, 0), 1.0, Vec3(0, 1, 0), 0.0, false}),
        obj(pov::Triangle{{Vec3(0), Vec3(1, 1, 1), Vec3(2, 2, 2)}}),
        obj(pov::Disc{Vec3(0), Vec3(0, 1, 0), 1.0, 0.0}),
        obj(pov::Mesh{uv_sphere().mesh}),
        obj(pov::Plane{Vec3(0, 1, 0), 0.0}),
    };
    int bad = 0, queries = 0;
    for (const auto& o : objs) {
        pov::Scene sc = one_object_scene(o);
        pov::trace::RenderScene rs(sc);
        const Vec3 origins[] = {Vec3(0), Vec3(0.5, 0.25, 0), Vec3(-3, 0, 0), Vec3(0, 0, -3), Vec3(0, 3, 0),
                                Vec3(1, 1, 1), Vec3(1, 0, 0)};
        for (const Vec3& org : origins)
            for (int axis = 0; axis < 3; ++axis)
                for (double sg : {-1.0, 1.0}) {
                    Vec3 d(0.0);
                    d[axis] = sg;
                    pov::trace::SurfaceHit h;
                    ++queries;
                    if (rs.closest_hit(pov::trace::Ray{org, d}, 0.0, 1e300, pov::trace::RayKind::Camera, h)) {
                        const bool ok = std::isfinite(h.t) && std::isfinite(h.point.x) && std::isfinite(h.point.y) &&
                                        std::isfinite(h.point.z) && std::isfinite(h.normal.x) &&
                                        std::isfinite(h.normal.y) && std::isfinite(h.normal.z) &&
                                        std::abs(glm::length(h.normal) - 1.0) < 1e-9;
                        if (!ok) ++bad;
                    }
                }
    }
    std::printf("FIGURE nan_inf axis-aligned queries %d  non-finite or non-unit hits %d  (bound 0)\n", queries, bad);
    CHECK(bad == 0);
}
