#include "scene/texture.hpp"

#include <cmath>
#include <initializer_list>
#include <utility>

namespace pov {

// POV-Ray's blend-map search: at or above the last value -> last entry; otherwise the first
// entry whose value is >= v, blended with its predecessor; an exact hit on an entry's value
// takes that entry unblended (so two entries at one value make a sharp step).
RGBFT ColorMap::eval(double v) const {
    if (entries.empty()) return RGBFT();
    const size_t last = entries.size() - 1;
    if (v >= entries[last].value) return entries[last].color;
    size_t cur = 0;
    size_t prev = 0;
    while (v > entries[cur].value) {
        prev = cur;
        ++cur;
    }
    if (v == entries[cur].value || prev == cur) return entries[cur].color;
    const double span = entries[cur].value - entries[prev].value;
    const double w = (v - entries[prev].value) / span;
    // POV-Ray computes cur*w + prev*(1-w) on all five channels.
    const RGBFT& a = entries[prev].color;
    const RGBFT& b = entries[cur].color;
    return {b.rgb * w + a.rgb * (1.0 - w), b.filter * w + a.filter * (1.0 - w),
            b.transmit * w + a.transmit * (1.0 - w)};
}

namespace {
ColorMap make(std::initializer_list<std::pair<double, RGB>> e) {
    ColorMap m;
    for (const auto& [v, c] : e) m.entries.push_back({v, RGBFT(c)});
    return m;
}
}  // namespace

ColorMap default_color_map(PatternType t) {
    const RGB red(1, 0, 0), green(0, 1, 0), blue(0, 0, 1), white(1.0);
    const ColorMap hex = make({{0.0, blue}, {1.0, green}, {2.0, red}});
    const ColorMap cubic = make({{0.0, red}, {1.0, green}, {1.0, blue}, {1.0, RGB(1, 1, 0)}, {1.0, RGB(0, 1, 1)},
                                 {2.0, RGB(1, 0, 1)}});
    switch (t) {
        case PatternType::bozo:
            return make({{0.4, white}, {0.4, green}, {0.6, green}, {0.6, blue}, {0.8, blue}, {0.8, red}});
        case PatternType::brick: return make({{0.0, RGB(0.5)}, {1.0, RGB(0.6, 0.15, 0.15)}});
        case PatternType::wood: return make({{0.6, RGB(0.666, 0.312, 0.2)}, {0.6, RGB(0.4, 0.1333, 0.066)}});
        case PatternType::radial:
            return make({{0.0, RGB(0, 1, 1)}, {0.333, RGB(1, 1, 0)}, {0.666, RGB(1, 0, 1)}, {1.0, RGB(0, 1, 1)}});
        case PatternType::agate:
            return make({{0.0, white}, {0.5, RGB(0.95, 0.75, 0.5)}, {0.5, RGB(0.9, 0.7, 0.5)}, {0.6, RGB(0.9, 0.7, 0.4)},
                         {0.6, RGB(1.0, 0.7, 0.4)}, {1.0, RGB(0.6, 0.3, 0.0)}});
        case PatternType::marble: return make({{0.0, RGB(0.9, 0.8, 0.8)}, {0.9, RGB(0.9, 0.08, 0.08)}, {0.9, RGB(0.0)}});
        case PatternType::mandel:  // POV-Ray gives it only to exponent 2 (see PigmentEval)
            return make({{0.001, RGB(0.0)}, {0.001, RGB(0, 1, 1)}, {0.012, RGB(1, 1, 0)}, {0.015, RGB(1, 0, 1)},
                         {0.1, RGB(0, 1, 1)}});
        case PatternType::hexagon: return hex;
        case PatternType::checker: case PatternType::object: return make({{0.0, blue}, {1.0, green}});
        case PatternType::square: case PatternType::triangular: case PatternType::cubic: return cubic;
        default: return make({{0.0, RGB(0.0)}, {1.0, white}});
    }
}

}  // namespace pov
