#pragma once
// Warnings about the camera that POV-Ray used to give before rendering (docs/media.md).
#include <string>
#include <vector>

#include "tracer/geometry/render_scene.hpp"

namespace pov::trace {

// "The camera is inside a non-hollow object": with fog, a rainbow or atmospheric media in
// the scene, none of them shows on the camera rays while they are inside it (POV-Ray's
// hollow rule). POV-Ray 3.6 warned; 3.7 makes the same test with the message disabled.
std::vector<std::string> camera_warnings(const RenderScene& scene);

}  // namespace pov::trace
