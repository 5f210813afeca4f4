#pragma once
#include <string>
// The immutable render form of a scene: flattened CSG with interval lists, a BVH over
// bounded solids, infinite solids kept aside. Built once, shared read-only by all threads.
#include <memory>
#include <vector>

#include "scene/scene.hpp"
#include "tracer/geometry/function_ref.hpp"
#include "tracer/geometry/ray.hpp"

namespace pov::trace {

class RenderScene {
public:
    // Throws pov::SceneError for degenerate input that cannot be rendered.
    explicit RenderScene(const Scene& scene);
    ~RenderScene();
    RenderScene(const RenderScene&) = delete;
    RenderScene& operator=(const RenderScene&) = delete;

    // Nearest crossing with tmin < t < tmax, skipping solids invisible to `kind`. Crossings of
    // different solids within 1e-9 * max(1, |t|) of each other are coincident: a surface the
    // ray enters (or a sheet) wins over one it leaves, then the solid written first in the
    // scene wins (entries before exits and left before right, as inside CSG: spans.hpp).
    bool closest_hit(const Ray& ray, double tmin, double tmax, RayKind kind, SurfaceHit& hit) const;

    // Every crossing with tmin < t < tmax of solids that cast shadows, in no particular
    // order; `visit` returns false to stop (an opaque blocker). Returns false if stopped.
    bool for_each_shadow_hit(const Ray& ray, double tmin, double tmax,
                             FunctionRef<bool(const SurfaceHit&)> visit) const;

    // The shadow query of the integrator. A solid is opaque for shadows when every surface
    // it can show has, in some texture layer, a pigment whose every colour has filter = 0
    // and transmit = 0: then the product over layers of (filter * colour + transmit) that
    // filters light (TraceShadowRay) is black at any of its crossings. Returns false as soon
    // as an opaque solid that casts shadows crosses (tmin, tmax) - the light is blocked, no
    // SurfaceHit is made - or when `visit` returns false. Otherwise calls `visit` for every
    // crossing of the other shadow-casting solids (no particular order) and returns true.
    // Those SurfaceHits carry what shadow filtering needs: t, point, normal, info,
    // solid_id, entering, surface_only; geometric_normal is the normal, no uv or corners.
    // `last_blocker` (may be null; -1 = none) is a per-light, per-thread cache: the opaque
    // solid that blocked last time is tested first, and a new blocker is written back.
    bool shadow_hits(const Ray& ray, double tmin, double tmax, FunctionRef<bool(const SurfaceHit&)> visit,
                     int* last_blocker) const;
    // Whether solid `solid_id` is opaque for shadows (see shadow_hits).
    bool opaque_for_shadows(int solid_id) const;

    // The solids whose inside contains p (for rays that start inside glass, e.g. the camera).
    // Each entry: solid_id and its surface info.
    struct Containing { int solid_id; const SurfaceInfo* info; };
    std::vector<Containing> containing(const Vec3& p) const;

    const Scene& scene() const { return scene_; }

    // World bounding box of every solid (as used for bounding; slightly padded). False when
    // the scene is empty or something is unbounded (then lo/hi are +-inf as far as known).
    // Enough for min_extent()/max_extent(): build a RenderScene of a one-object Scene.
    bool bounds(Vec3& lo, Vec3& hi) const;

    // Statistics for the summary line.
    size_t solid_count() const;
    // What POV-Ray warns about when a render ends (isosurface max_gradient advice), with the
    // location of the shape it is about.
    std::vector<std::string> end_of_render_warnings() const;

private:
    const Scene& scene_;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pov::trace
