#pragma once
// Bounds of a convex volume cut out by planes. POV-Ray bounds an intersection by the
// intersection of its children's boxes, and a plane's box is the whole space, so a prism or
// a cut gem written as an intersection of planes is unbounded there: every ray then tests
// all of its planes. The box of the polytope itself is finite and cheap to find once.
#include <vector>

#include "tracer/geometry/aabb.hpp"

namespace pov::trace {

// The half-space n . p <= d (world space).
struct HalfSpace {
    Vec3 n{0.0};
    double d = 0.0;
};

// A box holding every point of `within` (which may be infinite) that lies in all the
// half-spaces, padded for rounding. Never smaller than the true polytope's box: when the
// polytope cannot be resolved (too many planes, no vertex found) `within` is returned, and
// an unbounded polytope also keeps `within`.
AABB halfspace_bounds(const std::vector<HalfSpace>& hs, const AABB& within);

}  // namespace pov::trace
