#include "scene/pattern.hpp"

#include <array>

namespace pov {

namespace {
constexpr std::array<PatternInfo, std::size_t(PatternType::Count)> kInfo = {{
    {"", WaveType::Ramp, 0},
#define POVTRACE_PATTERN_INFO(name, wave, flags) {#name, WaveType::wave, flags},
    POVTRACE_PATTERNS(POVTRACE_PATTERN_INFO)
#undef POVTRACE_PATTERN_INFO
}};
}  // namespace

const PatternInfo& pattern_info(PatternType t) { return kInfo[std::size_t(t)]; }

PatternType pattern_from_name(const std::string& name) {
    for (std::size_t i = 1; i < kInfo.size(); ++i)
        if (name == kInfo[i].name && !(kInfo[i].flags & kInternal)) return PatternType(i);
    return PatternType::Count;
}

void Pattern::add_transform(const Transform& t) {
    if (!warps.empty() && warps.front().kind == Warp::Kind::Transform) {
        warps.front().transform = warps.front().transform.then(t);
        return;
    }
    Warp w;
    w.kind = Warp::Kind::Transform;
    w.transform = t;
    warps.insert(warps.begin(), w);
}

}  // namespace pov
