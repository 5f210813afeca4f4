// sky_sphere, fog and rainbow per ray: POV-Ray 3.7's ComputeSky, ComputeFog (constant and
// ground fog) and ComputeRainbow, and where the integrator composes them with a ray's colour
// (docs/atmosphere.md).
#include "tracer/render/atmosphere.hpp"

#include <algorithm>
#include <cmath>

#include "tracer/render/constants.hpp"
#include "tracer/render/integrator.hpp"
#include "tracer/render/random.hpp"
#include "tracer/texture/material.hpp"
#include "tracer/texture/noise.hpp"

namespace pov::trace {

namespace {
// The turbulence of a fog thins it by up to turb_depth, less the farther the segment reaches:
// width *= 1 - e^(-width / distance) * min(1, turbulence(midpoint * turb) * turb_depth).
double turbulent_width(const Fog& fog, const Vec3& mid, double width, int generator) {
    const double k = std::exp(-width / fog.distance);
    if (k == 0.0) return width;  // no influence left (and no noise at far-away points)
    const Vec3 p = mid * fog.turbulence;
    pov::tex::Turbulence t;
    t.octaves = fog.octaves;
    t.omega = fog.omega;
    t.lambda = fog.lambda;
    return width * (1.0 - k * std::min(1.0, pov::tex::turbulence(p, t, generator) * fog.turb_depth));
}
}  // namespace

double constant_fog_transmittance(const Fog& fog, const Vec3& origin, const Vec3& dir, double width,
                                  int noise_generator) {
    if (fog.turbulent) width = turbulent_width(fog, origin + (width / 2.0) * dir, width, noise_generator);
    return std::exp(-width / fog.distance);
}

// Ground fog has density 1 at or below fog_offset and 1 / (1 + y^2) above it, y the height
// over fog_offset along `up` in units of fog_alt; the mean density over the segment comes
// from the integral atan(y).
double ground_fog_transmittance(const Fog& fog, const Vec3& origin, const Vec3& dir, double width,
                                int noise_generator) {
    const Vec3 p1 = origin;
    const Vec3 p2 = p1 + dir * width;
    const double start = (glm::dot(p1, fog.up) - fog.offset) / fog.alt;
    const double end = (glm::dot(p2, fog.up) - fog.offset) / fog.alt;
    double density;
    if (start <= 0.0) {
        density = end <= 0.0 ? 1.0 : (std::atan(end) - start) / (end - start);
    } else if (end <= 0.0) {
        density = (std::atan(start) - end) / (start - end);
    } else {
        const double delta = start - end;
        density =
            std::abs(delta) > kEpsilon ? (std::atan(start) - std::atan(end)) / delta : 1.0 / (start * start + 1.0);
    }
    if (fog.turbulent) width = turbulent_width(fog, (p1 + p2) * 0.5, width, noise_generator);
    return std::exp(-width * density / fog.distance);
}

AtmosphereEval::AtmosphereEval(const Scene& scene) : scene_(scene) {
    const Atmosphere& a = scene.atmosphere;
    noise_generator_ = scene.settings.noise_generator;
    legacy_sky_ = scene.version < 3.7;
    if (a.sky_sphere && !a.sky_sphere->pigments.empty()) {
        pool_ = std::make_unique<pov::tex::TexturePool>(noise_generator_);
        for (const auto& p : a.sky_sphere->pigments) sky_.push_back(pool_->pigment(*p));
        emission_ = a.sky_sphere->emission;
        sky_transform_ = a.sky_sphere->transform;
    }
    for (const Fog& f : a.fogs)
        if (std::abs(f.distance) > kEpsilon) fogs_.push_back(f);
    for (const Rainbow& r : a.rainbows)
        if (r.has_color_map && r.distance != 0.0 && r.width != 0.0) rainbows_.push_back(r);
}

AtmosphereEval::~AtmosphereEval() = default;

void AtmosphereEval::sky(const Vec3& dir, bool alpha_background, RGB& rgb, double& transmit) const {
    const RGBFT& bg = scene_.background;
    const Vec3 p = sky_transform_.identity ? dir : sky_transform_.inv_point(dir);
    if (legacy_sky_) {
        // POV-Ray 3.6: the layers filter the background behind them, all five channels.
        if (alpha_background) {
            rgb = RGB(0.0);
            transmit = 1.0;
            return;
        }
        RGB col(0.0);
        RGBFT fc(RGB(1.0), 1.0, 1.0);
        double trans = 1.0;
        for (size_t i = sky_.size(); i-- > 0;) {
            const RGBFT c = sky_[i]->eval(p);
            col += c.rgb * (trans * (1.0 - c.filter - c.transmit));
            fc.rgb *= c.rgb;
            fc.filter *= c.filter;
            fc.transmit *= c.transmit;
            trans = std::abs(fc.filter) + std::abs(fc.transmit);
        }
        col *= emission_;
        // #version < 3.7 backgrounds have filter 0 and, without alpha, transmit 0
        rgb = col + bg.rgb * (fc.rgb * fc.filter + RGB(fc.transmit));
        transmit = 0.0;
        return;
    }
    RGB col(0.0), fil(1.0);
    for (size_t i = sky_.size(); i-- > 0;) {
        const RGBFT c = sky_[i]->eval(p);
        col += c.rgb * c.opacity() * fil * emission_;
        fil *= c.filter * c.rgb + RGB(c.transmit);
    }
    const double f = alpha_background ? bg.filter : 0.0, t = alpha_background ? bg.transmit : 0.0;
    col += bg.rgb * (1.0 - f - t) * fil;
    fil *= f * bg.rgb + RGB(t);
    rgb = col;
    transmit = std::min(1.0, std::abs(grey(fil)));
}

void AtmosphereEval::rainbow(const Vec3& dir, double depth, Rng* rng, RGB& rgb, double& transmit) const {
    RGB sum(0.0);
    double ct = 1.0;
    int n = 0;
    for (const Rainbow& rb : rainbows_) {
        // angle of the direction around the antisolar axis, from the rainbow's up
        const double x = glm::dot(dir, rb.right);
        double y = glm::dot(dir, rb.up);
        const double l = x * x + y * y;
        if (l > 0.0) y /= std::sqrt(l);
        const double angle = std::abs(std::acos(std::clamp(y, -1.0, 1.0)));
        if (angle > rb.arc_angle) continue;
        const double d = glm::dot(dir, rb.antisolar);
        if (d < 0.0) continue;
        double index = (std::acos(std::min(1.0, d)) - rb.angle) / rb.width;
        if (rb.jitter > 0.0 && rng) index += (2.0 * rng->next() - 1.0) * rb.jitter;
        if (!(index >= 0.0 && index <= 1.0 - kEpsilon)) continue;
        const RGBFT c = rb.color_map.eval(index);
        double fade = 0.0;
        if (rb.falloff_width > 0.0 && angle > rb.falloff_angle) {
            fade = (angle - rb.falloff_angle) / rb.falloff_width;
            fade = (3.0 - 2.0 * fade) * fade * fade;
        }
        double k = std::exp(-depth / rb.distance);
        k = std::max(k, fade * (1.0 - c.transmit) + c.transmit);  // transmit: the least let through
        const double ki = 1.0 - k;
        const double f = c.filter * ki;
        sum += k * rgb * ((1.0 - f) + f * c.rgb) + ki * c.rgb;
        ct *= k * c.transmit;
        ++n;
    }
    if (n > 0) {
        rgb = sum / double(n);
        transmit *= ct;
    }
}

void AtmosphereEval::fog(const Ray& ray, double depth, RGB& rgb, double& transmit, bool shadow_ray) const {
    RGB att_sum(1.0), col_sum(0.0);
    for (const Fog& f : fogs_) {
        double att = f.type == 2 ? ground_fog_transmittance(f, ray.origin, ray.dir, depth, noise_generator_)
                                 : constant_fog_transmittance(f, ray.origin, ray.dir, depth, noise_generator_);
        att = std::max(att, f.color.transmit);  // the fog colour's transmit: the least let through
        att_sum *= att * (RGB(1.0 - f.color.filter) + f.color.filter * f.color.rgb);
        if (!shadow_ray) col_sum += (1.0 - att) * f.color.rgb;
    }
    rgb = col_sum + att_sum * rgb;
    transmit *= grey(att_sum);
}

// POV-Ray's TraceRay, after the surface or sky colour: on a ray outside every object (or
// inside hollow ones only), rainbow, then atmospheric media, then fog.
void Integrator::compose_atmosphere(const Ray& ray, double depth, const InteriorStack& media, TraceContext& ctx,
                                    TraceColour& c) const {
    if (!media.all_hollow()) return;
    if (atmosphere_->has_rainbow()) atmosphere_->rainbow(ray.dir, depth, &ctx.rng, c.rgb, c.transmit);
    // Atmospheric media{} (POV-Ray's ComputeMedia on sceneData->atmosphere) is composed HERE,
    // between the rainbow and the fog.
    if (atmosphere_->has_fog()) atmosphere_->fog(ray, depth, c.rgb, c.transmit);
}

}  // namespace pov::trace
