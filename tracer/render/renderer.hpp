#pragma once
// The Whitted integrator and the image loop. Output encoding lives in tracer/cli.
#include <atomic>
#include <cstdint>
#include <vector>

#include "scene/color.hpp"
#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/huge_pages.hpp"
#include "tracer/render/render_settings.hpp"

namespace pov::trace {

struct RayCounts {
    uint64_t camera = 0, reflected = 0, refracted = 0, shadow = 0;
};

// Linear (working-space) pixels, row 0 at the top; alpha = 1 - transmit of what was seen.
struct Image {
    int width = 0, height = 0;
    std::vector<RGB, HugePageAllocator<RGB>> color;
    std::vector<double, HugePageAllocator<double>> alpha;
};

struct RenderResult {
    Image image;
    RayCounts rays;
    double seconds = 0.0;
    int threads = 0;
    size_t photons_shot = 0, photons_stored = 0;  // the photon map (docs/photons.md)
};

RenderResult render(const RenderScene& scene, const RenderSettings& settings);

}  // namespace pov::trace
