#pragma once
// global_settings { radiosity { ... } } as parsed (docs/radiosity.md). The defaults are
// POV-Ray 3.7's.
#include <string>

namespace pov {

struct RadiositySettings {
    bool enabled = false;  // a radiosity{} block was given
    double brightness = 1.0;
    int count = 35;                 // rays per sample at bounce 0
    int direction_pool = 1600;      // count's second value: the size of the direction sequence
    double error_bound = 1.8;
    double gray_threshold = 0.0;
    double low_error_factor = 0.5;  // error_bound factor during the pretrace
    double minimum_reuse = 0.015;
    double maximum_reuse = 0.2;
    int nearest_count = 5;
    int nearest_count_adaptive = 0;  // nearest_count's second value (adaptive pretrace), 0 = off
    int recursion_limit = 2;
    double max_sample = -1.0;        // <= 0: no limit on a sample ray's brightness
    double adc_bailout = 0.01;
    bool normal = false;             // sample around the perturbed normal
    bool media = false;              // sample rays see media
    bool subsurface = false;         // accepted (no subsurface scattering in povtrace)
    double pretrace_start = 0.08;
    double pretrace_end = 0.04;
    bool always_sample = false;
    double default_importance = 1.0;  // top-level radiosity { importance }
};

}  // namespace pov
