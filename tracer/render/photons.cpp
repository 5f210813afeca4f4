// Surface photon mapping (docs/photons.md): shooting, the kd-tree and the gather.
#include "tracer/render/photons.hpp"

#include <iostream>
#include <stdexcept>

#include "tracer/render/photon_file.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <thread>

#include "tracer/render/constants.hpp"
#include "tracer/render/dispersion.hpp"
#include "tracer/render/interior_stack.hpp"
#include "tracer/render/optics.hpp"
#include "tracer/render/random.hpp"
#include "tracer/texture/material.hpp"
#include "tracer/texture/pattern_eval.hpp"

namespace pov::trace {

namespace {

constexpr double kPi = std::numbers::pi;

double max3v(const RGB& c) { return std::max(c.r, std::max(c.g, c.b)); }

// Rotation of v about the unit axis a by angle t (right-handed).
Vec3 rotate_about(const Vec3& v, const Vec3& a, double t) {
    const double c = std::cos(t), s = std::sin(t);
    return v * c + glm::cross(a, v) * s + a * (glm::dot(a, v) * (1.0 - c));
}

bool merged_on(PhotonSwitch light, PhotonSwitch obj) {
    return (light == PhotonSwitch::On || obj == PhotonSwitch::On) &&
           !(light == PhotonSwitch::Off || obj == PhotonSwitch::Off);
}

// POV-Ray's per-surface test: the object's `on` unless the light says off, or the light's
// `on` unless the object says off.
bool surface_on(PhotonSwitch obj, PhotonSwitch light) {
    return (obj == PhotonSwitch::On && light != PhotonSwitch::Off) ||
           (obj != PhotonSwitch::Off && light == PhotonSwitch::On);
}

// A photon target (top-level object or CSG child) with its resolved flags and world bounds.
struct Target {
    const Object* object = nullptr;
    ObjectPhotons flags;
    Vec3 lo{0.0}, hi{0.0};
};

ObjectPhotons promote(const ObjectPhotons& child, const ObjectPhotons& parent) {
    ObjectPhotons r = child;
    if (parent.target) {
        r.target = true;
        r.spacing_mult = parent.spacing_mult;
    }
    if (parent.pass_through) r.pass_through = true;
    if (parent.refraction != PhotonSwitch::Unset) r.refraction = parent.refraction;
    if (parent.reflection != PhotonSwitch::Unset) r.reflection = parent.reflection;
    if (!parent.collect) r.collect = false;
    return r;
}

// POV-Ray's SearchThroughObjects: a target ends the search down its tree; other CSG is
// searched inside. Bounds come from a one-object render scene of the target.
void find_targets(const Scene& scene, const Object& o, const Transform& parent_world, const ObjectPhotons& parent,
                  std::vector<Target>& out) {
    const Transform world = o.transform.then(parent_world);
    const ObjectPhotons flags = promote(o.flags.photons, parent);
    if (flags.target) {
        Scene one;
        one.settings = scene.settings;
        one.version = scene.version;
        Object copy = o;
        copy.transform = world;
        one.objects.push_back(std::move(copy));
        RenderScene rs(one);
        Target t;
        t.object = &o;
        t.flags = flags;
        if (rs.bounds(t.lo, t.hi)) out.push_back(t);
        return;
    }
    if (const auto* csg = std::get_if<Csg>(&o.geometry))
        for (const Object& c : csg->children) find_targets(scene, c, world, flags, out);
}

// One light and one target: POV-Ray's LightTargetCombo with its shooting frame.
struct Unit {
    const Light* light = nullptr;
    const Target* target = nullptr;
    Vec3 ctr{0.0}, toctr{0.0}, up{0.0}, left{0.0};
    double dist = 0.0, rad = 0.0;
    double spread = 0.0, dtheta = 0.0, maxtheta = 0.0;
    Vec3 light_dir{0.0, 0.0, 1.0};  // spot axis / parallel direction
};

void frame_from(Unit& u, const Vec3& origin) {
    u.toctr = u.ctr - origin;
    u.dist = glm::length(u.toctr);
    u.toctr = u.dist > 0.0 ? u.toctr / u.dist : Vec3(0.0, 0.0, 1.0);
    u.up = std::abs(std::abs(u.toctr.z) - 1.0) < 0.1 ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, 0.0, 1.0);
    const Vec3 base = u.light->parallel ? u.light_dir : u.toctr;
    const Vec3 l = glm::cross(base, u.up);
    u.left = glm::length(l) > 0.0 ? glm::normalize(l) : Vec3(0.0, 1.0, 0.0);
}

bool unit_for(const Light& light, const Target& t, double separation, Unit& u) {
    const bool rfr = merged_on(light.photons.refraction, t.flags.refraction);
    const bool rfl = merged_on(light.photons.reflection, t.flags.reflection);
    if (!rfr && !rfl) return false;
    u.light = &light;
    u.target = &t;
    const Vec3 axis = light.point_at - light.location;
    u.light_dir = glm::length(axis) > 0.0 ? glm::normalize(axis) : Vec3(0.0, 0.0, 1.0);
    u.ctr = (t.lo + t.hi) * 0.5;
    u.rad = glm::length(u.ctr - t.lo);
    frame_from(u, light.location);
    u.spread = t.flags.spacing_mult * separation;
    if (!light.parallel) u.spread /= u.dist;
    const bool area = light.area && light.photons.area_light;
    if (area) u.spread *= std::sqrt(double(std::max(1, light.area_light.size1) * std::max(1, light.area_light.size2)));
    u.dtheta = light.parallel ? u.spread : std::atan(u.spread);
    if (!(u.spread > 0.0)) return false;
    if (light.parallel) u.maxtheta = u.rad;
    else if (u.dist >= u.rad) u.maxtheta = std::asin(u.rad / u.dist);
    else {
        u.maxtheta = kPi;
        if (std::abs(u.dist) < kEpsilon) {
            u.up = Vec3(1.0, 0.0, 0.0);
            u.left = Vec3(0.0, 1.0, 0.0);
            u.toctr = Vec3(0.0, 0.0, 1.0);
        }
        u.dist = u.rad;
    }
    return true;
}

// POV-Ray's photon count estimate for `count`: the photons the target's disc would take
// at separation 1, scaled by the expected bounce factors.
double estimate_photons(const Light& light, const Target& t, double separation) {
    const bool rfr = merged_on(light.photons.refraction, t.flags.refraction);
    const bool rfl = merged_on(light.photons.reflection, t.flags.reflection);
    if (!rfr && !rfl) return 0.0;
    const Vec3 ctr = (t.lo + t.hi) * 0.5;
    const double rad = glm::length(ctr - t.lo);
    double x = rad / (t.flags.spacing_mult * separation);
    x = x * x * kPi;
    if (rfr && rfl) x *= 1.5;
    if (t.flags.collect && rfr) x *= rfl ? 3.0 : 2.0;
    return x * 0.5;
}

// The state of one photon's path (POV-Ray's per-thread photon variables).
struct Shooter {
    const RenderScene& scene;
    const Unit& unit;
    int max_level;
    double adc;
    std::vector<Photon>& out;
    bool pass_prev = true, pass_this = false;
    bool hit_target = false;
    double depth = 0.0;  // distance travelled from the light
    RGB gfilcol{1.0};    // POV-Ray's thread-global filter of the last refraction
    std::optional<SpectralBand> band;

    Shooter(const RenderScene& s, const Unit& u, int level, double bailout, std::vector<Photon>& o)
        : scene(s), unit(u), max_level(level), adc(bailout), out(o) {}

    void store(const Vec3& point, const Vec3& origin, const RGB& colour) {
        const Light& l = *unit.light;
        RGB c = colour * (light_fade(l, depth) * unit.spread * unit.spread);
        if (!l.parallel) c *= depth * depth;
        Photon p;
        for (int k = 0; k < 3; ++k) {
            p.pos[k] = float(point[k]);
            p.colour[k] = float(c[k]);
        }
        const Vec3 d = origin - point;
        const double len = glm::length(d);
        photon_angles(len > 0.0 ? d / len : Vec3(0.0, 1.0, 0.0), p.theta, p.phi);
        out.push_back(p);
    }

    // POV-Ray's photon rays skip no_shadow objects, no_image ones until the path has been
    // reflected (they count as image rays), no_reflection ones after.
    bool find(const Ray& ray, bool reflected, SurfaceHit& hit) const {
        double t0 = kMinIsectDepth;
        for (int guard = 0; guard < 64; ++guard) {
            if (!scene.closest_hit(ray, t0, kMaxDistance, RayKind::Refracted, hit)) return false;
            const ObjectFlags& f = hit.info->flags;
            if (!f.no_shadow && !(reflected ? f.no_reflection : f.no_image)) return true;
            t0 = hit.t;
        }
        return false;
    }

    void trace(const Ray& ray, RGB colour, double weight, const InteriorStack& media, int level,
               bool reflected = false) {
        if (level >= max_level || weight < adc) return;
        ++level;
        SurfaceHit hit;
        if (!find(ray, reflected, hit)) return;
        const bool old = pass_prev;
        pass_prev = pass_this;
        pass_this = false;
        if (level == 1 || pass_prev) {
            const ObjectPhotons& f = hit.info->flags.photons;
            const bool stop = f.target ? (hit.info->photon_target != unit.target->object && !f.pass_through)
                                       : !f.pass_through;
            if (f.target && hit.info->photon_target == unit.target->object) hit_target = true;
            else if (f.pass_through) pass_this = true;
            if (stop) {
                pass_this = pass_prev;
                pass_prev = old;
                return;
            }
        }
        surface(ray, hit, colour, weight, media, level, reflected);
        pass_this = pass_prev;
        pass_prev = old;
    }

    void surface(const Ray& ray, const SurfaceHit& hit, RGB colour, double weight, const InteriorStack& media,
                 int level, bool reflected) {
        const SurfaceInfo& info = *hit.info;
        const Interior& in = *info.interior;
        const uint64_t key = medium_key(hit.solid_id, info.interior);
        const bool leaving = glm::dot(hit.normal, ray.dir) > 0.0;
        const Vec3 raw = leaving ? -hit.normal : hit.normal;
        RGB att(in.refraction);
        if (media.contains(key) && in.fade_power > 0.0 && std::abs(in.fade_distance) > kEpsilon)
            att *= interior_fade(in, hit.t);
        colour *= att;
        depth += hit.t;
        if (level > 1 && !pass_prev && info.flags.photons.collect) store(hit.point, ray.origin, colour);

        // The texture: a patterned one follows its stronger neighbour (docs/photons.md).
        const tex::ShadingContext sc{hit.point, raw, ray.dir, hit.uv};
        const tex::ShadingScope scope(&sc);
        const tex::TextureEval* t = (leaving && info.interior_tex) ? info.interior_tex : info.tex;
        Vec3 p = hit.point;
        while (t->patterned()) {
            if (t->uv) p = tex::uv_point();
            p = t->pattern->warp(p);
            if (t->average) {
                t = t->children.front();
                continue;
            }
            const tex::MapPick m = tex::search_map(t->values, t->pattern->value(p));
            t = t->children[size_t(m.f >= 0.5 ? m.cur : m.prev)];
        }
        if (t->uv) p = tex::uv_point();

        struct LayerRefl {
            double weight;
            RGB reflec;
            double exponent_inv;
            Vec3 normal;
        };
        std::vector<LayerRefl> refl;
        RGB filcol(1.0);
        double trans = 1.0;
        Vec3 top = raw, lay = raw;
        for (const tex::LayerEval& layer : t->layers) {
            if (!(trans > adc)) break;
            lay = raw;
            if (layer.normal) {
                layer.normal->perturb(lay, p);
                if (layer.normal->no_bump_scale) lay = glm::normalize(lay);
            }
            if (refl.empty()) top = lay;
            const RGBFT c = layer.pigment->eval(p);
            const Finish& fin = *layer.finish;
            LayerRefl lr{weight * trans, RGB(0.0), 1.0, lay};
            const double cos_in = -glm::dot(ray.dir, lay);
            const Reflection& rf = fin.reflection;
            lr.exponent_inv = rf.exponent != 0.0 ? 1.0 / rf.exponent : 1.0;
            const double ior_ratio = rf.fresnel ? media.fresnel_ratio(key, info.interior) : 1.0;
            lr.reflec = reflectivity(rf, cos_in, ior_ratio, lr.weight);
            if (rf.metallic != 0.0) lr.reflec *= metallic_tint(rf.metallic, cos_in, c.rgb);
            filcol *= c.filter * c.rgb + RGB(c.transmit);
            if (fin.conserve_energy) filcol *= glm::min(RGB(1.0), RGB(1.0) - lr.reflec);
            trans = std::min(1.0, std::abs(grey(filcol)));
            refl.push_back(lr);
        }

        if (pass_this) {
            // Through a pass_through object: filtered, straight on.
            const double w1 = std::max(max3v(filcol), 0.0);
            InteriorStack next = media;
            if (!next.remove(key)) next.push(key, info.interior, info.flags.hollow);
            trace(Ray{hit.point, ray.dir}, colour * filcol, weight * w1, next, level, reflected);
            return;  // (POV-Ray leaves the depth travelled here counted)
        }

        const Light& l = *unit.light;
        const ObjectPhotons& f = info.flags.photons;
        bool tir = false;
        if (surface_on(f.refraction, l.photons.refraction) && trans > adc) {
            gfilcol = filcol;
            tir = refract(ray, hit, top, raw, colour, weight * std::max(max3v(filcol), 0.0), media, level, reflected);
        }
        if (surface_on(f.reflection, l.photons.reflection)) {
            for (const LayerRefl& lr : refl) {
                if (tir && std::abs(top.x - lr.normal.x) <= kEpsilon && std::abs(top.y - lr.normal.y) <= kEpsilon &&
                    std::abs(top.z - lr.normal.z) <= kEpsilon)
                    continue;
                if (lr.reflec == RGB(0.0)) continue;
                const RGB c = lr.exponent_inv != 1.0 ? lr.reflec * glm::pow(colour, RGB(lr.exponent_inv))
                                                     : lr.reflec * colour;
                // POV-Ray reflects every layer about the last layer's normal.
                trace(Ray{hit.point, reflection_direction(ray.dir, lay, raw)}, c, lr.weight * max3v(lr.reflec), media, level,
                      true);
            }
        }
        depth -= hit.t;
    }

    bool refract_eta(const Ray& ray, const SurfaceHit& hit, const Vec3& normal, const Vec3& raw, const RGB& colour,
                     double weight, const InteriorStack& media, const InteriorStack& beyond, double eta, int level,
                     bool reflected) {
        Vec3 dir;
        if (!refract_direction(ray.dir, glm::dot(ray.dir, normal) <= 0.0 ? normal : -normal, eta, dir)) {
            trace(Ray{hit.point, reflection_direction(ray.dir, normal, raw)}, colour, weight, media, level, true);
            return true;
        }
        trace(Ray{hit.point, dir}, colour * gfilcol, weight, beyond, level, reflected);
        return false;
    }

    bool refract(const Ray& ray, const SurfaceHit& hit, const Vec3& normal, const Vec3& raw, const RGB& colour,
                 double weight, const InteriorStack& media, int level, bool reflected) {
        const uint64_t key = medium_key(hit.solid_id, hit.info->interior);
        unsigned bands = 0;
        const double disp = dispersion_ratio(media, key, hit.info->interior, bands);
        InteriorStack beyond = media;
        const double eta = beyond.cross(key, hit.info->interior, hit.info->flags.hollow);
        const bool dispersive = std::abs(disp - 1.0) >= kEpsilon;
        if (std::abs(eta - 1.0) < kEpsilon && !dispersive) {
            trace(Ray{hit.point, ray.dir}, colour * gfilcol, weight, beyond, level, reflected);
            return false;
        }
        if (!dispersive) return refract_eta(ray, hit, normal, raw, colour, weight, media, beyond, eta, level, reflected);
        if (band)
            return refract_eta(ray, hit, normal, raw, colour, weight, media, beyond, band->ior(eta, disp), level,
                               reflected);
        for (unsigned i = 0; i < bands; ++i) {
            band = SpectralBand::of(i, bands);
            const RGB c = colour * band->hue() / double(bands);
            refract_eta(ray, hit, normal, raw, c, weight, media, beyond, band->ior(eta, disp), level, reflected);
        }
        band.reset();
        return false;
    }
};

InteriorStack interiors_at(const RenderScene& scene, const Vec3& p) {
    InteriorStack s;
    for (const auto& c : scene.containing(p)) {
        const uint64_t key = medium_key(c.solid_id, c.info->interior);
        if (!s.contains(key)) s.push(key, c.info->interior, c.info->flags.hollow);
    }
    return s;
}

// POV-Ray's ShootPhotonsAtObject: a spiral of directions over the cone (or, for parallel
// lights, the disc) that holds the target's bounding sphere.
void shoot_unit(const RenderScene& scene, const PhotonSettings& ps, int max_level, double adc, const Unit& unit0,
                uint64_t seed, std::vector<Photon>& out, size_t& shot) {
    Rng rng(seed);
    const Light& l = *unit0.light;
    const bool area = l.area && l.photons.area_light && !l.parallel;
    const int xs = area ? std::max(1, l.area_light.size1) : 1, ys = area ? std::max(1, l.area_light.size2) : 1;
    bool hit_once = false;
    const double cos_radius = std::cos(glm::radians(l.radius)), cos_falloff = std::cos(glm::radians(l.falloff));
    for (double theta = 0.0; theta < unit0.maxtheta; theta += unit0.dtheta) {
        bool hit_this = false;
        double dphi;
        if (theta < kEpsilon) dphi = 2.0 * kPi;
        else dphi = l.parallel ? unit0.dtheta / theta : unit0.dtheta / std::sin(theta);
        const double minphi = -kPi + dphi * rng.next() * 0.5;
        const double maxphi = kPi - dphi / 2.0 + (minphi + kPi);
        for (double phi = minphi; phi < maxphi; phi += dphi) {
            const double jphi = phi + dphi * (rng.next() - 0.5) * ps.jitter;
            const double jtheta = theta + unit0.dtheta * (rng.next() - 0.5) * ps.jitter;
            for (int ax = 0; ax < xs; ++ax)
                for (int ay = 0; ay < ys; ++ay) {
                    Unit u = unit0;
                    Ray ray;
                    ray.origin = l.location;
                    if (area) {
                        const AreaLight& al = l.area_light;
                        if (al.size1 > 1) ray.origin += al.axis1 * (double(ax) / double(al.size1 - 1) - 0.5);
                        if (al.size2 > 1) ray.origin += al.axis2 * (double(ay) / double(al.size2 - 1) - 0.5);
                        frame_from(u, ray.origin);
                    }
                    double from_axis = 0.0;
                    if (l.parallel) {
                        ray.dir = u.light_dir;
                        const double a = glm::dot(ray.dir, u.toctr);
                        ray.origin = u.ctr + ray.dir * (-a * u.dist);
                        ray.origin += rotate_about(u.left * jtheta, u.light_dir, jphi);
                        if (l.cylinder) from_axis = glm::length(ray.origin - l.location);
                    } else {
                        const double st = std::sin(jtheta), ct = std::cos(jtheta);
                        const Vec3 v = -st * u.left + ct * u.toctr;
                        ray.dir = glm::normalize(rotate_about(v, u.toctr, jphi));
                    }
                    double att = 1.0;
                    if (l.spotlight) {
                        att = spotlight_factor(glm::dot(ray.dir, u.light_dir), l.tightness, cos_radius, cos_falloff);
                    } else if (l.cylinder) {
                        att = glm::dot(ray.dir, u.light_dir) > 0.0
                                  ? cylinder_factor(from_axis, l.tightness, l.radius, l.falloff)
                                  : 0.0;
                    }
                    ++shot;
                    att /= double(xs * ys);
                    if (att < 0.00001) continue;
                    Shooter s(scene, u, max_level, adc, out);
                    s.trace(ray, l.color * att, 1.0, interiors_at(scene, ray.origin), 0);
                    hit_this = hit_this || s.hit_target;
                }
        }
        if (hit_this) hit_once = true;
        if (hit_once && !hit_this && theta > ps.autostop * unit0.maxtheta) break;
    }
}

}  // namespace

// ---- photon directions ----

Vec3 photon_direction(signed char theta, signed char phi) {
    const double t = double(theta) * kPi / 127.0, p = double(phi) * kPi / 127.0;
    const double ct = std::cos(t);
    return Vec3(ct * std::cos(p), std::sin(t), ct * std::sin(p));
}

void photon_angles(const Vec3& d, signed char& theta, signed char& phi) {
    const double len = std::sqrt(d.x * d.x + d.z * d.z);
    double p = len > 0.0 ? std::acos(std::clamp(d.x / len, -1.0, 1.0)) : 0.0;
    if (d.z < 0.0) p = -p;
    double t = std::acos(std::clamp(len, 0.0, 1.0));
    if (d.y < 0.0) t = -t;
    theta = static_cast<signed char>(t * 127.0 / kPi);
    phi = static_cast<signed char>(p * 127.0 / kPi);
}

// ---- the kd-tree ----

void PhotonMap::build(std::vector<Photon> photons) {
    photons_ = std::move(photons);
    if (!photons_.empty()) build_range(0, int(photons_.size()) - 1);
}

void PhotonMap::build_range(int start, int end) {
    if (start > end) return;
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (int i = start; i <= end; ++i)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], photons_[size_t(i)].pos[k]);
            hi[k] = std::max(hi[k], photons_[size_t(i)].pos[k]);
        }
    int axis = 0;
    for (int k = 1; k < 3; ++k)
        if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
    const int mid = (start + end) / 2;
    std::nth_element(photons_.begin() + start, photons_.begin() + mid, photons_.begin() + end + 1,
                     [axis](const Photon& a, const Photon& b) { return a.pos[axis] < b.pos[axis]; });
    photons_[size_t(mid)].axis = static_cast<unsigned char>(axis);
    build_range(start, mid - 1);
    build_range(mid + 1, end);
}

struct GatherQuery {
    Vec3 p;
    const Vec3* normal;
    bool flatten;
    int max_count;
    double dmax;   // squared radius in use
    double rmax;   // its square root
    PhotonGather* out;
    bool overflow = false;  // more than max_count photons were in range
};

void PhotonMap::gather_range(int start, int end, GatherQuery& q) const {
    if (start > end) return;
    const int mid = (start + end) / 2;
    const Photon& ph = photons_[size_t(mid)];
    const int axis = ph.axis;
    const Vec3 d(double(ph.pos[0]) - q.p.x, double(ph.pos[1]) - q.p.y, double(ph.pos[2]) - q.p.z);
    double dist = d.x * d.x + d.y * d.y + d.z * d.z;
    if (dist < q.dmax) {
        if (q.flatten && q.normal) dist += std::abs(glm::dot(*q.normal, d)) * dist * 16.0;
        if (dist < q.dmax) {
            auto& ds = q.out->dist2;
            auto& ps = q.out->photons;
            if (int(ds.size()) < q.max_count) {
                ds.push_back(dist);
                ps.push_back(&ph);
                // sift up (a max-heap on distance, photons alongside)
                size_t k = ds.size() - 1;
                while (k > 0) {
                    const size_t parent = (k - 1) / 2;
                    if (!(ds[parent] < ds[k])) break;
                    std::swap(ds[parent], ds[k]);
                    std::swap(ps[parent], ps[k]);
                    k = parent;
                }
            } else {
                // Full: a nearer photon replaces the farthest kept one (sift down); either
                // way more than max_count were in range, and the radius shrinks to the
                // farthest kept one. (POV-Ray's heap evicts its farthest photon for the
                // first one past the count even when that one is farther: a quirk of its
                // traversal order, not reproduced.)
                q.overflow = true;
                if (dist < ds[0]) {
                    ds[0] = dist;
                    ps[0] = &ph;
                    size_t k = 0;
                    const size_t n = ds.size();
                    for (;;) {
                        size_t c = 2 * k + 1;
                        if (c >= n) break;
                        if (c + 1 < n && ds[c + 1] > ds[c]) ++c;
                        if (!(ds[c] > ds[k])) break;
                        std::swap(ds[c], ds[k]);
                        std::swap(ps[c], ps[k]);
                        k = c;
                    }
                }
                q.dmax = ds[0];
                q.rmax = std::sqrt(q.dmax);
            }
        }
    }
    const double delta = q.p[axis] - double(ph.pos[axis]);
    if (delta < 0.0) {
        gather_range(start, mid - 1, q);
        if (q.p[axis] + q.rmax > double(ph.pos[axis])) gather_range(mid + 1, end, q);
    } else {
        gather_range(mid + 1, end, q);
        if (q.p[axis] - q.rmax < double(ph.pos[axis])) gather_range(start, mid - 1, q);
    }
}

int PhotonMap::gather(const Vec3& p, double size, int max_count, const Vec3* normal, bool flatten,
                      PhotonGather& out) const {
    out.photons.clear();
    out.dist2.clear();
    out.radius = size;
    if (photons_.empty() || max_count <= 0) return 0;
    GatherQuery q{p, normal, flatten, max_count, size * size, size, &out, false};
    gather_range(0, int(photons_.size()) - 1, q);
    out.radius = q.rmax;
    return int(out.photons.size());
}

double PhotonMap::gather_adaptive(const Vec3& p, const Vec3& normal, PhotonGather& out) const {
    double size = min_radius_;
    int num = gather(p, size, gather_max_, &normal, true, out);
    double radius = out.radius;
    double prev = num / (radius * radius);
    if (prev == 0.0) prev = 1e-16;
    int step = 1;
    PhotonGather trial;
    while (num < gather_min_ && step < gather_steps_) {
        ++step;
        size += radius_step_;
        const int n = gather(p, size, gather_max_, &normal, true, trial);
        const double density = n / (trial.radius * trial.radius);
        if ((density - prev) / prev < expand_tolerance_ || (n < expand_min_ && n > 0)) {
            prev = density == 0.0 ? 1e-16 : density;
            std::swap(out, trial);
            radius = out.radius;
            num = n;
        } else {
            break;
        }
    }
    out.radius = radius;
    out.done = true;
    return radius;
}

void PhotonMap::set_gather_options(const PhotonSettings& s) {
    gather_min_ = s.gather_min;
    gather_max_ = s.gather_max;
    expand_tolerance_ = s.expand_tolerance;
    expand_min_ = s.expand_min;
    min_radius_ = s.radius;
    if (min_radius_ <= 0.0 && !photons_.empty()) {
        // The mean density around sampled photons (POV-Ray samples with rand(); a fixed
        // seed here), the radius holding gather_max photons at that density, widened by
        // the share of samples well below it.
        Rng rng(0x70686f746f6e73ull);
        const int n = int(photons_.size());
        const int samples = std::clamp(n / 20, 100, 1000);
        PhotonGather g;
        double sum = 0.0;
        for (int i = 0; i < samples; ++i) {
            const Photon& ph = photons_[size_t(std::min(n - 1, int(rng.next() * n)))];
            const Vec3 at(ph.pos[0], ph.pos[1], ph.pos[2]);
            const int found = gather(at, 10000000.0, gather_max_, nullptr, false, g);
            const double r = g.radius;
            const double density = r > 0.0 ? found / (kPi * r * r) : (i > 0 ? sum / i : 0.0);
            sum += density;
        }
        const double avg = sum / samples;
        min_radius_ = avg > 0.0 ? std::sqrt(gather_max_ / (avg * kPi)) : 1.0;
        int less = 0;
        for (int i = 0; i < samples; ++i) {
            const Photon& ph = photons_[size_t(std::min(n - 1, int(rng.next() * n)))];
            const Vec3 at(ph.pos[0], ph.pos[1], ph.pos[2]);
            const int found = gather(at, min_radius_, gather_max_, nullptr, false, g);
            const double r = g.radius;
            if (r > 0.0) {
                const double density = found / (kPi * r * r);
                if (density < avg * 0.7 && density > avg * 0.05) ++less;
            }
        }
        min_radius_ *= 1.0 + 20.0 * (double(less) / samples);
    }
    min_radius_ *= s.radius_mult;
    radius_step_ = min_radius_ * 2.0;
}

// ---- the scene's photons ----

ScenePhotons::ScenePhotons(const RenderScene& scene, int threads) {
    const Scene& sc = scene.scene();
    const PhotonSettings& ps = sc.settings.photons;
    if (!ps.enabled) return;
    spacing_ = ps.spacing;
    if (!ps.load_file.empty()) {  // the map of an earlier render (photon_file.cpp), not shot again
        std::vector<Photon> loaded;
        size_t media_count = 0;
        std::string error;
        if (!load_photon_file(ps.load_file, loaded, media_count, error)) throw std::runtime_error(error);
        if (media_count > 0)
            std::cerr << "povtrace: warning: the " << media_count << " media photons of \"" << ps.load_file
                      << "\" are not used (photons in media are not supported yet)\n";
        map_.adopt(std::move(loaded));  // saved in tree order, as POV-Ray saves it
        map_.set_gather_options(ps);
        return;
    }
    std::vector<Target> targets;
    for (const Object& o : sc.objects) find_targets(sc, o, Transform{}, ObjectPhotons{}, targets);
    if (targets.empty()) return;
    spacing_ = ps.spacing;
    if (ps.count > 0) {
        double estimate = 0.0;
        for (const Light& l : sc.lights)
            for (const Target& t : targets) estimate += estimate_photons(l, t, spacing_);
        spacing_ *= std::sqrt(estimate / ps.count);
    }
    std::vector<Unit> units;
    for (const Light& l : sc.lights) {
        for (const Target& t : targets) {
            Unit u;
            if (unit_for(l, t, spacing_, u)) units.push_back(u);
        }
    }
    const int max_level = ps.max_trace_level >= 0 ? ps.max_trace_level : sc.settings.max_trace_level;
    const double adc = ps.adc_bailout >= 0.0 ? ps.adc_bailout : sc.settings.adc_bailout;
    // Each unit from its own seed into its own list; lists joined in unit order.
    std::vector<std::vector<Photon>> lists(units.size());
    std::vector<size_t> counts(units.size(), 0);
    const size_t nthreads = size_t(std::clamp(threads, 1, int(std::max<size_t>(1, units.size()))));
    auto work = [&](size_t first) {
        for (size_t i = first; i < units.size(); i += nthreads)
            shoot_unit(scene, ps, max_level, adc, units[i], mix64(0x5eed0000ull + i), lists[i], counts[i]);
    };
    if (nthreads == 1) {
        work(0);
    } else {
        std::vector<std::thread> pool;
        for (size_t t = 0; t < nthreads; ++t) pool.emplace_back(work, t);
        for (auto& th : pool) th.join();
    }
    std::vector<Photon> all;
    for (size_t i = 0; i < lists.size(); ++i) {
        all.insert(all.end(), lists[i].begin(), lists[i].end());
        shot_ += counts[i];
    }
    map_.build(std::move(all));
    map_.set_gather_options(ps);
    if (!ps.save_file.empty()) {  // POV-Ray saves the map once it is built, and only warns on failure
        std::string error;
        if (map_.size() == 0)
            std::cerr << "povtrace: warning: could not save photon map - no photons\n";
        else if (!save_photon_file(ps.save_file, map_.photons(), error))
            std::cerr << "povtrace: warning: could not save photon map: " << error << "\n";
    }
}

RGB ScenePhotons::layer_light(const Finish& fin, const Vec3& point, const Vec3& ray_dir, const Vec3& layer_normal,
                              const Vec3& raw_normal, const RGB& pigment, double attenuation, bool double_illuminate,
                              PhotonGather& g) const {
    if (fin.diffuse == 0.0 && fin.diffuse_back == 0.0 && fin.specular == 0.0 && fin.phong == 0.0) return RGB(0.0);
    if (!g.done) map_.gather_adaptive(point, layer_normal, g);
    const double r = g.radius;
    RGB sum(0.0);
    const Vec3 mirror = ray_dir - 2.0 * glm::dot(ray_dir, layer_normal) * layer_normal;
    for (const Photon* ph : g.photons) {
        RGB lc(ph->colour[0], ph->colour[1], ph->colour[2]);
        const Vec3 ldir = photon_direction(ph->theta, ph->phi);
        // Lambert compensation on the raw normal, at most 10x (POV-Ray's limit against dots).
        double a = glm::dot(raw_normal, ldir);
        a = std::clamp(a, 0.1, 1.0);
        lc *= 1.0 / a;
        bool backside = false;
        const double cos_l = glm::dot(layer_normal, ldir);
        if (!double_illuminate && cos_l < kEpsilon) {
            if (fin.diffuse_back == 0.0) continue;
            backside = true;
        }
        const double diffuse = backside ? fin.diffuse_back : fin.diffuse;
        if (diffuse > 0.0) {
            double intensity = fin.brilliance != 1.0 ? std::pow(std::abs(cos_l), fin.brilliance) : std::abs(cos_l);
            intensity *= diffuse * attenuation;
            sum += intensity * pigment * lc;
        }
        if (!backside) {
            if (fin.phong > 0.0) {
                const double c = glm::dot(mirror, ldir);
                if (c > 0.0 && (fin.phong_size < 60.0 || c > 0.0008)) {
                    const RGB cs = fin.metallic > 0.0 ? lc * metallic_tint(fin.metallic, cos_l, pigment) : lc;
                    sum += fin.phong * std::pow(c, fin.phong_size) * cs;
                }
            }
            if (fin.specular > 0.0) {
                const Vec3 h = 0.5 * (-ray_dir + ldir);
                const double hl = glm::length(h);
                if (hl > 0.0) {
                    const double c = glm::dot(h, layer_normal) / hl;
                    if (c > 0.0) {
                        const RGB cs = fin.metallic > 0.0 ? lc * metallic_tint(fin.metallic, cos_l, pigment) : lc;
                        sum += fin.specular * std::pow(c, 1.0 / fin.roughness) * cs;
                    }
                }
            }
        }
    }
    return r > 0.0 ? sum / (kPi * r * r) : RGB(0.0);
}

bool ScenePhotons::blocks_shadow(const SurfaceInfo& b, const Light& light) {
    const ObjectPhotons& f = b.flags.photons;
    return f.target && f.refraction != PhotonSwitch::Off && light.photons.refraction != PhotonSwitch::Off &&
           (f.refraction == PhotonSwitch::On || light.photons.refraction == PhotonSwitch::On);
}

}  // namespace pov::trace

// ---- the integrator's hook ----
#include "tracer/render/integrator.hpp"

namespace pov::trace {

void Integrator::init_photons() {
    if (!pov_.settings.photons.enabled) return;
    const int threads = settings_.threads > 0 ? settings_.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    auto p = std::make_shared<const ScenePhotons>(scene_, threads);
    if (p->active()) photons_ = std::move(p);
}

}  // namespace pov::trace
