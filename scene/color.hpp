#pragma once
#include "scene/math.hpp"

namespace pov {

using RGB = glm::dvec3;

// A POV-Ray colour: red, green, blue, filter, transmit (working-space values).
struct RGBFT {
    RGB rgb{0.0};
    double filter = 0.0;
    double transmit = 0.0;

    RGBFT() = default;
    RGBFT(RGB c, double f = 0.0, double t = 0.0) : rgb(c), filter(f), transmit(t) {}

    // Opacity for #version >= 3.7: 1 - f - t.
    double opacity() const { return 1.0 - filter - transmit; }
};

inline RGBFT lerp(const RGBFT& a, const RGBFT& b, double w) {
    return {a.rgb + (b.rgb - a.rgb) * w, a.filter + (b.filter - a.filter) * w,
            a.transmit + (b.transmit - a.transmit) * w};
}

// POV-Ray's grey value, used by adc_bailout tests.
inline double grey(const RGB& c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }

}  // namespace pov
