#pragma once
#include "scene/math.hpp"
#include "scene/object.hpp"

namespace pov::tex {
struct TextureEval;
}

namespace pov::trace {

struct Ray {
    Vec3 origin{0.0};
    Vec3 dir{0.0, 0.0, 1.0};  // unit length for every ray the integrator makes
};

// Why a ray is traced: no_image objects are invisible to Camera rays,
// no_reflection objects to Reflected rays, no_shadow objects to Shadow rays, no_radiosity
// objects to radiosity sample rays.
enum class RayKind { Camera, Reflected, Refracted, Shadow, Radiosity };

// Per-solid facts the shader needs, after parent -> child push-down.
struct SurfaceInfo {
    const Texture* texture = nullptr;           // never null (default texture filled in)
    const Texture* interior_texture = nullptr;  // may be null
    const Interior* interior = nullptr;         // never null (default interior filled in)
    // The prepared (render) form of texture / interior_texture (tracer/texture/material.hpp).
    const tex::TextureEval* tex = nullptr;           // never null
    const tex::TextureEval* interior_tex = nullptr;  // null when interior_texture is
    bool uses_uv = false;  // a texture needs the surface's uv coordinates (uv_mapping)
    ObjectFlags flags;
    const Object* photon_target = nullptr;  // photons: the target object this surface belongs to
};

// The nearest (or any) surface crossing along a ray, in world space.
struct SurfaceHit {
    double t = 0.0;
    Vec3 point{0.0};
    Vec3 normal{0.0};           // shading normal, unit, pointing OUT of the solid (never flipped to the ray)
    Vec3 geometric_normal{0.0}; // unit, same orientation rule
    Vec2 uv{0.0};
    const SurfaceInfo* info = nullptr;
    // The medium this crossing belongs to: `solid_id` names the region whose spans produced it
    // (a primitive, or a merge/intersection/difference as a whole); `entering` is true when the
    // ray goes from outside that region to inside it. Exact, from the interval lists.
    int solid_id = -1;
    bool entering = true;
    // True for a crossing of an infinitely thin surface (triangle, disc, open cylinder, polygon,
    // mesh without inside_vector): it bounds no volume, and `entering` then only tells whether
    // the ray meets the side the normal points to (d . geometric_normal < 0).
    bool surface_only = false;
    // Mesh faces with three different textures (mesh2 face_indices with three texture indices,
    // Blender's vertex colours): the surfaces of the three corners and the barycentric
    // weights of the hit point (sum 1). POV-Ray 3.7 shades the point with each corner's
    // texture and averages the results with these weights. corner_count is 0 otherwise and
    // `info` (corner 0's surface) alone applies.
    int corner_count = 0;
    const SurfaceInfo* corner_info[3] = {nullptr, nullptr, nullptr};
    double corner_weight[3] = {0.0, 0.0, 0.0};
};

}  // namespace pov::trace
