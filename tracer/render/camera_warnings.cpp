#include "tracer/render/camera_warnings.hpp"

namespace pov::trace {

std::vector<std::string> camera_warnings(const RenderScene& rs) {
    std::vector<std::string> out;
    const Scene& s = rs.scene();
    const bool atmosphere = !s.atmosphere.fogs.empty() || !s.atmosphere.rainbows.empty() ||
                            !s.atmospheric_media.empty();
    if (!atmosphere || s.camera.kind == Camera::Kind::Mesh) return out;
    for (const auto& c : rs.containing(s.camera.location))
        if (!c.info->flags.hollow) {
            out.push_back("the camera is inside a non-hollow object: fog, rainbow and atmospheric media do "
                          "not show on the rays inside it (add 'hollow' to the object)");
            break;
        }
    return out;
}

}  // namespace pov::trace
