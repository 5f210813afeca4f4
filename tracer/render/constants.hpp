#pragma once
// POV-Ray 3.7 numeric constants the integrator must share to match its images
// (see /work/shared/design/povray-3.7-facts.md section 4).
namespace pov::trace {

inline constexpr double kEpsilon = 1e-10;          // EPSILON
inline constexpr double kMinIsectDepth = 1e-4;     // MIN_ISECT_DEPTH: nearest accepted hit
inline constexpr double kShadowTolerance = 1e-3;   // SHADOW_TOLERANCE at both ends of a shadow ray
inline constexpr double kMaxDistance = 1e7;        // MAX_DISTANCE: farthest accepted hit

}  // namespace pov::trace
