#pragma once
// Pure formulas of POV-Ray 3.7's shading (docs/povray-3.7.md §2-§5), kept apart from the
// integrator so that tests can check them against hand-derived values.
#include <cmath>

#include "scene/color.hpp"
#include "scene/light.hpp"
#include "scene/texture.hpp"

namespace pov::trace {

inline double max3(const RGB& c) { return glm::max(c.r, glm::max(c.g, c.b)); }

// Reflectivity of one layer for the cosine c = -D.N of the viewing angle. `ior_ratio` is
// ior beyond the surface / ior here (used by fresnel only). `weight` is multiplied by the
// ray-weight factor POV-Ray uses for adc_bailout.
RGB reflectivity(const Reflection& r, double c, double ior_ratio, double& weight);

// POV-Ray's empirical metallic tint factor for one channel group: 1 + m (1 - Fr) (C - 1),
// Fr from x = acos(cos_angle) / (pi/2).
RGB metallic_tint(double metallic, double cos_angle, const RGB& pigment);

// The mirror direction of d about `normal` (a layer's perturbed normal). When the perturbed
// normal would send it below the surface, POV-Ray's ComputeReflection fix: reflect about the
// true normal `raw_normal` instead, or push it back above once more. Unit result.
Vec3 reflection_direction(const Vec3& d, const Vec3& normal, const Vec3& raw_normal);

// Heckbert refraction: D unit, N unit facing the incoming ray, eta = n1/n2.
// Returns false on total internal reflection.
bool refract_direction(const Vec3& d, const Vec3& n_facing, double eta, Vec3& out);

// Interior fade over a distance inside the medium (exit surfaces only).
RGB interior_fade(const Interior& in, double distance);

// Spotlight cone factor for the cosine between the spot axis and the point direction;
// cos_radius/cos_falloff are the cosines of the half-angles.
double spotlight_factor(double cos_theta, double tightness, double cos_radius, double cos_falloff);

// A cylinder light's factor at distance `from_axis` from its axis, on its lit side (POV-Ray's
// Attenuate_Light): 0 from `falloff` out, else (1 - from_axis / falloff)^tightness, smoothed
// by POV-Ray's cubic_spline(0, 1 - radius / falloff, .) between the radius and the falloff.
double cylinder_factor(double from_axis, double tightness, double radius, double falloff);

// Light distance attenuation: 2 / (1 + (d / fade_distance)^fade_power) when enabled.
double light_fade(const Light& l, double distance);

// POV-Ray's sub-pixel AA comparison metric |dr|+|dg|+|db|(+|dt|).
inline double colour_distance(const RGB& a, const RGB& b) {
    return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

}  // namespace pov::trace
