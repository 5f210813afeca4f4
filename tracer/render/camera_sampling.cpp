// One image-plane sample: a camera ray (POV-Ray's TracePixel), or the focal-blur loop with
// its confidence test (TraceRayWithFocalBlur). All randomness is seeded from (x, y).
#include <cmath>

#include "tracer/render/integrator.hpp"

namespace pov::trace {

namespace {
constexpr uint64_t kAreaLightSalt = 0x61726561ull;   // "area"
constexpr uint64_t kFocalSalt = 0x666f63616cull;     // "focal"
}  // namespace

TraceColour Integrator::sample(double x, double y, RayCounts& counts) const {
    TraceContext ctx;
    ctx.counts = &counts;
    ctx.rng = Rng(hash_position(x, y, kAreaLightSalt));
    ctx.alpha_background = settings_.alpha;
    return camera_.focal_blur() ? sample_focal_blur(x, y, ctx) : sample_pinhole(x, y, ctx);
}

TraceColour Integrator::sample_pinhole(double x, double y, TraceContext& ctx) const {
    const Ray ray = camera_.ray(x, y);
    ++ctx.counts->camera;
    // Orthographic rays start all over the image plane: find their media each time.
    const InteriorStack media = camera_.orthographic() ? media_at(ray.origin) : camera_media_;
    return trace(ray, ctx, 0, 1.0, media, RayKind::Camera, false);
}

TraceColour Integrator::sample_focal_blur(double x, double y, TraceContext& ctx) const {
    const int max_samples = camera_.blur_samples_max();
    const int min_samples = camera_.blur_samples_min();
    const std::vector<int>& steps = camera_.samples_per_step();
    RGB sum(0.0), sum2(0.0);
    double tsum = 0.0, tsum2 = 0.0;
    int n = 0;
    size_t step = 0;
    do {
        int batch = 4;
        if (step < steps.size() && steps[step] > 0) batch = steps[step++];
        for (int i = 0; i < batch && n < max_samples; ++i, ++n) {
            // As POV-Ray: each sample also moves to a jittered cell of a 16 x 16 sub-pixel
            // grid (so focal blur anti-aliases too), then jitters its aperture point.
            constexpr int kSubGrid = 16;
            Rng r(hash_position(x, y, kFocalSalt + uint64_t(n)));
            const int dxi = int(r.next() * kSubGrid), dyi = int(r.next() * kSubGrid);
            const double sx = x + (2.0 * dxi + 1.0) / (2.0 * kSubGrid) - 0.5 + (r.next() - 0.5) / kSubGrid;
            const double sy = y + (2.0 * dyi + 1.0) / (2.0 * kSubGrid) - 0.5 + (r.next() - 0.5) / kSubGrid;
            double jx, jy;
            jitter2d(sx, sy, kFocalSalt, jx, jy);
            const Ray ray = camera_.blur_ray(sx, sy, n, jx, jy);
            ++ctx.counts->camera;
            const TraceColour c =
                trace(ray, ctx, 0, 1.0, media_at(ray.origin), RayKind::Camera, false);
            sum += c.rgb;
            sum2 += c.rgb * c.rgb;
            tsum += c.transmit;
            tsum2 += c.transmit * c.transmit;
        }
        // Stop once the variance of the mean is small in every channel.
        const double dn = n;
        const RGB var = (sum2 / dn - (sum / dn) * (sum / dn)) / dn;
        const double tvar = (tsum2 / dn - (tsum / dn) * (tsum / dn)) / dn;
        const double thr = camera_.threshold(n);
        if (n >= min_samples && std::abs(var.r) < thr && std::abs(var.g) < thr &&
            std::abs(var.b) < thr && std::abs(tvar) < thr)
            break;
    } while (n < max_samples);
    return {sum / double(n), tsum / double(n)};
}

}  // namespace pov::trace
