#pragma once
// The render form of the atmosphere: sky_sphere, fog and rainbow evaluated per ray as
// POV-Ray 3.7's ComputeSky, ComputeFog and ComputeRainbow do (docs/atmosphere.md).
// Built once per render; immutable and shared by all threads.
#include <memory>
#include <vector>

#include "scene/scene.hpp"
#include "tracer/geometry/ray.hpp"

namespace pov::tex {
struct PigmentEval;
class TexturePool;
}  // namespace pov::tex

namespace pov::trace {

class Rng;

// The fog formulas on their own (for tests): the transmittance of one fog over the segment
// from `origin` to origin + width * dir (dir unit), before the fog colour's transmit floor.
double constant_fog_transmittance(const Fog& fog, const Vec3& origin, const Vec3& dir, double width,
                                  int noise_generator);
double ground_fog_transmittance(const Fog& fog, const Vec3& origin, const Vec3& dir, double width, int noise_generator);

class AtmosphereEval {
public:
    explicit AtmosphereEval(const Scene& scene);
    ~AtmosphereEval();

    bool has_sky_sphere() const { return !sky_.empty(); }
    bool has_fog() const { return !fogs_.empty(); }
    bool has_rainbow() const { return !rainbows_.empty(); }

    // ComputeSky for #version >= 3.7 (and the 3.6 rule before it): the sky_sphere's layers,
    // last written on top, then the background as a last uniform layer. Without an alpha
    // channel the background's filter and transmit are ignored.
    void sky(const Vec3& dir, bool alpha_background, RGB& rgb, double& transmit) const;
    // ComputeRainbow: every rainbow the direction sees, averaged; `depth` is the distance to
    // the hit (BOUND_HUGE for a miss). `rng` draws the jitter (may be null without jitter).
    void rainbow(const Vec3& dir, double depth, Rng* rng, RGB& rgb, double& transmit) const;
    // ComputeFog: all fogs over the segment [0, depth] of the ray. A shadow ray (of a light
    // with media_attenuation, Integrator::shadow_fog) is only attenuated: the fogs add no
    // colour to it.
    void fog(const Ray& ray, double depth, RGB& rgb, double& transmit, bool shadow_ray = false) const;

private:
    const Scene& scene_;
    std::unique_ptr<tex::TexturePool> pool_;
    std::vector<const tex::PigmentEval*> sky_;  // in the order written (last = top)
    RGB emission_{1.0};
    Transform sky_transform_;
    std::vector<Fog> fogs_;          // those with a non-zero distance
    std::vector<Rainbow> rainbows_;  // those that can show (colour map, distance, width)
    bool legacy_sky_ = false;        // #version < 3.7
    int noise_generator_ = 2;
};

}  // namespace pov::trace
