#pragma once
// Participating media as written in the scene (interior{ media{} } and top-level media{}):
// plain values; the tracer's render form is tracer/render/media.hpp (docs/media.md).
#include <memory>
#include <vector>

#include "scene/color.hpp"
#include "scene/diagnostic.hpp"

namespace pov {

struct Pigment;

struct Media {
    // POV-Ray 3.5+ defaults (the parser sets the pre-3.5 ones: method 1, intervals 10,
    // samples 1,1, for #version < 3.5).
    int method = 3;
    int intervals = 1;
    int min_samples = 10, max_samples = 10;
    double confidence = 0.9;
    double variance = 1.0 / 128.0;
    double ratio = 0.9;
    double aa_threshold = 0.1;
    int aa_level = 3;
    double jitter = 0.0;
    RGB absorption{0.0}, emission{0.0}, scattering{0.0};
    int scattering_type = 1;  // 1 isotropic, 2 Mie hazy, 3 Mie murky, 4 Rayleigh, 5 Henyey-Greenstein
    double eccentricity = 0.0;
    double extinction = 1.0;  // scattering's contribution to extinction
    // density{} blocks, multiplied; pigments whose patterns are in world space (moved with
    // the object and the media's own transforms). Empty: constant density 1.
    std::vector<std::shared_ptr<const Pigment>> density;
    SourceLoc where;
};

}  // namespace pov
