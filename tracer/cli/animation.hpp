#pragma once
// POV-Ray 3.7's animation loop, worked out before any frame is parsed: which frames are
// rendered, each frame's clock, the SDL values (clock_delta, frame_number, ...) and the frame
// file names (docs/animation.md).
#include <string>
#include <vector>

#include "tracer/cli/options.hpp"

namespace pov::cli {

struct AnimationPlan {
    bool animated = false;       // false: a still (POV-Ray: no frame range, or 0..0 or 1..1)
    int initial_frame = 0, final_frame = 0;  // final_frame is one more than given with +KC
    double initial_clock = 0.0, final_clock = 0.0, clock_delta = 0.0;
    int subset_start = 0, subset_end = 0;    // frames rendered: subset_start, +step, ... <= subset_end
    int frame_step = 1;
    int digits = 0;                          // frame number width in file names (of final_frame)

    std::vector<int> frames() const;
    double clock(int frame) const;
    int total_frames() const { return subset_end - subset_start + 1; }  // POV-Ray's "of N"
};

AnimationPlan plan_animation(const AnimationOptions& a);

// The SDL's view of one frame (or of a still): what clock, clock_delta, clock_on, frame_number,
// initial_frame, final_frame, initial_clock and final_clock read.
struct FrameValues {
    double clock = 0.0, clock_delta = 0.0, initial_clock = 0.0, final_clock = 0.0;
    double frame_number = 0.0, initial_frame = 0.0, final_frame = 0.0;
    bool clock_on = false;
};

FrameValues still_values(const Options& o);
FrameValues frame_values(const AnimationPlan& plan, int frame);

// POV-Ray's name for frame `frame`: the output name (or the scene's name) without the type's
// extension, the frame number zero-padded to `digits`, then the extension.
std::string frame_output_path(const Options& o, int frame, int digits);

}  // namespace pov::cli
