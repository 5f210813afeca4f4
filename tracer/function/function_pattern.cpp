// The `function` pattern (POV-Ray 3.7 pattern/pattern.cpp, function_pattern): the user
// function at the warped point, values above 1 wrapped by fmod; the frequency/phase/wave
// step that follows treats the rest as for every pattern.
#include <cmath>

#include "tracer/function/program.hpp"
#include "tracer/texture/pattern_funcs.hpp"

namespace pov::tex {

double raw_function(const Vec3& p, const PatternEval& pat) {
    if (!pat.function) return 0.0;
    double v = (*pat.function)(p.x, p.y, p.z);
    if (std::isnan(v)) v = 0.0;  // never let a domain error reach a colour
    return v > 1.0 ? std::fmod(v, 1.0) : v;
}

}  // namespace pov::tex
