#pragma once
// POV-Ray's anti-aliasing test (facts sections 5, 6): both colours are decoded from the
// scene's working gamma, encoded with Antialias_Gamma (default 2.5), and compared by
// |dr| + |dg| + |db| + |dt| >= threshold. The transmit term only counts when an alpha
// channel is rendered (without one POV-Ray's transmit is always 0).
#include <cmath>
#include <optional>

#include "tracer/render/integrator.hpp"
#include "tracer/render/render_settings.hpp"

namespace pov::trace {

class AaMetric {
public:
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
    double distance(const TraceColour& a, const TraceColour& b) const {
        double d = std::abs(encode(a.rgb.r) - encode(b.rgb.r)) +
                   std::abs(encode(a.rgb.g) - encode(b.rgb.g)) +
                   std::abs(encode(a.rgb.b) - encode(b.rgb.b));
        if (use_transmit_) d += std::abs(a.transmit - b.transmit);
        return d;
    }
    bool differs(const TraceColour& a, const TraceColour& b) const {
        return distance(a, b) >= threshold_;
    }

private:
    double threshold_, decode_, encode_;
    bool use_transmit_;
};

}  // namespace pov::trace
