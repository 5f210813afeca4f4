#include "scene/camera.hpp"

#include <cmath>

namespace pov {

// Implemented by the parser owner; see camera.hpp for the order of operations.
}  // namespace pov
