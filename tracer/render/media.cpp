// Participating media: POV-Ray 3.7's media sampling (its interior/media.cpp, in our own
// code) coupled to povtrace's exact inside tests (docs/media.md).
//  - A ray segment (0, depth) lies in the media of every solid whose inside contains the
//    segment's midpoint: the segment ends at the nearest surface, so no boundary of a solid
//    that shows surfaces lies inside it, and the exact inside test of the interval CSG gives
//    the media there - once per Interior (CSG children share their parent's), so a union of
//    overlapping media objects is neither counted twice nor left out where they overlap.
//  - POV-Ray's hollow rule: media (interior and atmospheric) only apply on a segment whose
//    every containing solid is hollow.
#include "tracer/render/media.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "tracer/geometry/small_vector.hpp"
#include "tracer/render/constants.hpp"
#include "tracer/render/integrator.hpp"
#include "tracer/render/optics.hpp"

namespace pov::trace {

namespace {
constexpr double kSmallTolerance = 1e-3; // SMALL_TOLERANCE (lit intervals)

bool black(const RGB& c) { return std::abs(c.r) < kEpsilon && std::abs(c.g) < kEpsilon && std::abs(c.b) < kEpsilon; }

}  // namespace

double media_phase(int type, double eccentricity, double c) {
    switch (type) {
        case 2: return 0.576655375 * (1.0 + 9.0 * std::pow(0.5 * (1.0 + c), 8.0));
        case 3: return 0.495714547 * (1.0 + 50.0 * std::pow(0.5 * (1.0 + c), 32.0));
        case 4: return 0.799372013 * (1.0 + c * c);
        case 5: {
            const double g = eccentricity, g2 = g * g;
            return (1.0 - g2) / std::pow(1.0 + g2 - 2.0 * g * c, 1.5);
        }
        default: return 1.0;
    }
}

RGB MediaEval::density_at(const Vec3& p) const {
    // The densities are ordered cheapest first (prepare); once the product is exactly zero
    // (outside a spherical density, say) the rest cannot change it and are not evaluated.
    RGB c(1.0);
    for (const tex::PigmentEval* d : density) {
        c *= d->eval(p).rgb;
        if (c.r == 0.0 && c.g == 0.0 && c.b == 0.0) break;
    }
    return c;
}

MediaSet::MediaSet(const Scene& scene) : pool_(scene.settings.noise_generator) {
    for (const Media& m : scene.atmospheric_media) atmosphere_.push_back(prepare(m));
    for (const Object& o : scene.objects) add_interiors(o);
    any_ = !atmosphere_.empty() || !interiors_.empty();
}

void MediaSet::add_interiors(const Object& o) {
    if (o.interior && !o.interior->media.empty() && !interiors_.count(o.interior.get())) {
        std::vector<MediaEval> v;
        for (const Media& m : o.interior->media) v.push_back(prepare(m));
        interiors_.emplace(o.interior.get(), std::move(v));
    }
    if (const auto* c = std::get_if<Csg>(&o.geometry))
        for (const Object& child : c->children) add_interiors(child);
}

MediaEval MediaSet::prepare(const Media& m) {
    MediaEval e;
    e.media = &m;
    // Cheap densities first (their product is the same in any order): plain colours, then
    // patterns without turbulence or warps, then the rest, cellular patterns last.
    std::vector<std::pair<int, const Pigment*>> order;
    for (const auto& d : m.density) {
        int cost = 0;
        if (!d->solid()) {
            const Pattern& pt = d->pattern;
            bool warped = pt.has_turbulence;
            for (const Warp& w : pt.warps) warped = warped || w.kind != Warp::Kind::Transform;
            cost = warped ? 2 : 1;
            if (pt.type == PatternType::crackle || pt.type == PatternType::cells) cost = 3;
        }
        order.emplace_back(cost, d.get());
        e.plain = e.plain && d->solid();
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& o : order) e.density.push_back(pool_.pigment(*o.second));
    e.constant = e.density.empty();
    e.extinction = m.absorption + m.extinction * m.scattering;
    e.use_emission = m.emission != RGB(0.0);
    e.use_scattering = m.scattering != RGB(0.0);
    e.use_extinction = m.absorption != RGB(0.0) || e.use_scattering;
    e.sample_threshold.assign(size_t(std::max(1, m.max_samples)), 0.0);
    if (m.max_samples > 1) {
        double t = chi_square_inverse_upper(double(m.max_samples - 1), m.confidence);
        t = t > 0.0 ? m.variance / t : m.variance * kEpsilon;
        for (int i = 0; i < m.max_samples; ++i)
            e.sample_threshold[size_t(i)] = t * chi_square_inverse_upper(double(i + 1), m.confidence);
    }
    return e;
}

// ---- sampling along one segment -------------------------------------------------------------

struct MediaSampler {
    struct LightEntry {
        const PreparedLight* pl;
        double s0, s1;
    };
    struct Interval {
        bool lit = false;
        double s0 = 0.0, s1 = 0.0, ds = 0.0;
        int samples = 0;
        RGB od{0.0}, te{0.0}, te2{0.0};
    };

    const Integrator& in;
    const MediaEval* const* medias;
    size_t count;
    const Ray& ray;
    bool shadow;
    const InteriorStack& stack;
    TraceContext& ctx;
    SmallVec<LightEntry, 8> lights;  // (no heap on the hot path: a sampler runs per ray segment)
    bool use_scattering = false;
    double jitter = 0.0;
    double aa_threshold = 0.0;
    const ObjectFlags* hit_flags = nullptr;  // the surface ending the ray (light_group)

    double rnd() { return ctx.rng.next(); }

    // POV-Ray's ComputeSpotLightInterval: where the ray is inside the falloff cone.
    bool spot_interval(const PreparedLight& pl, double& d1, double& d2) const {
        const Light& l = *pl.light;
        const double cf = pl.cos_falloff;
        const double m = 1.0 / (cf * cf);
        const Vec3 v1 = ray.origin - l.location;
        const double k1 = glm::dot(ray.dir, pl.axis), k2 = glm::dot(v1, pl.axis);
        const double len = glm::length(v1);
        const bool view_in_cone = len > kEpsilon && k2 / len >= cf;
        if (k1 <= 0.0 && k2 < 0.0) return false;
        const double k3 = glm::dot(v1, ray.dir), k4 = glm::dot(v1, v1);
        const double a = 1.0 - k1 * k1 * m, b = k3 - k1 * k2 * m, c = k4 - k2 * k2 * m;
        if (a != 0.0) {
            double d = b * b - a * c;
            if (d > kEpsilon) {
                d = std::sqrt(d);
                double t1 = (-b + d) / a, t2 = (-b - d) / a;
                if (t1 > t2) std::swap(t1, t2);
                const double l1 = k2 + t1 * k1, l2 = k2 + t2 * k1;
                if (l1 <= 0.0 && l2 <= 0.0) return false;
                if (l1 <= 0.0 || l2 <= 0.0) {
                    if (l1 <= 0.0) {
                        if (view_in_cone) {
                            t1 = 0.0;
                            t2 = t2 > 0.0 ? t2 : kMaxDistance;
                        } else {
                            t1 = t2;
                            t2 = kMaxDistance;
                        }
                    } else {
                        if (view_in_cone) {
                            t2 = t1;
                            t1 = 0.0;
                        } else {
                            t2 = kMaxDistance;
                        }
                    }
                }
                d1 = t1;
                d2 = t2;
                return true;
            }
            if (d > -kEpsilon) {
                if (view_in_cone) {
                    d1 = 0.0;
                    d2 = -b / a;
                } else {
                    d1 = -b / a;
                    d2 = kMaxDistance;
                }
                return true;
            }
        } else if (view_in_cone) {
            d1 = 0.0;
            d2 = -c / b;
            return true;
        }
        return false;
    }

    // POV-Ray's ComputeCylinderLightInterval: where the ray is inside the falloff radius.
    bool cylinder_interval(const PreparedLight& pl, double& d1, double& d2) const {
        const Light& l = *pl.light;
        const Vec3 v1 = ray.origin - l.location;
        const double k1 = glm::dot(ray.dir, pl.axis), k2 = glm::dot(v1, pl.axis);
        if (k1 <= 0.0 && k2 < 0.0) return false;
        const double a = 1.0 - k1 * k1;
        if (a == 0.0) return false;
        const double k3 = glm::dot(v1, ray.dir), k4 = glm::dot(v1, v1);
        const double b = k3 - k1 * k2, c = k4 - k2 * k2 - l.falloff * l.falloff;
        double d = b * b - a * c;
        if (!(d > kEpsilon)) return false;
        d = std::sqrt(d);
        double t1 = (-b + d) / a, t2 = (-b - d) / a;
        if (t1 > t2) std::swap(t1, t2);
        const double l1 = k2 + t1 * k1, l2 = k2 + t2 * k1;
        if (l1 <= 0.0 && l2 <= 0.0) return false;
        if (l1 <= 0.0 || l2 <= 0.0) {
            if (l1 <= 0.0) t1 = 0.0;
            else t2 = (kMaxDistance - k2) / k1;
        }
        d1 = t1;
        d2 = t2;
        return true;
    }

    void light_intervals(double depth) {
        for (const PreparedLight& pl : in.lights()) {
            const Light& l = *pl.light;
            if (!l.media_interaction || l.shadowless) continue;  // fill lights do not scatter
            if (!lights_object(l, hit_flags)) continue;
            double t1 = 0.0, t2 = depth;
            bool insert = true;
            if (l.cylinder) {
                insert = cylinder_interval(pl, t1, t2) && t1 < depth && t2 > kSmallTolerance;
            } else if (l.spotlight) {
                insert = spot_interval(pl, t1, t2) && t1 < depth && t2 > kSmallTolerance;
            }
            if (insert) lights.push_back({&pl, std::max(t1, 0.0), std::min(t2, depth)});
        }
    }

    // The light arriving at p from one light (POV-Ray's TestShadow); false when none does.
    bool light_at(const PreparedLight& pl, const Vec3& p, RGB& colour, Vec3& dir) {
        double depth;
        in.light_ray(pl, p, Vec3(0.0), dir, depth);
        const Light& l = *pl.light;
        colour = pl.unattenuated ? l.color : l.color * in.light_attenuation(pl, dir, depth, p);
        if (black(colour)) return false;
        colour = in.shadow_colour(pl, p, dir, depth, colour, stack, ctx);
        return !black(colour);
    }

    void sample(Interval& iv, double d0, RGB& col, RGB& od, int method) {
        d0 *= iv.ds;
        const double d1 = iv.s0 + d0;
        const Vec3 h = ray.origin + d1 * ray.dir;
        RGB ext(0.0), emi(0.0), sca(0.0);
        for (size_t i = 0; i < count; ++i) {
            const MediaEval& m = *medias[i];
            const RGB c = m.constant ? RGB(1.0) : m.density_at(h);
            ext += c * m.extinction;
            if (!shadow) {
                emi += c * m.media->emission;
                sca += c * m.media->scattering;
            }
        }
        od = ext * iv.ds;
        if (method != 3) iv.od += od;
        if (!shadow && use_scattering && iv.lit) {
            for (const LightEntry& le : lights) {
                if (!(d1 >= le.s0 && d1 <= le.s1)) continue;
                RGB lc;
                Vec3 ldir;
                if (!light_at(*le.pl, h, lc, ldir)) continue;
                double k = 0.0;
                const double c = glm::dot(ldir, ray.dir);
                for (size_t i = 0; i < count; ++i)
                    k += media_phase(medias[i]->media->scattering_type, medias[i]->media->eccentricity, c);
                k /= double(count);
                emi += k * sca * lc;
            }
        }
        if (method == 3) emi *= iv.ds;
        else emi *= iv.ds * glm::exp(-ext * d0);
        col = emi;
        if (method != 3) {
            iv.te += emi;
            iv.te2 += emi * emi;
        }
        ++iv.samples;
    }

    void recursive(Interval& iv, double d1, double d3, RGB& result, const RGB& c1, const RGB& c3, RGB& odr,
                   const RGB& od1, const RGB& od3, int depth) {
        const double d2 = 0.5 * (d1 + d3);
        const double jd = jitter != 0.0 ? d2 + jitter * (d3 - d1) * (rnd() - 0.5) : d2;
        RGB c2, od2;
        sample(iv, jd, c2, od2, 3);
        if (depth <= 0) {
            result = (c1 + c2 + c3) / 3.0;
            odr = (od1 + od2 + od3) / 3.0;
            return;
        }
        RGB r2, o2;
        if (colour_distance(c1, c2) > aa_threshold) {
            recursive(iv, d1, d2, r2, c1, c2, o2, od1, od2, depth - 1);
            result = r2 / 2.0;
            odr = o2 / 2.0;
        } else {
            result = c1 / 3.0 + c2 / 6.0;
            odr = od1 / 3.0 + od2 / 6.0;
        }
        if (colour_distance(c2, c3) > aa_threshold) {
            recursive(iv, d2, d3, r2, c2, c3, o2, od2, od3, depth - 1);
            result += r2 / 2.0;
            odr += o2 / 2.0;
        } else {
            result += c2 / 6.0 + c3 / 3.0;
            odr += od2 / 6.0 + od3 / 3.0;
        }
    }

    // POV-Ray's ComputeMedia: `colour` is the light arriving at depth; on return the light
    // arriving at the ray's origin.
    void run(double depth, RGB& colour, double* transmit) {
        const MediaEval* im = medias[0];
        aa_threshold = HUGE_VAL;
        bool use_extinction = false, all_constant_light = shadow;
        for (size_t i = 0; i < count; ++i) {
            const MediaEval& m = *medias[i];
            if (m.media->intervals > im->media->intervals) im = &m;
            aa_threshold = std::min(aa_threshold, m.media->aa_threshold);
            use_extinction = use_extinction || m.use_extinction;
            use_scattering = use_scattering || m.use_scattering;
            all_constant_light = all_constant_light && m.plain;
        }
        if (shadow && !use_extinction) return;
        const Media& imedia = *im->media;
        jitter = imedia.jitter;

        // Lit intervals: where spot and cylinder light cones cross the ray (others: all of it).
        struct Lit {
            bool lit;
            double s0, s1;
        };
        SmallVec<Lit, 8> lit;
        if (!shadow) light_intervals(depth);
        if (!lights.empty()) {
            SmallVec<double, 8> s0, s1;
            for (const LightEntry& le : lights) {
                s0.push_back(le.s0);
                s1.push_back(le.s1);
            }
            std::sort(s0.begin(), s0.end());
            std::sort(s1.begin(), s1.end());
            if (s0[0] > 0.0) lit.push_back({false, 0.0, s0[0]});
            lit.push_back({true, s0[0], s1[0]});
            for (size_t i = 1; i < lights.size(); ++i) {
                if (s0[i] > lit.back().s1) {
                    const double e = lit.back().s1;
                    lit.push_back({false, e, s0[i]});
                    lit.push_back({true, s0[i], s1[i]});
                } else if (s1[i] > lit.back().s1) {
                    lit.back().s1 = s1[i];
                }
            }
            if (lit.back().s1 < depth) lit.push_back({false, lit.back().s1, depth});
        }
        if (lit.empty()) lit.push_back({false, 0.0, depth});

        // Sampling intervals (POV-Ray's ComputeMediaSampleInterval).
        SmallVec<Interval, 16> ivs;
        const size_t intervals = std::max(size_t(imedia.intervals), lit.size());
        auto add = [&](bool l, double s0, double s1, double ds) {
            Interval iv;
            iv.lit = l;
            iv.s0 = s0;
            iv.s1 = s1;
            iv.ds = ds;
            ivs.push_back(iv);
        };
        if (lit.size() == 1) {
            const double ds = lit[0].s1 - lit[0].s0;
            if (!lit[0].lit && im->constant) {
                add(false, lit[0].s0, lit[0].s1, ds);
            } else {
                const double delta = ds / double(intervals);
                for (size_t i = 0; i < intervals; ++i)
                    add(lit[0].lit, lit[0].s0 + delta * double(i), lit[0].s0 + delta * double(i + 1), delta);
            }
        } else {
            double sum = 0.0;
            for (const Lit& l : lit) sum += l.lit ? imedia.ratio : 1.0 - imedia.ratio;
            size_t remaining = intervals;
            for (size_t i = 0; i < lit.size(); ++i) {
                const double weight = lit[i].lit ? imedia.ratio : 1.0 - imedia.ratio;
                size_t n = size_t(weight / sum * double(intervals)) + 1;
                const size_t r = remaining - lit.size() + i + 1;
                if (n > r) n = r;
                const double delta = (lit[i].s1 - lit[i].s0) / double(n);
                for (size_t j = 0; j < n; ++j)
                    add(lit[i].lit, lit[i].s0 + delta * double(j), lit[i].s0 + delta * double(j + 1), delta);
                remaining -= n;
            }
        }
        if (ivs[0].s0 > 0.0) {  // (the lit list starts at 0, so this is only a safeguard)
            SmallVec<Interval, 16> front;
            Interval iv;
            iv.s1 = iv.ds = ivs[0].s0;
            front.push_back(iv);
            for (const Interval& x : ivs) front.push_back(x);
            ivs = front;
        }
        if (ivs.back().s1 < depth) add(false, ivs.back().s1, depth, depth - ivs.back().s1);

        const int min_samples = imedia.min_samples;
        RGB c0, c1, od0, od1;
        if (imedia.method == 3 && !all_constant_light) {
            for (Interval& iv : ivs) {
                const int m = std::max(2, int(min_samples / 2.0) + 1);
                const double dd = 1.0 / double(m + 1);
                double d0 = 0.0;
                sample(iv, d0 + (jitter != 0.0 ? dd * jitter * (rnd() - 0.5) : 0.0), c0, od0, 3);
                iv.te = RGB(0.0);
                iv.od = RGB(0.0);
                d0 += dd;
                for (int j = 1; j <= m; ++j, d0 += dd) {
                    sample(iv, d0 + (jitter != 0.0 ? dd * jitter * (rnd() - 0.5) : 0.0), c1, od1, 3);
                    RGB result, odr;
                    recursive(iv, d0 - dd, d0, result, c0, c1, odr, od0, od1, imedia.aa_level - 1);
                    iv.te += result * glm::exp(-iv.od * (1.0 / double(m)));
                    c0 = c1;
                    iv.od += odr;
                    od0 = od1;
                }
                iv.samples = m;
            }
        } else {
            for (Interval& iv : ivs) {
                for (int j = 0; j < min_samples; ++j) {
                    if (imedia.method == 2) {
                        const double d0 = (j + 0.5) / min_samples + rnd() * imedia.jitter / min_samples;
                        sample(iv, d0, c0, od0, 2);
                    } else {
                        sample(iv, rnd(), c0, od0, 1);
                    }
                    if (all_constant_light) break;
                }
            }
            if (!shadow && imedia.max_samples > min_samples) {
                const std::vector<double>& thr = im->sample_threshold;
                for (Interval& iv : ivs) {
                    if (iv.samples >= imedia.max_samples) continue;
                    auto variance = [&] {
                        const double n = 1.0 / double(iv.samples);
                        const RGB mean = iv.te * n;
                        return (iv.te2 * n - mean * mean) * n;
                    };
                    RGB va = variance();
                    for (;;) {
                        const double t = thr[size_t(std::min(iv.samples, imedia.max_samples) - 1)];
                        if (!(va.r >= t || va.g >= t || va.b >= t)) break;
                        sample(iv, rnd(), c0, od0, 1);
                        if (iv.samples > imedia.max_samples) break;
                        va = variance();
                    }
                }
            }
        }

        RGB od(0.0), te(0.0);
        for (const Interval& iv : ivs) {
            const double n = 1.0 / double(iv.samples);
            te += iv.te * n * glm::exp(-od);
            od += iv.od * n;
        }
        const RGB t = glm::exp(-od);
        colour = colour * t + te;
        if (transmit) *transmit *= grey(t);
    }
};

// ---- the integrator's side ------------------------------------------------------------------

namespace {
// The media around point p: false if a solid containing p is not hollow (then no media
// apply there, POV-Ray's rule); else the media of the interiors containing p, each once.
template <class Vec>
bool media_around(const RenderScene& scene, const MediaSet& set, const Vec3& p, Vec& out) {
    if (!set.interior_media()) {
        // Only the hollow rule matters: any non-hollow solid around p stops the atmosphere.
        for (const auto& c : scene.containing(p))
            if (!c.info->flags.hollow) return false;
        return true;
    }
    std::array<const Interior*, 16> seen{};
    size_t nseen = 0;
    for (const auto& c : scene.containing(p)) {
        if (!c.info->flags.hollow) return false;
        const Interior* in = c.info->interior;
        const auto* media = set.of(in);
        if (!media) continue;
        bool dup = false;
        for (size_t i = 0; i < nseen; ++i) dup = dup || seen[i] == in;
        if (dup) continue;
        if (nseen < seen.size()) seen[nseen++] = in;
        for (const MediaEval& m : *media) out.push_back(&m);
    }
    return true;
}
}  // namespace

Integrator::~Integrator() = default;

void Integrator::init_media() {
    auto set = std::make_unique<MediaSet>(pov_);
    if (set->any()) media_set_ = std::move(set);
}

void Integrator::apply_media(const Ray& ray, double depth, bool hit, TraceColour& c, const InteriorStack& stack,
                             TraceContext& ctx, const ObjectFlags* hit_flags) const {
    if (!media_set_) return;
    if (!hit) depth = kBoundHuge;
    const Vec3 mid = ray.origin + (0.5 * std::min(depth, kMaxDistance)) * ray.dir;
    SmallVec<const MediaEval*, 16> list;
    if (!media_around(scene_, *media_set_, mid, list)) return;
    if (hit && !list.empty()) {
        MediaSampler s{*this, list.data(), list.size(), ray, false, stack, ctx, {}};
        s.hit_flags = hit_flags;
        s.run(depth, c.rgb, &c.transmit);
    }
    const auto& atm = media_set_->atmosphere();
    if (!atm.empty()) {
        SmallVec<const MediaEval*, 16> a;
        for (const MediaEval& m : atm) a.push_back(&m);
        MediaSampler s{*this, a.data(), a.size(), ray, false, stack, ctx, {}};
        s.hit_flags = hit ? hit_flags : nullptr;
        s.run(depth, c.rgb, &c.transmit);
    }
}

RGB Integrator::media_shadow(const Ray& ray, double t0, double t1, bool interior, bool atmosphere,
                             TraceContext& ctx) const {
    RGB c(1.0);
    if (!media_set_ || !(t1 > t0)) return c;
    Ray r{ray.origin + t0 * ray.dir, ray.dir};
    const double depth = t1 - t0;
    SmallVec<const MediaEval*, 16> list;
    if (!media_around(scene_, *media_set_, r.origin + (0.5 * depth) * r.dir, list)) return c;
    static const InteriorStack empty{};
    if (interior && !list.empty()) {
        MediaSampler s{*this, list.data(), list.size(), r, true, empty, ctx, {}};
        s.run(depth, c, nullptr);
    }
    const auto& atm = media_set_->atmosphere();
    if (atmosphere && !atm.empty()) {
        SmallVec<const MediaEval*, 16> a;
        for (const MediaEval& m : atm) a.push_back(&m);
        MediaSampler s{*this, a.data(), a.size(), r, true, empty, ctx, {}};
        s.run(depth, c, nullptr);
    }
    return c;
}

}  // namespace pov::trace
