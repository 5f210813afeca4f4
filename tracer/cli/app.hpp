#pragma once
#include <string>
#include <vector>

namespace pov::cli {

// The whole povtrace run: options -> parse -> prepare -> render -> write.
// Returns the process exit code (0 ok, 1 any error). Messages go to stderr.
int run(const std::vector<std::string>& args);

}  // namespace pov::cli
