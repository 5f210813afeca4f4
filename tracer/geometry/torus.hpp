#pragma once
// Torus queries beyond shape_hits (see torus.cpp).
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

// Whether the line o + t d crosses the torus's surface at some t in (tmin, tmax) (up to
// rounding at the ends): torus_hits' crossings there exist, for any-hit shadow tests.
bool torus_crosses(const TorusShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax);

// The first crossing torus_hits' spans have in (tmin, tmax), for closest-hit queries: 1 with
// its t and whether the line enters the torus there; 0 when there is none; -1 when the
// quartic is degenerate on the chord (an exact zero at a piece end): then use torus_hits.
// Only the one root is searched for (torus_hits finds all four).
int torus_nearest(const TorusShape& s, const Vec3& o, const Vec3& d, double tmin, double tmax, double& t,
                  bool& entering);

}  // namespace pov::trace
