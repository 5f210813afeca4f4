#pragma once
// Constants the texture files share (one definition per target: the unity build compiles
// several of its files as one, docs/building.md).
#include <numbers>

namespace pov::tex {

inline constexpr double kEps = 1e-10;  // POV-Ray's EPSILON
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace pov::tex
