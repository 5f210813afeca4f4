// Tracing and surface shading: POV-Ray 3.7's TraceRay, ComputeLightedTexture,
// ComputeRefraction and ComputeReflection (docs/povray-3.7.md §2-§4).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <new>

#include "tracer/render/constants.hpp"
#include "tracer/render/integrator.hpp"
#include "tracer/render/media.hpp"
#include "tracer/render/optics.hpp"
#include "tracer/render/photons.hpp"

namespace pov::trace {

Integrator::Integrator(const RenderScene& scene, const RenderSettings& settings)
    : scene_(scene),
      pov_(scene.scene()),
      settings_(settings),
      camera_(scene.scene().camera, settings.width, settings.height, scene.scene().settings.noise_generator),
      atmosphere_(std::make_shared<const AtmosphereEval>(scene.scene())) {
    atmosphere_after_ = atmosphere_->has_fog() || atmosphere_->has_rainbow();
    max_trace_level_ = pov_.settings.max_trace_level;
    adc_bailout_ = pov_.settings.adc_bailout;
    legacy_opacity_ = pov_.version < 3.7;
    for (const Light& l : pov_.lights) {
        PreparedLight pl;
        pl.light = &l;
        const Vec3 axis = l.point_at - l.location;
        const double len = glm::length(axis);
        pl.axis = len > 0.0 ? axis / len : Vec3(0.0, 0.0, 1.0);
        pl.cos_radius = std::cos(glm::radians(l.radius));
        pl.cos_falloff = std::cos(glm::radians(l.falloff));
        // light_attenuation's own tests: no cone factor, and light_fade returns 1.
        pl.unattenuated = !l.spotlight && !l.cylinder && !(l.fade_power > 0.0 && std::abs(l.fade_distance) > kEpsilon);
        pl.shadow_uses_rng = l.area && l.area_light.jitter;
        if (l.area && !l.area_light.jitter && !l.area_light.orient) {
            const AreaLight& al = l.area_light;
            const int n1 = std::max(1, al.size1), n2 = std::max(1, al.size2);
            if (size_t(n1) * size_t(n2) <= 4096)
                for (int u = 0; u < n1; ++u)
                    for (int v = 0; v < n2; ++v)
                        pl.area_offsets.push_back(area_offset(al, n1, n2, al.axis1, al.axis2, u, v, nullptr));
        }
        if (l.projected_through) {  // projected_through: a one-object scene to intersect
            auto sc = std::make_unique<Scene>();
            sc->objects.push_back(*l.projected_through);
            sc->settings = pov_.settings;
            sc->version = pov_.version;
            projectors_.push_back(std::make_unique<RenderScene>(*sc));
            projector_scenes_.push_back(std::move(sc));
            pl.projector = projectors_.back().get();
        }
        lights_.push_back(pl);
    }
    // A solid that contains a point this far out along an axis is unbounded (a plane, an
    // inverse or a difference from a plane): no finite scene object reaches 1e12.
    constexpr double kFar = 1e12;
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
            Vec3 far(0.0);
            far[axis] = sign * kFar;
            for (const auto& c : scene_.containing(far)) {
                if (c.solid_id < 0) continue;
                if (size_t(c.solid_id) >= unbounded_.size()) unbounded_.resize(size_t(c.solid_id) + 1, 0);
                unbounded_[size_t(c.solid_id)] = 1;
            }
        }
    camera_media_ = media_at(pov_.camera.location);
    init_media();  // participating media (media.cpp)
    if (pov_.settings.radiosity.enabled && settings_.quality >= 9)  // radiosity (radiosity.cpp)
        radiosity_ = std::make_unique<Radiosity>(pov_.settings.radiosity, pov_.camera.location,
                                                 pov_.settings.radiosity.default_importance,
                                                 settings_.radiosity_reference);
    init_photons();  // the photon map (photons.cpp)
    if (camera_.focal_blur())
        for (int dyi = 0; dyi < kBlurSubGrid; ++dyi)
            for (int dxi = 0; dxi < kBlurSubGrid; ++dxi)
                blur_cell_offset_[size_t(dyi * kBlurSubGrid + dxi)] = blur_cell_offset(dxi, dyi);
}

InteriorStack Integrator::media_at(const Vec3& p) const {
    InteriorStack s;
    // One entry per medium, as POV-Ray enters each containing object's interior once.
    // POV-Ray walks its bounding tree, whose root lists the infinite objects first: their
    // media are outermost, so a camera under water (a finite box) with a wall plane behind
    // it still leaves the water at the water's surface (and may reflect totally there).
    const auto found = scene_.containing(p);
    for (int pass = 0; pass < 2; ++pass)
        for (const auto& c : found) {
            const bool unbounded = c.solid_id >= 0 && size_t(c.solid_id) < unbounded_.size() &&
                                   unbounded_[size_t(c.solid_id)] != 0;
            if (unbounded != (pass == 0)) continue;
            const uint64_t key = medium_key(c.solid_id, c.info->interior);
            if (!s.contains(key)) s.push(key, c.info->interior, c.info->flags.hollow);
        }
    return s;
}

TraceColour Integrator::sky(const Vec3& dir, bool alpha_background) const {
    if (atmosphere_->has_sky_sphere()) {
        TraceColour c;
        atmosphere_->sky(dir, alpha_background, c.rgb, c.transmit);
        return c;
    }
    // #version >= 3.7: the background acts as a last uniform sky layer; without an alpha
    // channel its filter and transmit are ignored for the colour. The transmit is still
    // reported so the caller can form alpha.
    const RGBFT& bg = pov_.background;
    TraceColour c;
    const RGB filtered = bg.filter * bg.rgb + RGB(bg.transmit);
    c.transmit = glm::min(1.0, std::abs(grey(filtered)));
    c.rgb = alpha_background ? bg.rgb * bg.opacity() : bg.rgb;
    return c;
}

TraceColour Integrator::trace(const Ray& ray, TraceContext& ctx, int level, double weight,
                              const InteriorStack& media, RayKind kind, bool continued,
                              double max_depth) const {
    // A ray that runs out of trace levels or weight is black, not background.
    if (level >= max_trace_level_ || weight < bailout(ctx)) return {};
    if (!continued) ++level;
    SurfaceHit hit;
    const double far = max_depth >= kEpsilon ? max_depth : kMaxDistance;
    const bool found = scene_.closest_hit(ray, kMinIsectDepth, far, kind, hit);
    if (ctx.rad.gather) {  // a radiosity sample ray: its distance and the importance of its hit
        ctx.rad.gather = false;
        ctx.rad.hit_depth = found ? hit.t : std::numeric_limits<double>::infinity();
        ctx.rad.importance_found =
            found ? radiosity_->importance(hit.info->flags.radiosity_importance) : ctx.rad.importance_found;
        if (ctx.rad.importance_found < ctx.rad.importance_queried) return {};
    }
    TraceColour c = found ? shade(ray, hit, ctx, level, weight, media) : sky(ray.dir, ctx.alpha_background);
    const bool vol = volume(ctx);
    // ---- media: interior and atmospheric media along (origin, hit) (media.cpp) ----
    if (media_set_ && vol) apply_media(ray, hit.t, found, c, media, ctx, found && hit.info ? &hit.info->flags : nullptr);
    // The rest of the atmosphere between the ray's origin and what it sees (rainbow, fog).
    if (atmosphere_after_ && vol) compose_atmosphere(ray, found ? hit.t : kBoundHuge, media, ctx, c);
    return c;
}

TraceColour Integrator::shade(const Ray& ray, const SurfaceHit& hit, TraceContext& ctx,
                              int level, double weight, const InteriorStack& media) const {
    if (hit.corner_count == 0) return shade_surface(ray, hit, *hit.info, ctx, level, weight, media);
    // A face with three textures: POV-Ray 3.7 computes each corner texture's whole colour
    // (lights, reflection, refraction) and blends the results with the barycentric weights
    // (checked against POV-Ray: corners differing only in finish blend the finishes' results,
    // so it is not just the pigments that are interpolated). Corners sharing a texture are
    // shaded once.
    TraceColour result;
    for (int k = 0; k < 3; ++k) {
        double w = hit.corner_weight[k];
        bool seen = false;
        for (int j = 0; j < k; ++j) seen = seen || hit.corner_info[j] == hit.corner_info[k];
        if (seen) continue;
        for (int j = k + 1; j < 3; ++j)
            if (hit.corner_info[j] == hit.corner_info[k]) w += hit.corner_weight[j];
        if (w <= 0.0) continue;
        const TraceColour c = shade_surface(ray, hit, *hit.corner_info[k], ctx, level, weight, media);
        result.rgb += w * c.rgb;
        result.transmit += w * c.transmit;
    }
    return result;
}

TraceColour Integrator::shade_surface(const Ray& ray, const SurfaceHit& hit, const SurfaceInfo& info,
                                      TraceContext& ctx, int level, double weight,
                                      const InteriorStack& media) const {
    // Geometry gives normals pointing out of the solid; shading wants them facing the ray.
    const bool leaving = glm::dot(hit.normal, ray.dir) > 0.0;
    const Vec3 normal = leaving ? -hit.normal : hit.normal;
    const tex::TextureEval* texture = (leaving && info.interior_tex != nullptr) ? info.interior_tex : info.tex;
    TextureWarps warps;
    // slope, aoi and uv_mapping read the surface through the shading context
    const tex::ShadingContext sc{hit.point, normal, ray.dir, hit.uv};
    const tex::ShadingScope scope(&sc);
    return shade_texture(ray, hit, info, *texture, hit.point, normal, warps, ctx, level, weight, media);
}

// POV-Ray's ComputeOneTextureColour: a patterned texture (texture_map, checker of textures,
// ...) shades its two neighbouring textures fully and blends the results; the children see
// the point as this texture's pattern warped it, and their normals are warped through it.
TraceColour Integrator::shade_texture(const Ray& ray, const SurfaceHit& hit, const SurfaceInfo& info,
                                      const tex::TextureEval& texture, const Vec3& epoint_in,
                                      const Vec3& normal, TextureWarps& warps, TraceContext& ctx,
                                      int level, double weight, const InteriorStack& media) const {
    // POV-Ray's UV_MAP_PATTERN texture: shaded at <u, v, 0> instead of the surface point
    const Vec3 epoint = texture.uv ? tex::uv_point() : epoint_in;
    if (texture.patterned()) {
        const tex::PatternEval& pat = *texture.pattern;
        const Vec3 tp = pat.warp(epoint);
        if (texture.average) {  // POV-Ray's ComputeAverageTextureColours
            TraceColour sum;
            float total = 0.0f;
            const bool pushed = warps.count < warps.pattern.size();
            if (pushed) warps.pattern[warps.count++] = &pat;
            for (size_t i = 0; i < texture.children.size(); ++i) {
                const TraceColour c = shade_texture(ray, hit, info, *texture.children[i], tp, normal, warps,
                                                    ctx, level, weight, media);
                sum.rgb += c.rgb * texture.values[i];
                sum.transmit += c.transmit * texture.values[i];
                total += float(texture.values[i]);
            }
            if (pushed) --warps.count;
            sum.rgb /= double(total);
            sum.transmit /= double(total);
            return sum;
        }
        const tex::MapPick m = tex::search_map(texture.values, pat.value(tp));
        const bool pushed = warps.count < warps.pattern.size();
        if (pushed) warps.pattern[warps.count++] = &pat;
        TraceColour c = shade_texture(ray, hit, info, *texture.children[size_t(m.cur)], tp, normal, warps, ctx,
                                      level, weight, media);
        if (m.prev != m.cur) {
            const TraceColour c2 = shade_texture(ray, hit, info, *texture.children[size_t(m.prev)], tp, normal,
                                                 warps, ctx, level, weight, media);
            c.rgb = m.f * c.rgb + (1.0 - m.f) * c2.rgb;
            c.transmit = m.f * c.transmit + (1.0 - m.f) * c2.transmit;
        }
        if (pushed) --warps.count;
        return c;
    }

    const Vec3& d = ray.dir;
    const Vec3& p = hit.point;
    TraceColour result;
    RGB filter(1.0);  // accumulated filter of the layers above (filCol)
    double trans = 1.0;
    // Per-layer reflection data, constructed only for the layers reached: zeroing a whole
    // array of them on every shaded point was 16% of this function's time.
    constexpr size_t kInlineLayers = 16;
    alignas(LayerReflection) unsigned char refl_storage[kInlineLayers * sizeof(LayerReflection)];
    std::vector<LayerReflection> refl_big;
    LayerReflection* refl = reinterpret_cast<LayerReflection*>(refl_storage);
    if (texture.layers.size() > kInlineLayers) {
        refl_big.resize(texture.layers.size());
        refl = refl_big.data();
    }
    std::array<RGB, 16> cache_small;
    std::vector<RGB> cache_big;
    RGB* shadow_cache = cache_small.data();
    if (lights_.size() > cache_small.size()) {
        cache_big.resize(lights_.size());
        shadow_cache = cache_big.data();
    }
    for (size_t i = 0; i < lights_.size(); ++i) shadow_cache[i] = RGB(-1.0);

    const uint64_t key = medium_key(hit.solid_id, info.interior);
    // Radiosity replaces `ambient` (#version >= 3.7) by the gathered light times diffuse,
    // computed once per side for the first layer worth it (POV-Ray's ComputeLightedTexture).
    const bool rad_on = radiosity_ != nullptr;
    const bool rad_needed = rad_on && ctx.rad.depth < radiosity_->settings().recursion_limit;
    bool rad_done = false, rad_back_done = false;
    RGB rad_front(0.0), rad_back(0.0);
    const double bail = bailout(ctx);
    // Photons: gathered once for the point, for every layer (photons.cpp).
    const bool use_photons = photons_ && info.flags.photons.collect;
    PhotonGather photon_gather;
    ctx.lit_ignores_photons = !info.flags.photons.collect;
    size_t layer_count = 0;
    Vec3 top_normal = normal;
    for (const tex::LayerEval& layer : texture.layers) {
        if (!(trans > bail)) break;
        const Finish& fin = *layer.finish;
        // This layer's normal: perturbed in the pattern spaces of the textures above it.
        Vec3 lay_normal = normal;
        if (layer.normal) {
            for (size_t w = 0; w < warps.count; ++w) lay_normal = warps.pattern[w]->warp_normal(lay_normal, false);
            layer.normal->perturb(lay_normal, epoint);
            if (layer.normal->no_bump_scale) lay_normal = glm::normalize(lay_normal);
            for (size_t w = warps.count; w-- > 0;) lay_normal = warps.pattern[w]->unwarp_normal(lay_normal, false);
        }
        if (layer_count == 0) top_normal = lay_normal;
        const RGBFT c = layer.pigment->eval(epoint);
        const double cos_incidence = -glm::dot(d, lay_normal);

        // Reflectivity of this layer, kept for after the transmitted ray.
        LayerReflection& lr = *new (&refl[layer_count++]) LayerReflection;
        lr.weight = weight * trans;
        lr.finish = &fin;
        lr.normal = lay_normal;
        const Reflection& rf = fin.reflection;
        if (!rf.fresnel && rf.min == RGB(0.0) && rf.max == RGB(0.0) && rf.falloff == 1.0) {
            // No reflection: reflectivity() would give frac * 0 + (1 - frac) * 0 = 0 (or
            // min/max themselves, zero too), skipped below; conserve_energy's factor
            // min(1, 1 - 0) is 1 either way. The weight is never read then.
            lr.reflectivity = RGB(0.0);
        } else {
            lr.exponent_inv = rf.exponent != 0.0 ? 1.0 / rf.exponent : 1.0;
            double ior_ratio = 1.0;
            if (rf.fresnel) ior_ratio = media.fresnel_ratio(key, info.interior);
            lr.reflectivity = reflectivity(rf, cos_incidence, ior_ratio, lr.weight);
            if (rf.metallic != 0.0)
                lr.reflectivity *= metallic_tint(rf.metallic, cos_incidence, c.rgb);
        }

        // A transparent layer shows less of itself.
        const double att = legacy_opacity_ ? 1.0 - (c.filter * max3(c.rgb) + c.transmit)
                                           : c.opacity();
        RGB local = c.rgb * fin.emission * att;
        if (!rad_on || legacy_opacity_) local += c.rgb * fin.ambient * pov_.settings.ambient_light * att;
        if (rad_needed) {
            const double share = grey(filter * c.rgb) * att;
            if (!rad_done && share * fin.diffuse > bail) {
                rad_front = radiosity_->ambient(*this, p, normal, lay_normal, weight * share * fin.diffuse, ctx);
                rad_done = true;
            }
            local += c.rgb * rad_front * (att * fin.diffuse);
            if (fin.diffuse_back != 0.0) {
                if (!rad_back_done && share * fin.diffuse_back > bail) {
                    rad_back = radiosity_->ambient(*this, p, -normal, -lay_normal, weight * share * fin.diffuse_back, ctx);
                    rad_back_done = true;
                }
                local += c.rgb * rad_back * (att * fin.diffuse_back);
            }
        }
        // A pretrace camera ray only places radiosity samples: no direct light needed.
        const bool direct = !(ctx.rad.pretrace && ctx.rad.depth == 0);
        if (direct && (fin.diffuse != 0.0 || fin.diffuse_back != 0.0 || fin.specular != 0.0 ||
                       fin.phong != 0.0))
            local += lights_for_layer(fin, p, d, lay_normal, c.rgb, att, info, media, ctx,
                                      shadow_cache);
        if (use_photons)
            local += photons_->layer_light(fin, p, d, lay_normal, normal, c.rgb, att, info.flags.double_illuminate,
                                           photon_gather);
        result.rgb += local * filter;

        filter *= c.filter * c.rgb + RGB(c.transmit);
        if (fin.conserve_energy)
            filter *= glm::min(RGB(1.0), RGB(1.0) - lr.reflectivity);
        trans = glm::min(1.0, std::abs(grey(filter)));
    }

    // Light through the surface, filtered by all layers.
    bool tir = false;
    if (trans > bail) {
        const double w1 = max3(glm::abs(filter));
        const TraceColour t =
            refract(ray, hit, top_normal, normal, ctx, level, weight * w1, media, tir);
        // POV-Ray's Old_Refract (`refraction` of old finish syntax) scales it at every surface.
        RGB att(info.interior ? info.interior->refraction : 1.0);
        // Fade only on exit surfaces: the incoming ray travelled inside this interior.
        if (media.contains(key)) att *= interior_fade(*info.interior, hit.t);
        if (tir) {
            result.rgb += att * t.rgb;  // total internal reflection is not filtered
        } else {
            result.rgb += att * t.rgb * filter;
            result.transmit = grey(att) * t.transmit * trans;
        }
    }

    // Reflections of every layer; after total internal reflection the layers whose normal
    // is the top layer's are skipped (that reflection was the TIR ray).
    for (size_t i = 0; i < layer_count; ++i) {
        const LayerReflection& lr = refl[i];
        if (lr.reflectivity == RGB(0.0)) continue;
        if (tir && std::abs(top_normal.x - lr.normal.x) <= kEpsilon &&
            std::abs(top_normal.y - lr.normal.y) <= kEpsilon && std::abs(top_normal.z - lr.normal.z) <= kEpsilon)
            continue;
        TraceColour r = reflect(ray, p, lr.normal, normal, ctx, level, lr.weight, media);
        if (lr.finish->irid > 0.0)  // POV-Ray tints the reflected light by irid too
            r.rgb *= irid_factor(*lr.finish, reflection_direction(ray.dir, lr.normal, normal), ray.dir, lr.normal, p);
        if (lr.exponent_inv != 1.0)
            result.rgb += lr.reflectivity * glm::pow(r.rgb, RGB(lr.exponent_inv));
        else
            result.rgb += lr.reflectivity * r.rgb;
    }
    return result;
}

TraceColour Integrator::reflect(const Ray& ray, const Vec3& point, const Vec3& normal,
                                const Vec3& raw_normal, TraceContext& ctx, int level, double weight,
                                const InteriorStack& media) const {
    Ray r;
    r.origin = point;
    r.dir = reflection_direction(ray.dir, normal, raw_normal);
    ++ctx.counts->reflected;
    // Reflected rays never see the background's alpha (POV-Ray clears alphaBackground).
    const bool alpha = ctx.alpha_background;
    ctx.alpha_background = false;
    const TraceColour c = trace(r, ctx, level, weight, media, RayKind::Reflected, false);
    ctx.alpha_background = alpha;
    return c;
}

TraceColour Integrator::refract(const Ray& ray, const SurfaceHit& hit, const Vec3& normal,
                                const Vec3& raw_normal, TraceContext& ctx, int level, double weight,
                                const InteriorStack& media, bool& tir) const {
    InteriorStack beyond = media;
    const uint64_t key = medium_key(hit.solid_id, hit.info->interior);
    unsigned bands = 0;
    const double disp = dispersion_ratio(media, key, hit.info->interior, bands);  // dispersion.hpp
    const double eta = beyond.cross(key, hit.info->interior, hit.info->flags.hollow);
    const bool dispersive = std::abs(disp - 1.0) >= kEpsilon;
    Ray r;
    r.origin = hit.point;
    if (std::abs(eta - 1.0) < kEpsilon && !dispersive) {
        // Same ior on both sides: straight through, without a new trace level.
        r.dir = ray.dir;
        ++ctx.counts->refracted;
        return trace(r, ctx, level, weight, beyond, RayKind::Refracted, true);
    }
    if (dispersive && !ctx.band) {
        // White light splits into monochromatic rays (POV-Ray ignores their total internal
        // reflection flag, and the average has no transmittance).
        TraceColour sum;
        for (unsigned i = 0; i < bands; ++i) {
            ctx.band = SpectralBand::of(i, bands);
            bool band_tir = false;
            const TraceColour c = refract_eta(ray, hit, normal, raw_normal, ctx, level, weight, media, beyond,
                                              ctx.band->ior(eta, disp), band_tir);
            sum.rgb += c.rgb * ctx.band->hue();
        }
        ctx.band.reset();
        sum.rgb /= double(bands);
        return sum;
    }
    return refract_eta(ray, hit, normal, raw_normal, ctx, level, weight, media, beyond,
                       dispersive ? ctx.band->ior(eta, disp) : eta, tir);
}

TraceColour Integrator::refract_eta(const Ray& ray, const SurfaceHit& hit, const Vec3& normal,
                                    const Vec3& raw_normal, TraceContext& ctx, int level, double weight, const InteriorStack& media,
                                    const InteriorStack& beyond, double eta, bool& tir) const {
    Ray r;
    r.origin = hit.point;
    if (!refract_direction(ray.dir, normal, eta, r.dir)) {
        // Total internal reflection: traced with the media of the incoming ray, kept above
        // the surface with the unperturbed normal as POV-Ray does.
        tir = true;
        return reflect(ray, hit.point, normal, raw_normal, ctx, level, weight, media);
    }
    ++ctx.counts->refracted;
    return trace(r, ctx, level, weight, beyond, RayKind::Refracted, false);
}

}  // namespace pov::trace
