// Light sources and shadows: POV-Ray 3.7's ComputeDiffuseLight, ComputeOneWhiteLightRay,
// Attenuate_Light, TraceShadowRay and the adaptive area-light recursion (docs/povray-3.7.md §3).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <vector>

#include "tracer/render/constants.hpp"
#include "tracer/render/fake_caustics.hpp"
#include "tracer/render/integrator.hpp"
#include "tracer/render/optics.hpp"
#include "tracer/render/photons.hpp"
#include "tracer/texture/noise.hpp"

namespace pov::trace {

namespace {

bool is_black(const RGB& c) {
    return std::abs(c.r) < kEpsilon && std::abs(c.g) < kEpsilon && std::abs(c.b) < kEpsilon;
}

// Whether phong or specular can add anything for this light (the tests of
// lights_for_layer's highlight terms, on the same values): phong's c = R.L > 0 (and above
// 0.0008 for phong_size >= 60, where POV-Ray adds 0 otherwise), specular's H.N / |H| > 0.
bool highlight_may_add(const Finish& fin, const Vec3& mirror, const Vec3& minus_d,
                       const Vec3& normal, const Vec3& ldir, bool highlights) {
    if (!highlights) return false;
    if (fin.phong > 0.0) {
        const double c = glm::dot(mirror, ldir);
        if (c > 0.0 && (fin.phong_size < 60.0 || c > 0.0008)) return true;
    }
    if (fin.specular > 0.0) {
        const Vec3 h = 0.5 * (minus_d + ldir);
        const double hl = glm::length(h);
        if (hl > 0.0 && glm::dot(h, normal) / hl > 0.0) return true;
    }
    return false;
}

// A number in [0, 1) from the bits of a point and a light index (crand's noise).
double crand_number(const Vec3& p, size_t light) {
    uint64_t h = 0x9E3779B97F4A7C15ull ^ light;
    for (int k = 0; k < 3; ++k) {
        uint64_t b;
        std::memcpy(&b, &p[k], sizeof b);
        h ^= b + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
        h *= 0xBF58476D1CE4E5B9ull;
        h ^= h >> 31;
    }
    return double(h >> 11) * (1.0 / 9007199254740992.0);
}

// Product over layers of (f C + t) (POV-Ray's ComputeShadowTexture); `caustics` fakes
// focusing with each layer's (perturbed) normal against the shadow ray (fake_caustics.hpp).
// A patterned texture blends its two neighbours' filters; the layers below it see their
// normals through its pattern warps, as in shading.
struct ShadowWarps {
    std::array<const tex::PatternEval*, 8> pattern{};
    size_t count = 0;
};

RGB shadow_filter(const tex::TextureEval& t, const Vec3& p_in, double caustics, const Vec3& raw_normal,
                  const Vec3& dir, ShadowWarps& warps) {
    const Vec3 p = t.uv ? tex::uv_point() : p_in;
    if (t.patterned()) {
        const Vec3 tp = t.pattern->warp(p);
        const bool pushed = warps.count < warps.pattern.size();
        if (pushed) warps.pattern[warps.count++] = t.pattern;
        RGB f(0.0);
        if (t.average) {
            RGB sum(0.0);
            float total = 0.0f;
            for (size_t i = 0; i < t.children.size(); ++i) {
                sum += shadow_filter(*t.children[i], tp, caustics, raw_normal, dir, warps) * t.values[i];
                total += float(t.values[i]);
            }
            f = sum / double(total);
        } else {
            const tex::MapPick m = tex::search_map(t.values, t.pattern->value(tp));
            f = shadow_filter(*t.children[size_t(m.cur)], tp, caustics, raw_normal, dir, warps);
            if (m.prev != m.cur)
                f = m.f * f + (1.0 - m.f) * shadow_filter(*t.children[size_t(m.prev)], tp, caustics, raw_normal, dir, warps);
        }
        if (pushed) --warps.count;
        return f;
    }
    RGB f(1.0);
    for (const tex::LayerEval& layer : t.layers) {
        const RGBFT c = layer.pigment->eval(p);
        f *= c.filter * c.rgb + RGB(c.transmit);
        if (caustics != 0.0) {
            Vec3 n = raw_normal;
            if (layer.normal) {
                for (size_t w = 0; w < warps.count; ++w) n = warps.pattern[w]->warp_normal(n, false);
                layer.normal->perturb(n, p);
                if (layer.normal->no_bump_scale) n = glm::normalize(n);
                for (size_t w = warps.count; w-- > 0;) n = warps.pattern[w]->unwarp_normal(n, false);
            }
            f *= fake_caustic_factor(glm::dot(n, dir), caustics);
        }
    }
    return f;
}

}  // namespace

void area_axes(const AreaLight& al, const Vec3& centre_dir, Vec3& axis1, Vec3& axis2) {
    axis1 = al.axis1;
    axis2 = al.axis2;
    if (!al.orient) return;
    // Turn the light to face the point; both axes take axis1's length (square light).
    const double len = glm::length(axis1);
    const Vec3 up = std::abs(std::abs(centre_dir.z) - 1.0) < 0.01 ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, 0.0, 1.0);
    axis1 = glm::normalize(glm::cross(centre_dir, up));
    axis2 = glm::normalize(glm::cross(centre_dir, axis1));
    axis1 *= len;
    axis2 *= len;
}

Vec3 area_offset(const AreaLight& al, int n1, int n2, const Vec3& axis1, const Vec3& axis2, int u, int v,
                 TraceContext* ctx) {
    double ju = u, jv = v;
    if (al.jitter) {
        ju += ctx->rng.next() - 0.5;
        jv += ctx->rng.next() - 0.5;
    }
    Vec3 offset(0.0);
    if (al.circular) {
        // Map the square grid onto a disc (POV-Ray's shell mapping).
        double cu = n1 > 1 ? ju / (n1 - 1) - 0.5 + 0.001 : 0.001;
        double cv = n2 > 1 ? jv / (n2 - 1) - 0.5 + 0.001 : 0.001;
        double scale = std::max(std::abs(cu), std::abs(cv)) / std::sqrt(cu * cu + cv * cv);
        offset = axis1 * (cu * scale) + axis2 * (cv * scale);
    } else {
        if (n1 > 1) offset += axis1 * (ju / double(n1 - 1) - 0.5);
        if (n2 > 1) offset += axis2 * (jv / double(n2 - 1) - 0.5);
    }
    return offset;
}

// Inlined into its callers in this file (it runs once per shadow ray); media.cpp calls it too.
void Integrator::light_ray(const PreparedLight& pl, const Vec3& point, const Vec3& offset,
                           Vec3& dir, double& depth) const {
    const Light& l = *pl.light;
    const Vec3 centre = l.location + offset;
    const Vec3 v = centre - point;
    depth = glm::length(v);
    dir = depth > 0.0 ? v / depth : pl.axis;
    if (l.parallel) {
        // Parallel light: constant direction; distance projected on it so shadows end at
        // the plane through the light.
        if (l.area) {
            const Vec3 v1 = glm::normalize(centre - l.point_at);
            depth *= glm::dot(v1, dir);
            dir = v1;
        } else {
            depth *= -glm::dot(pl.axis, dir);
            dir = -pl.axis;
        }
    }
}

double Integrator::light_attenuation(const PreparedLight& pl, const Vec3& dir,
                                     double depth, const Vec3& point) const {
    const Light& l = *pl.light;
    double a = 1.0;
    if (l.cylinder) {
        // Cylinder light (POV-Ray's Attenuate_Light): only on the lit side, within `falloff`
        // of the axis; (1 - r / falloff)^tightness, smoothed between radius and falloff.
        const Vec3 v1 = point - l.location;
        const double k = glm::dot(v1, pl.axis);
        if (!(k > 0.0)) return 0.0;
        a = cylinder_factor(glm::length(v1 - k * pl.axis), l.tightness, l.radius, l.falloff);
    } else if (l.spotlight) {
        const double cos_theta = depth > 0.0 ? -glm::dot(dir, pl.axis) : glm::dot(dir, pl.axis);
        a = spotlight_factor(cos_theta, l.tightness, pl.cos_radius, pl.cos_falloff);
    }
    if (a > 0.0) a *= light_fade(l, depth);
    return a;
}

// POV-Ray 3.7's ComputeIridColour (render/trace.cpp): the film thickness (jittered by a fixed
// turbulence when irid has one) gives a phase from the two angles of incidence, and each
// channel is scaled by 1 + amount * cos(phase / wavelength).
RGB Integrator::irid_factor(const Finish& fin, const Vec3& light_dir, const Vec3& eye_dir, const Vec3& normal,
                            const Vec3& point) const {
    double thickness = fin.irid_thickness;
    if (fin.irid_turbulence.x != 0.0) {
        double n = tex::turbulence(point, tex::Turbulence{5, 0.5, 2.0}, pov_.settings.noise_generator);
        n = 2.0 * n - 1.0;
        thickness *= 1.0 + n * fin.irid_turbulence.x;
    }
    const double interference = 2.0 * std::numbers::pi * thickness *
                                (std::abs(glm::dot(normal, light_dir)) + std::abs(glm::dot(normal, eye_dir)));
    const RGB& wl = pov_.settings.irid_wavelength;
    return RGB(1.0 + fin.irid * std::cos(interference / wl.r), 1.0 + fin.irid * std::cos(interference / wl.g),
               1.0 + fin.irid * std::cos(interference / wl.b));
}

// The per-direction terms of one light at a shading point (POV-Ray's ComputeDiffuseColour,
// ComputePhongColour and ComputeSpecularColour), for a whole light from its centre or for
// one lightlet of an area light with area_illumination: one code path for both. What does
// not depend on the light is computed once per layer (the mirror direction for phong, -D
// for specular's half vector, the specular exponent, the diffuse factors of both sides).
struct LayerLightTerms {
    const Finish& fin;
    const Vec3& point;
    const Vec3& normal;
    const RGB& pigment;
    bool phong, specular, phong_cutoff;
    Vec3 mirror{0.0}, minus_d{0.0};
    double specular_exponent, front_diffuse, back_diffuse;

    LayerLightTerms(const Finish& f, const Vec3& p, const Vec3& d, const Vec3& n, const RGB& pig, double attenuation)
        : fin(f), point(p), normal(n), pigment(pig), phong(f.phong > 0.0), specular(f.specular > 0.0),
          phong_cutoff(!(f.phong_size < 60.0)),  // POV-Ray drops c <= 0.0008 then
          specular_exponent(f.specular > 0.0 ? 1.0 / f.roughness : 0.0),
          front_diffuse(f.diffuse * attenuation), back_diffuse(f.diffuse_back * attenuation) {
        if (phong) mirror = d - 2.0 * glm::dot(d, normal) * normal;
        if (specular) minus_d = -d;
    }

    // Adds the light `lc` arriving from direction `ldir` (n_dot_l = N . ldir) to acc, in the
    // order diffuse, phong, specular. Highlights: not for shadowless (fill) lights, back-side
    // illumination nor radiosity sample rays (the caller decides).
    void add(const Vec3& ldir, const RGB& lc, double n_dot_l, bool backside, bool highlights, size_t light_index,
             RGB& acc) const {
        if ((backside ? fin.diffuse_back : fin.diffuse) > 0.0) {
            const double cos_in = std::abs(n_dot_l);
            double intensity = fin.brilliance != 1.0 ? std::pow(cos_in, fin.brilliance) : cos_in;
            intensity *= backside ? back_diffuse : front_diffuse;
            // crand: POV-Ray subtracts crand times a random number in [0, 1) from the diffuse
            // intensity (its sequence depends on the thread's render order, so it is not
            // reproduced; this one is a hash of the point and the light: deterministic).
            if (fin.crand > 0.0) intensity -= crand_number(point, light_index) * fin.crand;
            acc += intensity * pigment * lc;
        }
        if (!highlights) return;
        if (phong) {
            const double c = glm::dot(mirror, ldir);
            if (c > 0.0) {
                const double intensity = (!phong_cutoff || c > 0.0008) ? fin.phong * std::pow(c, fin.phong_size) : 0.0;
                const RGB cs = fin.metallic > 0.0 ? lc * metallic_tint(fin.metallic, n_dot_l, pigment) : lc;
                acc += intensity * cs;
            }
        }
        if (specular) {
            const Vec3 h = 0.5 * (minus_d + ldir);
            const double hl = glm::length(h);
            if (hl > 0.0) {
                const double c = glm::dot(h, normal) / hl;
                if (c > 0.0) {
                    const double intensity = fin.specular * std::pow(c, specular_exponent);
                    const RGB cs = fin.metallic > 0.0 ? lc * metallic_tint(fin.metallic, n_dot_l, pigment) : lc;
                    acc += intensity * cs;
                }
            }
        }
    }
};

RGB Integrator::lights_for_layer(const Finish& fin, const Vec3& point, const Vec3& d,
                                 const Vec3& normal, const RGB& pigment, double attenuation,
                                 const SurfaceInfo& info, const InteriorStack& media,
                                 TraceContext& ctx, RGB* shadow_cache) const {
    const LayerLightTerms terms(fin, point, d, normal, pigment, attenuation);
    const bool double_illuminate = info.flags.double_illuminate;
    // Whether the diffuse term can be non-zero (intensity * pigment * light is exactly 0
    // when the finish's diffuse, the opacity or the pigment is).
    const bool colour_adds = attenuation != 0.0 && pigment != RGB(0.0);
    const bool front_diffuse_adds = fin.diffuse > 0.0 && colour_adds;
    const bool back_diffuse_adds = fin.diffuse_back > 0.0 && colour_adds;
    RGB out(0.0);
    for (size_t i = 0; i < lights_.size(); ++i) {
        const PreparedLight& pl = lights_[i];
        const Light& l = *pl.light;
        if (!lights_object(l, &info.flags)) continue;  // light_group
        Vec3 ldir;
        double depth;
        light_ray(pl, point, Vec3(0.0), ldir, depth);
        // area_illumination: the cone, fade and side tests are made per lightlet below.
        // Radiosity sample rays see an area light as a point light at its centre (POV-Ray
        // clears its area-light quality flag for them), so they shade it as one too.
        const bool full_area = l.area && l.area_illumination && ctx.rad.depth == 0;
        // An unattenuated light's factor is exactly 1 (l.color * 1.0 == l.color).
        RGB lc = (pl.unattenuated || full_area) ? l.color : l.color * light_attenuation(pl, ldir, depth, point);
        if (is_black(lc)) continue;  // outside a spotlight cone: no shadow ray either

        const double n_dot_l = glm::dot(normal, ldir);
        bool backside = false;
        if (!double_illuminate && !full_area) {
            if (n_dot_l < kEpsilon) {
                if (fin.diffuse_back == 0.0) continue;
                backside = true;
            }
        }
        // Nor highlights for radiosity sample rays (POV-Ray: they would make the result splotchy).
        const bool highlights = !(l.shadowless || backside || ctx.rad.depth > 0);
        if (!l.shadowless || pl.projector) {
            // A light that adds exactly nothing here needs no shadow ray: no diffuse term
            // (finish, opacity or pigment zero: mirrors, clear glass) and highlights that
            // miss (the c values tested are the ones the terms below compute).
            if (!full_area && !(backside ? back_diffuse_adds : front_diffuse_adds) && !pl.shadow_uses_rng &&
                !highlight_may_add(fin, terms.mirror, terms.minus_d, normal, ldir, highlights))
                continue;
            // One shadow test per light and shading point, shared by all layers.
            if (shadow_cache[i].r < 0.0)
                shadow_cache[i] = shadow_colour(pl, point, ldir, depth, lc, media, ctx);
            lc = shadow_cache[i];
        }
        if (is_black(lc)) continue;
        if (full_area) {
            out += full_area_light(pl, terms, d, ldir, lc, double_illuminate, highlights, i, ctx);
            continue;
        }
        // irid tints this light's whole contribution: summed apart first (else summed in
        // place, in the order of the terms)
        if (fin.irid > 0.0) {
            RGB lo(0.0);
            terms.add(ldir, lc, n_dot_l, backside, highlights, i, lo);
            out += lo * irid_factor(fin, ldir, d, normal, point);
        } else {
            terms.add(ldir, lc, n_dot_l, backside, highlights, i, out);
        }
    }
    return out;
}

// POV-Ray's ComputeFullAreaDiffuseLight (area_illumination): the shadowed light colour is
// split over the n1 x n2 lightlets; each has its own direction, cone and fade attenuation,
// side test, and the same diffuse and highlight terms as a whole light (irid uses the
// centre's direction).
RGB Integrator::full_area_light(const PreparedLight& pl, const LayerLightTerms& terms, const Vec3& d,
                                const Vec3& centre_dir, const RGB& lc, bool double_illuminate, bool highlights,
                                size_t light_index, TraceContext& ctx) const {
    const Light& l = *pl.light;
    const AreaLight& al = l.area_light;
    const Finish& fin = terms.fin;
    const int n1 = std::max(1, al.size1), n2 = std::max(1, al.size2);
    Vec3 axis1, axis2;
    area_axes(al, centre_dir, axis1, axis2);
    const RGB part = lc / double(n1 * n2);
    RGB out(0.0);
    for (int v = 0; v < n2; ++v)
        for (int u = 0; u < n1; ++u) {
            const Vec3 offset = area_offset(al, n1, n2, axis1, axis2, u, v, al.jitter ? &ctx : nullptr);
            Vec3 dir;
            double depth;
            light_ray(pl, terms.point, offset, dir, depth);
            const RGB c = part * light_attenuation(pl, dir, depth, terms.point);
            const double cos_in = glm::dot(terms.normal, dir);
            bool backside = false;
            if (!double_illuminate && cos_in < kEpsilon) {
                if (fin.diffuse_back == 0.0) continue;
                backside = true;
            }
            RGB acc(0.0);
            terms.add(dir, c, cos_in, backside, highlights && !backside, light_index, acc);
            if (fin.irid > 0.0) acc *= irid_factor(fin, centre_dir, d, terms.normal, terms.point);
            out += acc;
        }
    return out;
}

RGB Integrator::shadow_colour(const PreparedLight& pl, const Vec3& point, const Vec3& dir,
                              double depth, const RGB& colour, const InteriorStack& media,
                              TraceContext& ctx) const {
    // Per thread and light: the solid that blocked this light's last shadow ray (shading
    // points next to each other are mostly shadowed by the same object). A stale entry
    // (another scene on this thread) costs one test, never a wrong answer: any opaque
    // solid crossing the segment blocks the light.
    ctx.photon_light = pl.light;  // photons: the shadow rule needs the light (point_shadow)
    thread_local std::vector<int> last_blocker;
    const size_t li = size_t(&pl - lights_.data());
    if (last_blocker.size() < lights_.size()) last_blocker.resize(lights_.size(), -1);
    int* blocker = li < last_blocker.size() ? &last_blocker[li] : nullptr;
    // Radiosity sample rays see area lights as point lights at their centre (POV-Ray).
    if (pl.light->area && ctx.rad.depth == 0) return area_shadow(pl, point, dir, colour, media, ctx, blocker);
    if (pl.projector && pl.light->shadowless) {  // a fill light projected through an object
        SurfaceHit h;
        if (!pl.projector->closest_hit(Ray{point, dir}, kMinIsectDepth, kMaxDistance, RayKind::Shadow, h) ||
            !(h.t < depth))
            return RGB(0.0);
        return colour;
    }
    return point_shadow(point, dir, depth, colour, media, ctx, blocker,
                        pl.light->media_interaction && pl.light->media_attenuation, pl.projector);
}

RGB Integrator::point_shadow(const Vec3& point, const Vec3& dir, double depth,
                             const RGB& colour, const InteriorStack& media,
                             TraceContext& ctx, int* blocker, bool atmosphere,
                             const RenderScene* projector) const {
    if (projector) {
        // projected_through (POV-Ray's TracePointLightShadowRay): no light unless the ray to
        // the light crosses the object; blockers count only up to 0.001 before that crossing.
        SurfaceHit h;
        if (!projector->closest_hit(Ray{point, dir}, kMinIsectDepth, kMaxDistance, RayKind::Shadow, h) ||
            !(h.t < depth))
            return RGB(0.0);
        depth = std::min(depth, h.t - 1e-3 + kShadowTolerance);
    }
    ++ctx.counts->shadow;
    const double tmax = depth - kShadowTolerance;
    if (!(tmax > kShadowTolerance)) return colour;
    struct Blocker {
        double t;
        RGB filter;
        uint64_t key;
        const Interior* interior;
    };
    std::array<Blocker, 16> small;
    std::vector<Blocker> big;
    size_t count = 0;
    Ray ray{point, dir};
    bool blocked = false;
    // Opaque solids end the query themselves (no hit is filled); the others come here.
    const bool clear = scene_.shadow_hits(ray, kShadowTolerance, tmax, [&](const SurfaceHit& h) {
        const SurfaceInfo& info = *h.info;
        if (photons_ && !ctx.lit_ignores_photons && ctx.photon_light &&
            ScenePhotons::blocks_shadow(info, *ctx.photon_light)) {
            blocked = true;  // photons carry the light through this target (photons.hpp)
            return false;
        }
        const bool leaving = glm::dot(h.normal, dir) > 0.0;
        const tex::TextureEval* tex = (leaving && info.interior_tex) ? info.interior_tex : info.tex;
        const double caustics = info.interior->caustics;
        const Vec3 raw_normal = leaving ? -h.normal : h.normal;
        const tex::ShadingContext sc{h.point, raw_normal, dir, h.uv};
        const tex::ShadingScope scope(&sc);
        ShadowWarps warps;
        const RGB f = shadow_filter(*tex, h.point, caustics, raw_normal, dir, warps);
        if (is_black(f)) {
            blocked = true;  // opaque blocker: the light is gone whatever else is in the way
            return false;
        }
        const Blocker b{h.t, f, medium_key(h.solid_id, info.interior), info.interior};
        if (count < small.size()) small[count] = b;
        else {
            if (big.empty()) big.assign(small.begin(), small.end());
            big.push_back(b);
        }
        ++count;
        return true;
    }, blocker);
    if (blocked || !clear) return RGB(0.0);
    // Fog dims the shadow rays of media_attenuation lights too (POV-Ray's ComputeShadowMedia).
    const bool fogged = atmosphere && atmosphere_->has_fog();
    if (count == 0 && !(atmosphere && (media_set_ || fogged))) return colour;
    Blocker* bs = big.empty() ? small.data() : big.data();
    // Fade needs the blockers in ray order, with the medium bookkeeping of POV-Ray's
    // shadow rays (start with the lit ray's media; toggle each blocker's medium).
    std::sort(bs, bs + count, [](const Blocker& a, const Blocker& b) { return a.t < b.t; });
    RGB c = colour;
    // Media along the shadow ray (media.cpp): interior media on each piece that ends at a
    // transparent blocker, atmospheric media (light media_attenuation) on every piece.
    const bool with_media = media_set_ != nullptr;
    if (!with_media && !fogged) {
        // Without media or a fading blocker the medium bookkeeping below only multiplies the
        // filters in ray order: do just that, without copying the media.
        bool fading = false;
        for (size_t i = 0; i < count; ++i) fading = fading || bs[i].interior->fade_power > 0.0;
        if (!fading) {
            for (size_t i = 0; i < count; ++i) c *= bs[i].filter;
            return c;
        }
    }
    InteriorStack inside = media;
    double prev_t = 0.0;
    for (size_t i = 0; i < count; ++i) {
        const Blocker& b = bs[i];
        if (with_media && !is_black(c)) c *= media_shadow(ray, prev_t, b.t, true, atmosphere, ctx);
        if (fogged && !is_black(c)) c *= shadow_fog(ray, prev_t, b.t);
        c *= b.filter;
        if (inside.contains(b.key)) {
            const Interior& in = *b.interior;
            if (in.fade_power > 0.0) c *= interior_fade(in, b.t - prev_t);
            inside.remove(b.key);
        } else {
            inside.push(b.key, b.interior);
        }
        prev_t = b.t;
    }
    if (with_media && atmosphere && !is_black(c)) c *= media_shadow(ray, prev_t, depth, false, true, ctx);
    if (fogged && !is_black(c)) c *= shadow_fog(ray, prev_t, depth);
    return c;
}

RGB Integrator::shadow_fog(const Ray& ray, double t0, double t1) const {
    if (!(t1 - t0 > kShadowTolerance)) return RGB(1.0);
    // Only where the piece is outside every non-hollow solid (POV-Ray's hollow ray test).
    const Vec3 mid = ray.origin + (0.5 * (t0 + t1)) * ray.dir;
    for (const auto& c : scene_.containing(mid))
        if (!c.info->flags.hollow) return RGB(1.0);
    RGB f(1.0);
    double transmit = 1.0;
    atmosphere_->fog(Ray{ray.origin + t0 * ray.dir, ray.dir}, t1 - t0, f, transmit, true);
    return f;
}

RGB Integrator::area_shadow(const PreparedLight& pl, const Vec3& point, const Vec3& centre_dir,
                            const RGB& colour, const InteriorStack& media,
                            TraceContext& ctx, int* blocker) const {
    const Light& l = *pl.light;
    const AreaLight& al = l.area_light;
    const int n1 = std::max(1, al.size1), n2 = std::max(1, al.size2);
    Vec3 axis1, axis2;
    area_axes(al, centre_dir, axis1, axis2);
    // Samples already taken, -1 = not yet (corners are shared between quadrants).
    std::array<RGB, 100> grid_small;
    std::vector<RGB> grid_big;
    RGB* grid = grid_small.data();
    const size_t cells = size_t(n1) * size_t(n2);
    if (cells > grid_small.size()) {
        grid_big.resize(cells);
        grid = grid_big.data();
    }
    std::fill(grid, grid + cells, RGB(-1.0));

    auto sample = [&](int u, int v) -> RGB {
        RGB& cell = grid[size_t(u) * n2 + v];
        if (cell.r >= 0.0) return cell;
        const Vec3 offset = pl.area_offsets.empty()
                                ? area_offset(al, n1, n2, axis1, axis2, u, v, &ctx)
                                : pl.area_offsets[size_t(u) * n2 + v];
        Vec3 dir;
        double depth;
        light_ray(pl, point, offset, dir, depth);
        cell = point_shadow(point, dir, depth, colour, media, ctx, blocker,
                            l.media_interaction && l.media_attenuation, pl.projector);
        return cell;
    };

    // Corners first; split into quadrants while below the adaptive level or while
    // neighbouring corners differ by more than 0.1.
    auto recurse = [&](auto&& self, int u1, int v1, int u2, int v2, int level) -> RGB {
        RGB s[4] = {sample(u1, v1), sample(u2, v1), sample(u1, v2), sample(u2, v2)};
        if ((u2 - u1 > 1) || (v2 - v1 > 1)) {
            if (level < al.adaptive || colour_distance(s[0], s[1]) > 0.1 ||
                colour_distance(s[1], s[3]) > 0.1 || colour_distance(s[3], s[2]) > 0.1 ||
                colour_distance(s[2], s[0]) > 0.1) {
                const int ul = int(std::floor((u1 + u2) / 2.0)), uh = int(std::ceil((u1 + u2) / 2.0));
                const int vl = int(std::floor((v1 + v2) / 2.0)), vh = int(std::ceil((v1 + v2) / 2.0));
                s[0] = self(self, u1, v1, ul, vl, level + 1);
                s[1] = self(self, uh, v1, u2, vl, level + 1);
                s[2] = self(self, u1, vh, ul, v2, level + 1);
                s[3] = self(self, uh, vh, u2, v2, level + 1);
            }
        }
        return (s[0] + s[1] + s[2] + s[3]) * 0.25;
    };
    return recurse(recurse, 0, 0, n1 - 1, n2 - 1, 0);
}

}  // namespace pov::trace
