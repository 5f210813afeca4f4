#pragma once
// bicubic_patch: POV-Ray 3.7's subdivision of the patch (bicubic_patch.cpp, docs/shapes.md).
#include <memory>

#include "scene/object.hpp"

namespace pov::trace {

// The sub-patches POV-Ray's subdivision stops at (flat enough, or u_steps / v_steps levels
// deep), each as the two triangles POV-Ray intersects, with the patch's exact unit normals
// at their corners (blended by barycentrics, as POV-Ray does) and the uv_vectors' uv.
std::shared_ptr<const MeshData> tessellate_bicubic_patch(const BicubicPatch& b);

}  // namespace pov::trace
