#pragma once
// Torus queries beyond shape_hits (see torus.cpp).
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

// Whether the line o + t d crosses the torus's surface at some t in (tmin, tmax) (up to
// rounding at the ends): torus_hits' crossings there exist, for any-hit shadow tests.
bool torus_crosses(const TorusShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax);

}  // namespace pov::trace
