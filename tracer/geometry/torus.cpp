#include "tracer/geometry/shapes.hpp"

namespace pov::trace {
void torus_hits(const TorusShape&, const Leaf*, const Vec3&, const Vec3&, Hits&) {}
}  // namespace pov::trace
