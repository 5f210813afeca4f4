// global_settings { radiosity { ... } } and the object's radiosity { importance } with POV-Ray
// 3.7's checks and messages (docs/radiosity.md).
#include <algorithm>
#include <cmath>

#include "parser/parser.hpp"

namespace pov::parse {

void Parser::parse_radiosity_settings() {
    expect('{', "after radiosity");
    BarrierScope blocks(*this, false);
    RadiositySettings& r = scene_.settings.radiosity;
    r.enabled = true;
    bool min_set = false, max_set = false;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in radiosity");
        switch (t.kw) {
            case Kw::k_load_file:
            case Kw::k_save_file:
                // POV-Ray 3.7 takes these from the command line / INI only and ignores them here.
                warning(t, "in POV-Ray 3.7 '" + t.text +
                               "' belongs on the command line or in an INI file; ignored here");
                parse_string();
                break;
            case Kw::k_always_sample: r.always_sample = parse_float() != 0.0; break;
            case Kw::k_pretrace_start:
                r.pretrace_start = parse_float();
                if (!(r.pretrace_start > 0.0 && r.pretrace_start <= 1.0))
                    error(t, "radiosity pretrace start must be greater than 0 and no higher than 1");
                break;
            case Kw::k_pretrace_end:
                r.pretrace_end = parse_float();
                if (!(r.pretrace_end > 0.0 && r.pretrace_end <= 1.0))
                    error(t, "radiosity pretrace end must be greater than 0 and no higher than 1");
                break;
            case Kw::k_brightness:
                r.brightness = parse_float();
                if (!(r.brightness > 0.0)) error(t, "radiosity brightness must be a positive number");
                break;
            case Kw::k_count: {
                const double c = parse_float();
                if (!(c >= 1.0) || c > 1e7) error(t, "radiosity count must be a positive number");
                r.count = int(c);
                optional_comma();
                r.direction_pool = std::max(1600, r.count);
                if (starts_expression(peek())) {
                    const double p = parse_float();
                    if (!(p >= r.count) || p > 1e8)
                        error(t, "radiosity count can not be more than the direction pool size (count's 2nd value)");
                    r.direction_pool = int(p);
                }
                break;
            }
            case Kw::k_error_bound:
                r.error_bound = parse_float();
                if (!(r.error_bound > 0.0)) error(t, "radiosity error bound must be a positive number");
                break;
            case Kw::k_gray_threshold:
                r.gray_threshold = parse_float();
                if (!(r.gray_threshold >= 0.0 && r.gray_threshold <= 1.0))
                    error(t, "radiosity gray threshold must be from 0.0 to 1.0");
                break;
            case Kw::k_low_error_factor:
                r.low_error_factor = parse_float();
                if (!(r.low_error_factor > 0.0)) error(t, "radiosity low error factor must be a positive number");
                break;
            case Kw::k_maximum_reuse:
                max_set = true;
                r.maximum_reuse = parse_float();
                if (!(r.maximum_reuse > 0.0)) error(t, "radiosity maximum reuse must be a positive number");
                break;
            case Kw::k_minimum_reuse:
                min_set = true;
                r.minimum_reuse = parse_float();
                if (!(r.minimum_reuse >= 0.0)) error(t, "radiosity minimum reuse can not be a negative number");
                break;
            case Kw::k_nearest_count: {
                const double n = parse_float();
                if (!(n >= 1.0 && n < 21.0)) error(t, "radiosity nearest count must be a value from 1 to 20");
                r.nearest_count = int(n);
                optional_comma();
                r.nearest_count_adaptive = 0;
                if (starts_expression(peek())) {
                    const double a = parse_float();
                    if (!(a >= 0.0 && int(a) < r.nearest_count))
                        error(t, "radiosity nearest count for adaptive pretrace must be non-negative and smaller "
                                 "than the general nearest count");
                    r.nearest_count_adaptive = int(a);
                }
                break;
            }
            case Kw::k_recursion_limit: {
                const double n = parse_float();
                if (!(n >= 1.0 && n < 21.0)) error(t, "radiosity recursion limit must be in the range 1 to 20");
                r.recursion_limit = int(n);
                break;
            }
            case Kw::k_max_sample: r.max_sample = parse_float(); break;
            case Kw::k_adc_bailout:
                r.adc_bailout = parse_float();
                if (!(r.adc_bailout > 0.0)) error(t, "ADC bailout must be a positive number");
                break;
            case Kw::k_normal: r.normal = parse_float() != 0.0; break;
            case Kw::k_media: r.media = parse_float() != 0.0; break;
            case Kw::k_subsurface: r.subsurface = parse_float() != 0.0; break;
            default: error(t, "unexpected '" + t.text + "' in radiosity");
        }
    }
    if (r.pretrace_end > r.pretrace_start)
        error(peek(), "radiosity pretrace end must be smaller than or equal to pretrace start");
    // POV-Ray's end-of-parse checks on the reuse pair (the one not given gives way).
    if (r.minimum_reuse > r.maximum_reuse * 0.5) {
        if (!min_set) {
            r.minimum_reuse = r.maximum_reuse * 0.5;
            warning(peek(), "radiosity maximum_reuse should be significantly larger than minimum_reuse; "
                            "minimum_reuse decreased");
        } else if (!max_set) {
            r.maximum_reuse = r.minimum_reuse * 2.0;
            warning(peek(), "radiosity maximum_reuse should be significantly larger than minimum_reuse; "
                            "maximum_reuse increased");
        } else if (r.minimum_reuse >= r.maximum_reuse) {
            error(peek(), "radiosity maximum_reuse must be larger than minimum_reuse");
        } else {
            warning(peek(), "radiosity maximum_reuse should be significantly larger than minimum_reuse");
        }
    }
}

float Parser::parse_radiosity_importance() {
    expect('{', "after radiosity");
    float importance = -1.0f;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (!t.is(Kw::k_importance)) error(t, "unexpected '" + t.text + "' in radiosity");
        const double v = parse_float();
        if (!(v > 0.0 && v <= 1.0)) error(t, "radiosity importance must be greater than 0.0 and at most 1.0");
        importance = float(v);
    }
    return importance;
}

}  // namespace pov::parse
