// One image-plane sample: a camera ray (POV-Ray's TracePixel), or the focal-blur loop with
// its confidence test (TraceRayWithFocalBlur). All randomness is a function of (x, y).
#include <cmath>

#include "tracer/render/integrator.hpp"
#include "tracer/render/pov_random.hpp"

namespace pov::trace {

namespace {
constexpr uint64_t kAreaLightSalt = 0x61726561ull;   // "area"
}  // namespace

Vec2 blur_cell_offset(int dxi, int dyi) {
    double dx = double(2 * dxi + 1) / double(2 * kBlurSubGrid) - 0.5;
    double dy = double(2 * dyi + 1) / double(2 * kBlurSubGrid) - 0.5;
    double rx, ry;
    povrand::jitter2d(dx, dy, rx, ry);
    dx += (rx - 0.5) / kBlurSubGrid;
    dy += (ry - 0.5) / kBlurSubGrid;
    return {dx, dy};
}

TraceColour Integrator::sample(double x, double y, RayCounts& counts, const RadiosityRayState* rad) const {
    TraceContext ctx;
    if (rad) ctx.rad = *rad;
    ctx.counts = &counts;
    ctx.rng = Rng(hash_position(x, y, kAreaLightSalt));
    ctx.alpha_background = settings_.alpha;
    if (camera_.mesh() && !camera_.focal_blur()) return sample_mesh_camera(x, y, ctx);
    return camera_.focal_blur() ? sample_focal_blur(x, y, ctx) : sample_pinhole(x, y, ctx);
}

// POV-Ray's TracePixel for a mesh_camera: each of the rays per pixel that finds a face is
// traced (no farther than the camera's maximum distance) and the traced ones are averaged;
// none traced: black and fully transparent.
TraceColour Integrator::sample_mesh_camera(double x, double y, TraceContext& ctx) const {
    TraceColour sum{RGB(0.0), 0.0};
    int traced = 0;
    for (int n = 0; n < camera_.rays_per_pixel(); ++n) {
        Ray ray;
        if (!camera_.mesh_ray(x, y, n, ray)) continue;
        ++ctx.counts->camera;
        const TraceColour c = trace(ray, ctx, 0, 1.0, media_at(ray.origin), RayKind::Camera, false,
                                    camera_.max_distance());
        sum.rgb += c.rgb;
        sum.transmit += c.transmit;
        ++traced;
    }
    if (traced == 0) return TraceColour{RGB(0.0), 1.0};
    return {sum.rgb / double(traced), sum.transmit / double(traced)};
}

TraceColour Integrator::sample_pinhole(double x, double y, TraceContext& ctx) const {
    Ray ray;
    // Outside a fisheye's or omnimax's image circle POV-Ray traces nothing: black, transparent.
    if (!camera_.try_ray(x, y, ray)) return TraceColour{RGB(0.0), 1.0};
    ++ctx.counts->camera;
    // Orthographic (and cylinder 3, 4) rays start all over the image plane: find their media
    // each time.
    const InteriorStack media = camera_.moving_origin() ? media_at(ray.origin) : camera_media_;
    return trace(ray, ctx, 0, 1.0, media, RayKind::Camera, false);
}

TraceColour Integrator::sample_focal_blur(double x, double y, TraceContext& ctx) const {
    // POV-Ray's TraceRayWithFocalBlur, step for step, so that every pixel draws the same
    // sample positions as POV-Ray: its blur noise is a fixed function of the position.
    const int max_samples = camera_.blur_samples_max();
    const int min_samples = camera_.blur_samples_min();
    const std::vector<int>& steps = camera_.samples_per_step();
    const int seed = povrand::focal_seed(x, y);
    RGB sum(0.0), sum2(0.0);
    double tsum = 0.0, tvsum = 0.0, tsum2 = 0.0;  // transmit: of the colour, of the variance
    int n = 0;
    size_t step = 0;
    do {
        int batch = 4;
        if (step < steps.size() && steps[step] > 0) batch = steps[step++];
        for (int i = 0; i < batch && n < max_samples; ++i, ++n) {
            // Each sample also moves to a cell of a 16 x 16 sub-pixel grid, picked from the
            // permutation, plus a jitter looked up from the cell (POV-Ray subtracts 0.5
            // from a value already in [-0.5, 0.5]: the offset is in [-1, 0] cells).
            const int dxi = povrand::permutation(seed + n) % kBlurSubGrid;
            const int dyi = povrand::permutation(seed + n + 1) % kBlurSubGrid;
            const Vec2 cell = blur_cell_offset_[size_t(dyi * kBlurSubGrid + dxi)];
            const double sx = x + cell.x, sy = y + cell.y;
            Ray ray;
            double max_distance = 0.0;  // trace's default
            if (camera_.mesh()) {
                // mesh_camera (POV-Ray 3.7): the sample's sub-pixel position and its number
                // choose the face (the number is the mesh of type 0 and the face-list offset
                // of type 1); no lens. A sample without a face counts as transparent black
                // in the variance and in the number of samples, not in the colour.
                if (!camera_.mesh_ray(sx, sy, n, ray)) ray.dir = Vec3(0.0);
                max_distance = camera_.max_distance();
            } else {
                // The aperture jitter is looked up at POV-Ray's shifted position (its camera
                // ray code moves x by +1/2 and y by -1/2 before jittering).
                double jx, jy;
                povrand::jitter2d(sx + 0.5, sy - 0.5, jx, jy);
                ray = camera_.blur_ray(sx, sy, n, jx, jy);
            }
            TraceColour c{RGB(0.0), 1.0};  // no ray there (fisheye circle, no mesh face)
            if (ray.dir != Vec3(0.0)) {
                ++ctx.counts->camera;
                c = trace(ray, ctx, 0, 1.0, media_at(ray.origin), RayKind::Camera, false, max_distance);
            }
            sum += c.rgb;
            sum2 += c.rgb * c.rgb;
            const bool traced = ray.dir != Vec3(0.0);
            if (traced || !camera_.mesh()) tsum += c.transmit;
            // The variance's transmit: a traced ray reports none without an alpha channel;
            // a sample with no ray is POV-Ray's explicit transparent black.
            const double tv = (traced && !settings_.alpha) ? 0.0 : c.transmit;
            tvsum += tv;
            tsum2 += tv * tv;
        }
        // Stop once the variance of the mean is small in every channel. A traced ray's
        // transmit only counts with an alpha channel: without one POV-Ray's rays report no
        // background transmit (measured: with it counted, horizon pixels mixing sky and
        // floor took more samples than POV-Ray's). A sample with no ray counts its 1.
        const double dn = n;
        const RGB var = (sum2 / dn - (sum / dn) * (sum / dn)) / dn;
        const double tvar = (tsum2 / dn - (tvsum / dn) * (tvsum / dn)) / dn;
        const double thr = camera_.threshold(n);
        if (n >= min_samples && std::abs(var.r) < thr && std::abs(var.g) < thr &&
            std::abs(var.b) < thr && std::abs(tvar) < thr)
            break;
    } while (n < max_samples);
    return {sum / double(n), tsum / double(n)};
}

}  // namespace pov::trace
