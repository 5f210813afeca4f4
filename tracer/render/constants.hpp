#pragma once
// POV-Ray 3.7 numeric constants the integrator must share to match its images
// (docs/povray-3.7.md §4; POV-Ray source/backend/frame.h).
namespace pov::trace {

inline constexpr double kEpsilon = 1e-10;          // EPSILON
inline constexpr double kMinIsectDepth = 1e-4;     // MIN_ISECT_DEPTH: nearest accepted hit
inline constexpr double kShadowTolerance = 1e-3;   // SHADOW_TOLERANCE at both ends of a shadow ray
inline constexpr double kMaxDistance = 1e7;        // MAX_DISTANCE: farthest accepted hit
inline constexpr double kBoundHuge = 2e10;         // BOUND_HUGE: the depth of a ray that hits nothing

}  // namespace pov::trace
