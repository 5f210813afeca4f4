#pragma once
// POV-Ray 3.7's fake caustics (`interior { caustics N }`, docs/photons.md "Fake caustics"):
// a shadow ray through a transparent layer has the layer's filter scaled by
// 1 + |cos|^N, cos being the layer's (perturbed) normal against the shadow ray, so light
// crossing a surface head-on is brightened and grazing light is not.
#include <cmath>

namespace pov::trace {

inline double fake_caustic_factor(double cos_normal_ray, double caustics) {
    return 1.0 + std::pow(std::abs(cos_normal_ray), caustics);
}

}  // namespace pov::trace
