#pragma once
// POV-Ray's anti-aliasing test (docs/povray-3.7.md §5, §6): both colours are decoded from the
// scene's working gamma, encoded with Antialias_Gamma (default 2.5), and compared by
// |dr| + |dg| + |db| + |dt| >= threshold. The transmit term only counts when an alpha
// channel is rendered (without one POV-Ray's transmit is always 0).
// The encoding costs two pow() per channel, so callers encode each sample once
// (AaMetric::Encoded) and compare the encoded values.
#include <cmath>
#include <limits>
#include <optional>

#include "tracer/render/integrator.hpp"
#include "tracer/render/render_settings.hpp"

namespace pov::trace {

class AaMetric {
public:
    // A colour in the metric's space (transmit as is).
    struct Encoded {
        double r = 0.0, g = 0.0, b = 0.0, t = 0.0;
    };

    AaMetric(const RenderSettings& s, std::optional<double> working_gamma)
        : threshold_(s.aa_threshold),
          decode_(working_gamma.value_or(1.0)),
          encode_(s.aa_gamma > 0.0 ? 1.0 / s.aa_gamma : 1.0),
          use_transmit_(s.alpha) {}

    double encode(double v) const {
        if (decode_ != 1.0) v = std::pow(std::max(v, 0.0), decode_);
        if (encode_ != 1.0) v = std::pow(std::max(v, 0.0), encode_);
        return v;
    }
    // Each channel's encoding is remembered per thread: neighbouring pixels of a background
    // or a flat colour repeat their values, and the pow() is then skipped (same value and
    // exponents, so the same result; on an empty 1280x960 frame the pow() calls were 30% of
    // the CPU time).
    Encoded encode(const TraceColour& c) const {
        static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
        struct Memo {
            double decode, encode;
            double in[3] = {kNaN, kNaN, kNaN}, out[3] = {0.0, 0.0, 0.0};  // NaN never compares equal
        };
        thread_local Memo m{0.0, 0.0};
        if (m.decode != decode_ || m.encode != encode_) m = Memo{decode_, encode_};
        auto channel = [&](int k, double v) {
            if (!(v == m.in[k])) {
                m.in[k] = v;
                m.out[k] = encode(v);
            }
            return m.out[k];
        };
        return {channel(0, c.rgb.r), channel(1, c.rgb.g), channel(2, c.rgb.b), use_transmit_ ? c.transmit : 0.0};
    }
    double distance(const Encoded& a, const Encoded& b) const {
        return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) + std::abs(a.t - b.t);
    }
    bool differs(const Encoded& a, const Encoded& b) const { return distance(a, b) >= threshold_; }
    bool differs(const TraceColour& a, const TraceColour& b) const {
        return differs(encode(a), encode(b));
    }
    double threshold() const { return threshold_; }

private:
    double threshold_, decode_, encode_;
    bool use_transmit_;
};

}  // namespace pov::trace
