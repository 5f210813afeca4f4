#pragma once
// The Whitted integrator: POV-Ray 3.7's trace / texture / lighting rules (docs/povray-3.7.md
// §2-§4). Immutable after construction and shared by all threads; per-sample state lives in
// a TraceContext owned by the caller.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/atmosphere.hpp"
#include "tracer/render/camera_rays.hpp"
#include "tracer/render/dispersion.hpp"
#include "tracer/render/interior_stack.hpp"
#include "tracer/render/radiosity.hpp"
#include "tracer/render/random.hpp"
#include "tracer/render/render_settings.hpp"
#include "tracer/render/renderer.hpp"
#include "tracer/texture/material.hpp"

namespace pov::trace {

class MediaSet;         // tracer/render/media.hpp
class ScenePhotons;     // tracer/render/photons.hpp
struct MediaSampler;
struct LayerLightTerms;  // tracer/render/lighting.cpp

// A traced colour: linear RGB plus the transmittance seen through it (alpha = 1 - transmit).
struct TraceColour {
    RGB rgb{0.0};
    double transmit = 0.0;
};

// Per-sample mutable state: ray counters of the tracing thread and the sample's own
// random stream (area-light jitter), seeded from the sample position.
struct TraceContext {
    RayCounts* counts = nullptr;
    Rng rng;
    // POV-Ray's ticket.alphaBackground: the background's filter/transmit count for the
    // colour (alpha output); cleared while tracing reflections.
    bool alpha_background = false;
    RadiosityRayState rad;  // radiosity bounce state (tracer/render/radiosity.hpp)
    // The wavelength band of a monochromatic ray (after a dispersive refraction; none: white).
    std::optional<SpectralBand> band;
    // Photons (photons.hpp): the light of the shadow rays being traced, and whether the lit
    // object ignores photons (`collect off`), for POV-Ray's photon shadow rule.
    const Light* photon_light = nullptr;
    bool lit_ignores_photons = false;
};

// A light with the values shading needs precomputed once.
struct PreparedLight {
    const Light* light = nullptr;
    Vec3 axis{0.0, 0.0, 1.0};  // normalize(point_at - location): spot axis, parallel direction
    double cos_radius = 0.0, cos_falloff = 0.0;
    // Neither a spotlight nor faded: its attenuation is exactly 1, so the shading point
    // sees l.color unchanged (decided once instead of per light and shading point).
    bool unattenuated = false;
    // Jittered area lights draw from the sample's random stream for every shadow test:
    // skipping a test would shift the later draws, so they are always tested.
    bool shadow_uses_rng = false;
    // Area lights without jitter or orient: the offset of every grid sample from the centre
    // (index u * size2 + v), the same values area_shadow would compute for each point.
    std::vector<Vec3> area_offsets;
    // projected_through: the object the light must pass (null: none).
    const RenderScene* projector = nullptr;
};

// Whether light `l` shines on an object with flags `f` (light_group: a group's lights light
// only its objects; the global lights light the rest and, with global_lights on, the
// group's objects too). `f` null: the ray met no object (media along it see the global
// lights only), as POV-Ray decides.
inline bool lights_object(const Light& l, const ObjectFlags* f) {
    if (!f) return l.group < 0;
    return l.group < 0 ? f->lit_by_global() : f->light_group == l.group;
}

// The area light's axes as sampled from a point whose direction to the light's centre is
// centre_dir: as given, or with `orient` turned to face the point, both of axis1's length.
void area_axes(const AreaLight& al, const Vec3& centre_dir, Vec3& axis1, Vec3& axis2);

// The offset from an area light's centre of grid sample (u, v) (POV-Ray's square grid, or
// its disc mapping for circular lights); ctx's random stream jitters it (ctx may be null
// without jitter).
Vec3 area_offset(const AreaLight& al, int n1, int n2, const Vec3& axis1, const Vec3& axis2, int u, int v,
                 TraceContext* ctx);

// Focal blur's sub-pixel grid (POV-Ray's TraceRayWithFocalBlur): the offset of sample cell
// (dxi, dyi), 0 <= dxi, dyi < kBlurSubGrid, from the pixel position: the cell centre plus
// POV-Ray's Jitter2d at that centre, minus half a cell.
inline constexpr int kBlurSubGrid = 16;
Vec2 blur_cell_offset(int dxi, int dyi);

class Integrator {
public:
    Integrator(const RenderScene& scene, const RenderSettings& settings);

    // Colour of one image-plane sample; x, y in POV-Ray pixel units (integers are pixel
    // centres, row 0 at the top). Handles focal blur. Deterministic in (x, y).
    // `rad`: the radiosity pretrace's state for this sample (null: the final render).
    TraceColour sample(double x, double y, RayCounts& counts, const RadiosityRayState* rad = nullptr) const;

    // Traces one ray (POV-Ray's TraceRay). `level` is the trace level of the ray's parent
    // (0 for camera rays); `continued` rays pass same-ior surfaces without a new level.
    // `max_depth` > 0 (a mesh_camera's maximum distance): nothing farther is hit.
    TraceColour trace(const Ray& ray, TraceContext& ctx, int level, double weight,
                      const InteriorStack& media, RayKind kind, bool continued,
                      double max_depth = 0.0) const;

    ~Integrator();
    const CameraRays& camera() const { return camera_; }
    const std::vector<PreparedLight>& lights() const { return lights_; }
    int max_trace_level() const { return max_trace_level_; }
    // Null unless the scene turns radiosity on; the pretrace fills its cache before the render.
    Radiosity* radiosity() const { return radiosity_.get(); }

private:
    // ---- participating media (tracer/render/media.cpp, docs/media.md) ----
    friend struct MediaSampler;
    std::unique_ptr<const MediaSet> media_set_;  // null: the scene has no media
    // projected_through objects of the lights, each as its own one-object scene
    std::vector<std::unique_ptr<Scene>> projector_scenes_;
    std::vector<std::unique_ptr<RenderScene>> projectors_;
    void init_media();
    // Interior media over (0, depth) of the ray (when it hit a surface there) and atmospheric
    // media, onto the colour seen at depth; POV-Ray's hollow rule decides whether they apply.
    // `hit_flags`: the flags of the surface the ray ends on (null: none), which decide the
    // lights that scatter in the media (light_group).
    void apply_media(const Ray& ray, double depth, bool hit, TraceColour& c, const InteriorStack& media,
                     TraceContext& ctx, const ObjectFlags* hit_flags = nullptr) const;
    // The transmittance of the media along a shadow ray's piece (t0, t1): interior media of
    // the solids around it and, if `atmosphere`, the atmospheric media.
    RGB media_shadow(const Ray& ray, double t0, double t1, bool interior, bool atmosphere,
                     TraceContext& ctx) const;
    // ---- end of media ----

    // ---- radiosity (tracer/render/radiosity.cpp, docs/radiosity.md) ----
    std::unique_ptr<Radiosity> radiosity_;  // null: radiosity off
    // Inside radiosity sample rays the radiosity adc_bailout applies.
    double bailout(const TraceContext& ctx) const {
        return ctx.rad.depth > 0 ? radiosity_->settings().adc_bailout : adc_bailout_;
    }
    // Media, fog and rainbow: not seen by radiosity sample rays unless `media on`.
    bool volume(const TraceContext& ctx) const { return ctx.rad.depth == 0 || radiosity_->volume(); }
    // ---- end of radiosity ----
    // ---- photons (tracer/render/photons.cpp, docs/photons.md) ----
    std::shared_ptr<const ScenePhotons> photons_;  // null: no photon map (shared_ptr: deleter kept where it is made)
    void init_photons();
public:
    const ScenePhotons* photons() const { return photons_.get(); }
private:

    struct LayerReflection {
        double weight = 0.0;
        RGB reflectivity{0.0};
        double exponent_inv = 1.0;  // POV-Ray's Reflect_Exp = 1 / exponent
        const Finish* finish = nullptr;
        Vec3 normal{0.0};  // the layer's (perturbed) normal
    };
    // The patterned textures above the one being shaded, outermost first (their pattern
    // warps turn the normals of the layers below).
    struct TextureWarps {
        std::array<const tex::PatternEval*, 8> pattern{};
        size_t count = 0;
    };

    TraceColour sample_pinhole(double x, double y, TraceContext& ctx) const;
    TraceColour sample_focal_blur(double x, double y, TraceContext& ctx) const;
    TraceColour sample_mesh_camera(double x, double y, TraceContext& ctx) const;
    InteriorStack media_at(const Vec3& p) const;

    TraceColour sky(const Vec3& dir, bool alpha_background) const;
    // Rainbow, (atmospheric media: hook), fog over the ray's segment [0, depth] (atmosphere.cpp).
    void compose_atmosphere(const Ray& ray, double depth, const InteriorStack& media, TraceContext& ctx,
                            TraceColour& c) const;
    TraceColour shade(const Ray& ray, const SurfaceHit& hit, TraceContext& ctx, int level,
                      double weight, const InteriorStack& media) const;
    // One texture's full result at the hit (lights, refraction, reflection), with `info`'s
    // texture: the hit's own, or one corner's of a vertex-coloured mesh face.
    TraceColour shade_surface(const Ray& ray, const SurfaceHit& hit, const SurfaceInfo& info,
                              TraceContext& ctx, int level, double weight,
                              const InteriorStack& media) const;
    TraceColour shade_texture(const Ray& ray, const SurfaceHit& hit, const SurfaceInfo& info,
                              const tex::TextureEval& texture, const Vec3& epoint, const Vec3& normal,
                              TextureWarps& warps, TraceContext& ctx, int level, double weight,
                              const InteriorStack& media) const;
    TraceColour refract(const Ray& ray, const SurfaceHit& hit, const Vec3& normal, const Vec3& raw_normal,
                        TraceContext& ctx, int level, double weight, const InteriorStack& media,
                        bool& total_internal_reflection) const;
    TraceColour refract_eta(const Ray& ray, const SurfaceHit& hit, const Vec3& normal, const Vec3& raw_normal,
                            TraceContext& ctx,
                            int level, double weight, const InteriorStack& media,
                            const InteriorStack& beyond, double eta, bool& total_internal_reflection) const;
    // `raw_normal`: the unperturbed normal facing the ray (keeps the ray above the surface).
    TraceColour reflect(const Ray& ray, const Vec3& point, const Vec3& normal, const Vec3& raw_normal,
                        TraceContext& ctx, int level, double weight, const InteriorStack& media) const;

    // Diffuse, phong and specular from every light for one texture layer.
    // `shadow_cache` holds per light the filtered light colour once tested (-1 = untested).
    RGB irid_factor(const Finish& fin, const Vec3& light_dir, const Vec3& eye_dir, const Vec3& normal,
                    const Vec3& point) const;
    RGB lights_for_layer(const Finish& finish, const Vec3& point, const Vec3& dir,
                         const Vec3& normal, const RGB& pigment, double attenuation,
                         const SurfaceInfo& info, const InteriorStack& media, TraceContext& ctx,
                         RGB* shadow_cache) const;
    // area_illumination: diffuse and highlights summed over the area light's lightlets.
    RGB full_area_light(const PreparedLight& pl, const LayerLightTerms& terms, const Vec3& d, const Vec3& centre_dir,
                        const RGB& lc, bool double_illuminate, bool highlights, size_t light_index,
                        TraceContext& ctx) const;
    // Direction and distance to a light (optionally to an offset point of an area light);
    // POV-Ray's ComputeOneWhiteLightRay.
    void light_ray(const PreparedLight& pl, const Vec3& point, const Vec3& offset, Vec3& dir,
                   double& depth) const;
    double light_attenuation(const PreparedLight& pl, const Vec3& dir, double depth, const Vec3& point) const;
    // The light colour after blockers between point and light (TraceShadowRay).
    RGB shadow_colour(const PreparedLight& pl, const Vec3& point, const Vec3& dir, double depth,
                      const RGB& colour, const InteriorStack& media, TraceContext& ctx) const;
    // `blocker`: this thread's cache of the light's last opaque blocker (see
    // RenderScene::shadow_hits).
    RGB point_shadow(const Vec3& point, const Vec3& dir, double depth, const RGB& colour,
                     const InteriorStack& media, TraceContext& ctx, int* blocker,
                     bool atmosphere = false, const RenderScene* projector = nullptr) const;
    // The fogs' attenuation of a shadow ray's piece (t0, t1) (media_attenuation lights).
    RGB shadow_fog(const Ray& ray, double t0, double t1) const;
    RGB area_shadow(const PreparedLight& pl, const Vec3& point, const Vec3& centre_dir,
                    const RGB& colour, const InteriorStack& media, TraceContext& ctx,
                    int* blocker) const;

    const RenderScene& scene_;
    const Scene& pov_;
    RenderSettings settings_;
    CameraRays camera_;
    std::shared_ptr<const AtmosphereEval> atmosphere_;  // sky_sphere, fog, rainbow
    bool atmosphere_after_ = false;                     // a fog or rainbow to compose after each ray's colour
    std::vector<PreparedLight> lights_;
    InteriorStack camera_media_;  // media containing the camera location
    // Solids reaching infinity (planes, unbounded CSG): POV-Ray lists their interiors
    // before every finite one when it finds the media around a ray origin.
    std::vector<char> unbounded_;
    // Focal blur: the sub-pixel offset of each cell of POV-Ray's 16 x 16 grid (index
    // dyi * 16 + dxi), its cell centre plus the jitter looked up there - a pure function of
    // the cell, so looked up once here instead of for every sample.
    std::array<Vec2, 256> blur_cell_offset_{};
    int max_trace_level_ = 5;
    double adc_bailout_ = 1.0 / 255.0;
    bool legacy_opacity_ = false;  // #version < 3.7 opacity formula
};

}  // namespace pov::trace
