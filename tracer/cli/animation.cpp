#include "tracer/cli/animation.hpp"

#include <algorithm>
#include <filesystem>

namespace pov::cli {

AnimationPlan plan_animation(const AnimationOptions& a) {
    AnimationPlan p;
    // POV-Ray's front end animates unless the frame range is absent, 0..0 or 1..1.
    const int given_initial = a.initial_frame.value_or(0), given_final = a.final_frame.value_or(0);
    p.animated = !((given_initial == 0 && given_final == 0) || (given_initial == 1 && given_final == 1));
    if (!p.animated) return p;
    // Its animation processing: defaults 1 and 1, negative frames are 0, final >= initial.
    p.initial_frame = std::max(a.initial_frame.value_or(1), 0);
    p.final_frame = std::max(a.final_frame.value_or(1), p.initial_frame);
    p.initial_clock = a.initial_clock.value_or(0.0);
    p.final_clock = a.final_clock.value_or(1.0);
    p.frame_step = std::max(a.frame_step, 1);
    if (a.cyclic) ++p.final_frame;  // the clock's last value is the first frame's again

    const int count = p.final_frame - p.initial_frame + 1;
    // +SF/+EF: 0 or >= 1 is a frame number, (0,1) a fraction of the frame count (not offset by
    // the initial frame, as in POV-Ray), truncated.
    auto subset_frame = [count](double v) {
        v = std::max(v, 0.0);
        if (v == 0.0 || v >= 1.0) return int(v);
        return int(double(count) * v);
    };
    p.subset_start = a.subset_start ? std::max(subset_frame(*a.subset_start), p.initial_frame) : p.initial_frame;
    if (a.subset_end)
        p.subset_end = std::max(subset_frame(*a.subset_end), p.subset_start);
    else
        p.subset_end = a.cyclic ? p.final_frame - 1 : p.final_frame;

    // POV-Ray divides by zero for a one-frame range (its clock is then NaN); povtrace keeps the
    // initial clock (docs/animation.md).
    p.clock_delta = p.final_frame > p.initial_frame
                        ? (p.final_clock - p.initial_clock) / double(p.final_frame - p.initial_frame)
                        : 0.0;
    p.digits = 1;
    for (int i = p.final_frame; i >= 10; i /= 10) ++p.digits;
    return p;
}

std::vector<int> AnimationPlan::frames() const {
    std::vector<int> out;
    if (!animated) return out;
    for (long long f = subset_start; f <= subset_end; f += frame_step) out.push_back(int(f));
    return out;
}

double AnimationPlan::clock(int frame) const {
    return clock_delta * double(frame - initial_frame) + initial_clock;
}

FrameValues still_values(const Options& o) {
    FrameValues v;  // POV-Ray declares every animation value 0 in a still
    v.clock = o.clock;
    v.clock_on = o.clock_set;
    return v;
}

FrameValues frame_values(const AnimationPlan& p, int frame) {
    FrameValues v;
    v.clock = p.clock(frame);
    v.clock_delta = p.clock_delta;
    v.initial_clock = p.initial_clock;
    v.final_clock = p.final_clock;
    v.frame_number = frame;
    v.initial_frame = p.initial_frame;
    v.final_frame = p.final_frame;
    v.clock_on = true;
    return v;
}

std::string frame_output_path(const Options& o, int frame, int digits) {
    namespace fs = std::filesystem;
    const std::string still = resolved_output_path(o);  // folder handling and the default name
    const fs::path path(still);
    std::string name = path.filename().string();
    const std::string ext = file_extension(resolved_file_type(o));
    // Drop a trailing '.' or the type's extension (case-sensitive, as POV-Ray).
    const auto dot = name.find_last_of('.');
    if (dot != std::string::npos && (dot + 1 == name.size() || name.substr(dot) == ext)) name.erase(dot);
    std::string number(size_t(std::max(digits, 0)), '0');
    for (int i = int(number.size()) - 1, f = frame; i >= 0 && f > 0; --i, f /= 10) number[size_t(i)] = char('0' + f % 10);
    return (path.parent_path() / (name + number + ext)).string();
}

}  // namespace pov::cli
