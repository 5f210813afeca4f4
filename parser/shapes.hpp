#pragma once
// The parsers of the primitive shapes: one function per shape keyword, found through
// shape_parser(). Adding a shape: its parse form in scene/object.hpp, its function and table
// entry here (parser/shapes.cpp), its render form and to_render() in tracer/geometry.
#include "parser/parser.hpp"

namespace pov::parse {

// Reads the shape's own items after its '{' (the object modifiers follow, parsed by the
// caller). Errors are reported at `kw` or at the offending token.
using ShapeParser = Geometry (*)(Parser& p, const Token& kw);

// The parser of a primitive shape keyword; null for anything else (CSG, object, mesh,
// mesh2, light_source, or a shape not supported yet).
ShapeParser shape_parser(Kw k);

// Shape keywords recognised but not supported yet: skipped, and reported by name and
// location if they reach the scene.
bool unsupported_shape_keyword(Kw k);

// Shapes with a parser of their own file.
Geometry parse_julia_fractal(Parser& p, const Token& kw);  // shapes_julia.cpp
Geometry parse_bicubic_patch(Parser& p, const Token& kw);  // shapes_bicubic.cpp
Geometry parse_height_field(Parser& p, const Token& kw);  // shapes_height_field.cpp
Geometry parse_sphere_sweep(Parser& p, const Token& kw);  // shapes_sphere_sweep.cpp
Geometry parse_ovus(Parser& p, const Token& kw);          // shapes_sphere_sweep.cpp
// parametric { ... } (parser/parametric.cpp)
Geometry parse_parametric(Parser& p, const Token& kw);
// contained_by { box { a, b } | sphere { c, r } } after the keyword (isosurface, parametric).
void parse_contained_by(Parser& p, bool& sphere, Vec3& box_lo, Vec3& box_hi, Vec3& center, double& radius);

}  // namespace pov::parse
