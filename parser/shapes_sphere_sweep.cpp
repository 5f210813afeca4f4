// sphere_sweep and ovus.
//
// sphere_sweep { linear_spline | b_spline | cubic_spline  n, <c1>, r1, ... [tolerance t] }: POV-Ray
// 3.7's Parse_Sphere_Sweep (at least 2 spheres for a linear sweep, 4 for the cubic ones).
#include "parser/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace pov::parse {

Geometry parse_sphere_sweep(Parser& p, const Token& kw) {
    SphereSweep s;
    if (p.accept(Kw::k_linear_spline)) s.spline = SweepSpline::Linear;
    else if (p.accept(Kw::k_b_spline)) s.spline = SweepSpline::BSpline;
    else if (p.accept(Kw::k_cubic_spline)) s.spline = SweepSpline::CatmullRom;
    else p.error(p.peek(), "a sphere_sweep needs its type of interpolation (linear_spline, b_spline or cubic_spline)");
    p.optional_comma();
    const Token at = p.peek();
    const double nf = p.parse_float();
    const long long n = std::isfinite(nf) && std::abs(nf) < 1e9 ? (long long)nf : -1;
    if (n < 2 || (s.spline != SweepSpline::Linear && n < 4))
        p.error(at, "too few modeling spheres for the sphere_sweep's interpolation type (" +
                        std::string(s.spline == SweepSpline::Linear ? "at least 2" : "at least 4") + ")");
    s.centers.reserve(std::size_t(std::min<long long>(n, 1 << 16)));
    s.radii.reserve(std::size_t(std::min<long long>(n, 1 << 16)));
    for (long long i = 0; i < n; ++i) {
        p.optional_comma();
        s.centers.push_back(p.parse_vector3());
        p.optional_comma();
        s.radii.push_back(p.parse_float());
    }
    if (p.accept(Kw::k_tolerance)) s.tolerance = p.parse_float();
    (void)kw;
    return s;
}

// ovus { bottom_radius, top_radius }: POV-Ray 3.7's Parse_Ovus. Both radii non-negative; a top
// radius of at least twice the bottom one makes the sphere POV-Ray substitutes (with its warning).
Geometry parse_ovus(Parser& p, const Token& kw) {
    const Token at = p.peek();
    Ovus o;
    o.bottom = p.parse_float();
    p.optional_comma();
    o.top = p.parse_float();
    if (o.top < 0.0 || o.bottom < 0.0) p.error(at, "both ovus radii must be positive");
    if (!(o.top < 2.0 * o.bottom)) {
        p.warning(kw, "ovus second radius should be less than twice the first; a sphere is used instead, as POV-Ray does");
        return Sphere{Vec3(0.0, o.bottom, 0.0), o.top};
    }
    return o;
}

}  // namespace pov::parse
