#pragma once
// The uv coordinates of a surface point, for uv_mapping (POV-Ray 3.7's UVCoord of each shape:
// shape/spheres.cpp, boxes.cpp, torus.cpp, sor.cpp, mesh.cpp; objects.cpp for the default).
// A shape without its own gets POV-Ray's default: the world point's x and y.
//
// Adding uv to a shape: one `Vec2 shape_uv_of(const NewShape&, const Vec3& op, int part)`
// overload in shape_uv.cpp (op is the object-space point, part as in hits()).
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

// op: the point in the shape's object space; world: the same point in world space.
Vec2 shape_uv(const Shape& s, const Vec3& op, int part, const Vec3& world);

}  // namespace pov::trace
