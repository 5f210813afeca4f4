#pragma once
// The SDL functions trace(object, start, direction [, normal_identifier]) and
// inside(object, point) (parser/trace.cpp).
#include "parser/parser.hpp"

namespace pov::parse {

// Reads the arguments after the `trace` keyword and returns the first intersection of the ray
// with the object (or <0,0,0>), storing the outward normal there (or <0,0,0>) in the vector
// identifier if one is given, as POV-Ray 3.7 does (docs/shapes.md).
Val parse_trace_call(Parser& p, const Token& kw);
// inside(object, point) after the keyword: 1 if the point is inside the object, else 0.
Val parse_inside_call(Parser& p, const Token& kw);

}  // namespace pov::parse
