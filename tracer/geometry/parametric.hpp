#pragma once
// The render data of a parametric surface (parametric.cpp; docs/functions.md, "Parametric").
#include <array>
#include <memory>
#include <vector>

#include "tracer/geometry/shapes.hpp"

namespace pov::fn { class Program; }

namespace pov::trace {

struct ParametricData {
    std::shared_ptr<const fn::Program> f[3];  // x, y, z of (u, v)
    Vec2 uv_lo{0.0}, uv_hi{1.0};
    bool sphere = false;
    Vec3 lo{-1.0}, hi{1.0}, c{0.0};
    double r = 1.0;
    double accuracy = 0.001, max_gradient = 1.0;
    // precompute: bounds of each coordinate per sector of the uv subdivision (sector 1 the
    // whole rectangle, 2s and 2s + 1 the halves of sector s), for sectors below 2^depth
    int precompute_depth = 0;
    bool precompute[3] = {false, false, false};
    std::array<std::vector<double>, 3> pre_lo, pre_hi;

    double eval(int k, double u, double v) const;
    Vec3 point(double u, double v) const { return Vec3(eval(0, u, v), eval(1, u, v), eval(2, u, v)); }
    // Lower and upper bounds of coordinate k over the uv rectangle, from its corners and the
    // max_gradient (POV-Ray's rule, values shifted by -accuracy as POV-Ray does).
    void bounds(int k, const Vec2& a, const Vec2& b, double& low, double& high) const;
    void build_precompute();  // fills pre_lo/pre_hi when precompute_depth > 0

private:
    void precompute_sector(std::size_t sector, std::size_t leaves, Vec2 a, Vec2 b);
};

}  // namespace pov::trace
