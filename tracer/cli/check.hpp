#pragma once
// povtrace --check: parse a scene and list every feature it uses that povtrace does not
// support yet, instead of stopping at the first one as a render does.
#include <string>

#include "parser/load_scene.hpp"

namespace pov::cli {

// Prints one line per unsupported feature to stdout, in the order of first use:
//   file:line:column: unsupported: <feature>[ (<N> places)]
// (the first place it is used; N distinct places when more than one). Returns 0 when the
// scene uses none, 1 when it uses some, 2 when parsing ended in an error (printed to stderr
// as in a render, after the features found up to there).
int run_check(const std::string& input, parse::ParseOptions options);

}  // namespace pov::cli
