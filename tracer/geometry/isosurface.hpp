#pragma once
// What an isosurface learns while rendering (isosurface.cpp): the largest gradient seen along
// rays, which POV-Ray 3.7 compares with max_gradient when the render ends.
#include <atomic>
#include <string>

#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

struct IsosurfaceStats {
    std::atomic<double> max_found{0.0};
    double max_gradient = 1.1;  // as written
    bool evaluate = false;
    void saw(double g) {
        double cur = max_found.load(std::memory_order_relaxed);
        while (g > cur && !max_found.compare_exchange_weak(cur, g, std::memory_order_relaxed)) {
        }
    }
};

// POV-Ray's advice on max_gradient after a render, "" if none (shape/isosurf.cpp, ~IsoSurface).
std::string isosurface_gradient_warning(const IsosurfaceStats& s);

}  // namespace pov::trace
