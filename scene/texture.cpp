#include "scene/texture.hpp"

// ColorMap::eval and Pigment::eval are implemented by the tracer's shading owner.
