#pragma once
// The `text` object (parser/text.cpp).
#include "parser/parser.hpp"

namespace pov::parse {

// Reads text's items after its '{' (the object modifiers follow): a union of glyph prisms.
Geometry parse_text(Parser& p, const Token& kw);

}  // namespace pov::parse
