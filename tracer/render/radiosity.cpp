// POV-Ray 3.7's radiosity (docs/radiosity.md): the per-bounce settings, the irradiance cache
// look-up with its error metric and weights, the sample gathering and the pretrace passes.
#include "tracer/render/radiosity.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tracer/render/integrator.hpp"
#include "tracer/render/optics.hpp"
#include "tracer/render/random.hpp"

namespace pov::trace {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNearEpsilon = 1e-6;      // below this distance a sample is "at" the point
constexpr double kInFrontLimit = -0.05;    // how far in front of the point a sample may lie
constexpr double kWeightEpsilon = 0.001;   // smaller reuse weights are dropped
constexpr double kLowWeight = 0.25;        // rays weighing less get a larger error bound
constexpr double kOverfill = 8.0;         // POV-Ray's octree overfill factor below bounce 0
constexpr int kPretraceTile = 32;          // pretrace tile size in pixels (POV-Ray's block size)
constexpr uint64_t kDirectionSalt = 0x72616469ull;  // "radi"
constexpr uint64_t kJitterSalt = 0x6a697474ull;     // "jitt"

// Radical inverse of index (from 1) in the given base: POV-Ray's Halton sequence.
double halton(size_t index, unsigned base) {
    double h = 0.0, q = 1.0 / base;
    for (size_t i = index + 1; i > 0; i /= base, q /= base) h += double(i % base) * q;
    return h;
}

bool similar(const Vec3& a, const Vec3& b) {
    return std::abs(a.x - b.x) < 1e-10 && std::abs(a.y - b.y) < 1e-10 && std::abs(a.z - b.z) < 1e-10;
}

uint64_t hash_point(const Vec3& p, uint64_t salt) {
    return mix64(mix64(mix64(mix64(bits_of(p.x)) ^ bits_of(p.y)) ^ bits_of(p.z)) ^ salt);
}

// The frame POV-Ray maps its precomputed directions to: +y becomes the normal.
struct Frame {
    Vec3 x, y, z;
    explicit Frame(const Vec3& n) : y(n) {
        const Vec3 off = std::abs(n.z) > 0.9 ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, 0.0, 1.0);
        x = glm::normalize(glm::cross(y, off));
        z = glm::normalize(glm::cross(x, y));
    }
    Vec3 map(const Vec3& v) const {
        if (y.y > 1.0 - 0.001) return v;    // within 2.56 degrees of +y: used as they are
        if (y.y < -1.0 + 0.001) return -v;  // of -y: inverted
        return x * v.x + y * v.y + z * v.z;
    }
};
}  // namespace

// ---- the sample index ----

size_t RadiositySampleIndex::CellHash::operator()(const Cell& c) const {
    return size_t(mix64(mix64(mix64(uint64_t(c.x) ^ (uint64_t(uint32_t(c.level)) << 48)) ^ uint64_t(c.y)) ^
                        uint64_t(c.z)));
}

RadiositySampleIndex::Cell RadiositySampleIndex::key(int level, const Vec3& p) {
    const double inv = std::ldexp(1.0, -level);
    auto coord = [&](double v) { return int64_t(std::floor(std::clamp(v * inv, -1e15, 1e15))); };
    return Cell{level, coord(p.x), coord(p.y), coord(p.z)};
}

void RadiositySampleIndex::add(int depth, const RadiositySample& s, double reach) {
    if (depth < 0) return;
    if (size_t(depth) >= depths_.size()) depths_.resize(size_t(depth) + 1);
    Depth& d = depths_[size_t(depth)];
    const uint32_t index = uint32_t(d.samples.size());
    d.samples.push_back(s);
    d.reach.push_back(reach);
    // The size class: cells at least as large as the reach, so the sphere touches at most 3
    // per axis (a look-up scans fewer samples than with cells of twice the reach).
    int level = 0;
    std::frexp(std::max(reach, 1e-9), &level);
    level = std::clamp(level, -40, 60);
    const auto pos = std::lower_bound(d.levels.begin(), d.levels.end(), level);
    if (pos == d.levels.end() || *pos != level) d.levels.insert(pos, level);
    const Cell lo = key(level, s.point - Vec3(reach)), hi = key(level, s.point + Vec3(reach));
    for (int64_t x = lo.x; x <= hi.x; ++x)
        for (int64_t y = lo.y; y <= hi.y; ++y)
            for (int64_t z = lo.z; z <= hi.z; ++z) {
                CellList& c = d.cells[Cell{level, x, y, z}];
                c.x.push_back(s.point.x);
                c.y.push_back(s.point.y);
                c.z.push_back(s.point.z);
                c.harmonic_mean.push_back(s.harmonic_mean);
                c.index.push_back(index);
            }
}

void RadiositySampleIndex::merge(const RadiositySampleIndex& other) {
    for (size_t depth = 0; depth < other.depths_.size(); ++depth) {
        const Depth& d = other.depths_[depth];
        for (size_t i = 0; i < d.samples.size(); ++i) add(int(depth), d.samples[i], d.reach[i]);
    }
}

size_t RadiositySampleIndex::size() const {
    size_t n = 0;
    for (const Depth& d : depths_) n += d.samples.size();
    return n;
}

// ---- the per-bounce settings (POV-Ray's GetRecursionSettings) ----

Radiosity::Radiosity(const RadiositySettings& s, const Vec3& camera_location, double default_importance,
                     int reference_rays)
    : s_(s), camera_(camera_location), default_importance_(default_importance),
      reference_rays_(std::max(0, reference_rays)) {
    for (int depth = 0; depth < std::max(1, s_.recursion_limit); ++depth) {
        Bounce b;
        b.rays = std::max(5, int(s_.count * std::pow(0.5, depth)));
        b.reuse_count = depth == 0 ? s_.nearest_count : depth == 1 ? std::min(2, s_.nearest_count) : 1;
        b.error_factor = std::pow(2.0, depth);
        b.min_reuse = s_.minimum_reuse * std::pow(2.0, depth);
        b.max_reuse = s_.maximum_reuse * std::pow(2.0, depth);
        b.trace_level = int(1.5 * (depth + 1));
        b.weight = std::pow(0.5 * s_.brightness, depth + 1);
        // The radius (times the harmonic mean distance) within which the index must find a
        // sample: POV-Ray files a sample in the octree node that holds the sphere of radius
        // error_bound * 2^depth * harmonic mean, divided by 8 below the first bounce (its
        // "octree overfill factor": deeper look-ups see only the samples near them, which
        // POV-Ray chose for speed). The grid's cells also yield samples somewhat farther out,
        // as POV-Ray's nodes do.
        b.reach_factor = s_.error_bound * b.error_factor / (depth == 0 ? 1.0 : kOverfill);
        bounce_.push_back(b);
    }
    // POV-Ray's cosine-weighted Halton directions (bases 2 and 3), around +y.
    const size_t pool = size_t(std::max(s_.direction_pool, s_.count));
    directions_.reserve(pool);
    for (size_t i = 0; i < pool; ++i) {
        const double r = std::sqrt(halton(i, 2));
        const double theta = 2.0 * std::numbers::pi * halton(i, 3);
        const double x = r * std::cos(theta), z = r * std::sin(theta);
        directions_.emplace_back(x, std::sqrt(std::max(0.0, 1.0 - x * x - z * z)), z);
    }
}

// ---- look-up (POV-Ray's FindReusableBlock / AverageNearBlock) ----

double Radiosity::reuse(const RadiositySampleIndex& idx, int depth, const Vec3& p, const Vec3& n, double bound,
                        bool final_pass, RGB& sum) const {
    double weights = 0.0;
    idx.visit(depth, p, bound, [&](const RadiositySample& s) {
        const Vec3 delta = p - s.point;
        const double dist = std::sqrt(glm::dot(delta, delta));
        double ri = s.harmonic_mean;
        const bool apart = dist > kNearEpsilon;
        Vec3 unit(0.0);
        if (apart) {
            unit = delta / dist;
            // Less reach towards the nearest surface the sample saw.
            const double c = glm::dot(s.to_nearest, unit);
            if (c > 0.0) ri = c * s.nearest + (1.0 - c) * ri;
        }
        if (!(dist < ri * bound)) return;
        const double error = dist / ri + 2.0 * std::sqrt(std::abs(1.0 - glm::dot(n, s.normal)));
        if (!(error < bound)) return;
        double in_front = 1.0;
        if (apart) {
            const Vec3 half = n + s.normal;
            const double hl = glm::length(half);
            if (!(hl > 0.0)) return;
            in_front = glm::dot(unit, half) / hl;
        }
        if (!(in_front > kInFrontLimit)) return;
        const double t = error / bound;
        double w;
        if (!final_pass || depth > 0) {
            w = 1.0 - t;  // linear
        } else {          // the final pass at depth 0: a smooth (pseudo-sigmoid) fall-off
            w = t < 0.5 ? 1.0 - (2.0 * t) * (2.0 * t) / 2.0 : (2.0 * (1.0 - t)) * (2.0 * (1.0 - t)) / 2.0;
        }
        if (in_front <= 0.0) w *= 1.0 - in_front / kInFrontLimit;
        if (!(w > kWeightEpsilon)) return;
        w *= s.quality;
        sum += s.irradiance * w;
        weights += w;
    });
    return weights;
}

RGB Radiosity::ambient(const Integrator& integ, const Vec3& p, const Vec3& raw_normal, const Vec3& layer_normal,
                       double weight, TraceContext& ctx) const {
    RadiosityRayState& st = ctx.rad;
    const int depth = std::min(st.depth, int(bounce_.size()) - 1);
    const Bounce& b = bounce_[size_t(depth)];
    const Vec3 n = s_.normal ? layer_normal : raw_normal;
    if (reference_rays_ > 0) {  // the reference mode: no cache
        const RGB amb = reference_gather(integ, p, raw_normal, n, ctx);
        return (amb * (1.0 - s_.gray_threshold) + RGB(s_.gray_threshold * grey(amb))) * s_.brightness;
    }
    double bound = st.final_pass ? s_.error_bound : s_.error_bound * s_.low_error_factor;
    if (weight < kLowWeight) bound += kLowWeight - weight;
    bound *= b.error_factor;

    RGB sum(0.0);
    double w = reuse(cache_, depth, p, n, bound, st.final_pass, sum);
    if (st.local) w += reuse(*st.local, depth, p, n, bound, st.final_pass, sum);
    if (depth == 0 && st.stats) {
        ++st.stats->queries;
        st.stats->reuse += 4.0 * w;
    }
    RGB amb = w > 0.0 ? sum / w : RGB(0.0);
    if (!(w * 4.0 >= b.reuse_count || (st.final_pass && !s_.always_sample && w > 0.0))) {
        RGB gathered(0.0);
        const double q = gather(integ, p, raw_normal, n, gathered, ctx);
        amb = w > 0.0 ? (amb * w + gathered * q) / (w + q) : gathered;
        w += q;
    }
    st.quality = std::min(4.0 * w / b.reuse_count, st.quality);
    amb = amb * (1.0 - s_.gray_threshold) + RGB(s_.gray_threshold * grey(amb));
    return amb * s_.brightness;
}

// ---- gathering (POV-Ray's GatherLight) ----

double Radiosity::gather(const Integrator& integ, const Vec3& p, const Vec3& raw_normal, const Vec3& normal,
                         RGB& irradiance, TraceContext& ctx) const {
    RadiosityRayState& st = ctx.rad;
    const int depth = st.depth;
    const Bounce& b = bounce_[size_t(depth)];
    const double to_eye = glm::length(camera_ - p);
    const double reuse_min = to_eye * b.min_reuse;
    const double reuse_max = to_eye * b.max_reuse;
    const size_t pool = directions_.size();
    const int count = int(std::min(size_t(b.rays), pool));
    // Rays start one level in (about 1.5 levels per bounce), whatever the parent ray's level.
    const int level = std::max(0, std::min(b.trace_level, integ.max_trace_level() - 1));
    const double ray_weight = std::max(s_.adc_bailout + 1e-10, b.weight);
    const double saved_quality = st.quality;
    const bool saved_alpha = ctx.alpha_background;
    ctx.alpha_background = false;

    // The direction sequence starts at a place fixed by the point (POV-Ray continues where
    // the thread's previous sample stopped, which depends on the render order).
    size_t next = size_t(hash_point(p, kDirectionSalt ^ uint64_t(depth)) % pool);
    bool use_raw = similar(raw_normal, normal);
    Frame frame(use_raw ? raw_normal : normal);
    size_t remaining = use_raw ? pool : std::min(size_t(count) * 5, pool);
    auto next_direction = [&](Vec3& dir) {
        while (remaining > 0) {
            dir = frame.map(direction(next++));
            --remaining;
            if (use_raw || glm::dot(dir, raw_normal) > 0.0) return true;
        }
        return false;
    };

    RGB sum(0.0);
    double quality_sum = 0.0, inverse_sum = 0.0, smallest = 2e10;
    Vec3 nearest_dir(0.0);
    int ok = 0, ok_raw = 0;
    const InteriorStack no_media{};  // POV-Ray's sample rays start with no containing interiors
    for (int i = 0; i < count; ++i) {
        Vec3 dir;
        bool have = next_direction(dir);
        if (!have && !use_raw) {  // out of directions above the surface: retry around the raw normal
            use_raw = true;
            frame = Frame(raw_normal);
            remaining = pool;
            have = next_direction(dir);
        }
        if (!have) break;
        ++ok;
        if (use_raw) ++ok_raw;
        st.quality = 1.0;
        st.depth = depth + 1;
        st.gather = true;
        st.importance_queried = count > 1 ? float(i) / float(count - 1) : 0.0f;
        st.importance_found = float(default_importance_);
        st.hit_depth = kInfinity;
        const TraceColour c = integ.trace(Ray{p, dir}, ctx, level, ray_weight, no_media, RayKind::Radiosity, false);
        st.gather = false;
        st.depth = depth;
        double hit = st.hit_depth;
        if (st.importance_found >= st.importance_queried) {
            double quality = st.quality;
            if (st.importance_found < 1.0f) {
                const double last = std::floor(double(st.importance_found) * (count - 1));
                quality *= double(count) / (last + 1.0);
            }
            RGB col = c.rgb;
            const double brightest = max3(col);
            if (s_.max_sample > 0.0 && brightest > s_.max_sample) col *= s_.max_sample / brightest;
            quality_sum += quality;
            sum += col * quality;
        }
        if (hit < smallest) {
            smallest = hit;
            nearest_dir = dir;
        }
        inverse_sum += 1.0 / hit;
    }
    ctx.alpha_background = saved_alpha;
    const double quality = ok > 0 ? quality_sum / ok : 0.0;
    irradiance = quality_sum == 0.0 ? sum : sum / quality_sum;
    double mean = inverse_sum > 0.0 ? ok / inverse_sum : kInfinity;
    // A sample almost touching another surface is numerically suspect: not kept.
    if (ok > 0 && smallest > reuse_max * 0.0001) {
        mean = std::clamp(mean, reuse_min, reuse_max);
        RadiositySample s;
        s.point = p;
        s.normal = ok_raw > ok - ok_raw ? raw_normal : normal;
        s.to_nearest = nearest_dir;
        s.irradiance = irradiance;
        s.harmonic_mean = mean;
        s.nearest = smallest;
        s.quality = quality;
        if (!st.local) {
            st.owned = std::make_shared<RadiositySampleIndex>();
            st.local = st.owned.get();
        }
        st.local->add(depth, s, mean * b.reach_factor);
    }
    st.quality = std::max(saved_quality, quality);
    return quality;
}

// ---- the reference mode (docs/radiosity.md, "Reference mode") ----

// The irradiance the cache approximates, estimated without it: at depth 0 `reference_rays_`
// cosine-weighted directions (the Halton points in bases 2 and 3, shifted by a random offset
// per shading point), deeper one random cosine-weighted direction, so that the bounces form
// paths and the cost stays linear in the recursion limit. The rays are the sample rays of the
// cached mode (same level, weight, interiors and ray kind); importance is not applied (every
// ray counts), max_sample is.
RGB Radiosity::reference_gather(const Integrator& integ, const Vec3& p, const Vec3& raw_normal, const Vec3& normal,
                                TraceContext& ctx) const {
    RadiosityRayState& st = ctx.rad;
    const int depth = st.depth;
    const Bounce& b = bounce_[size_t(std::min(depth, int(bounce_.size()) - 1))];
    const int rays = depth == 0 ? reference_rays_ : 1;
    const int level = std::max(0, std::min(b.trace_level, integ.max_trace_level() - 1));
    const double ray_weight = std::max(s_.adc_bailout + 1e-10, b.weight);
    const bool perturbed = !similar(raw_normal, normal);
    const Frame frame(normal);
    const double du = ctx.rng.next(), dv = ctx.rng.next();
    const bool saved_alpha = ctx.alpha_background;
    ctx.alpha_background = false;
    const InteriorStack no_media{};
    RGB sum(0.0);
    int used = 0;
    for (int i = 0; used < rays && i < 8 * rays; ++i) {
        double u, v;
        if (rays > 1) {
            u = halton(size_t(i), 2) + du;
            v = halton(size_t(i), 3) + dv;
            u -= std::floor(u);
            v -= std::floor(v);
        } else {
            u = ctx.rng.next();
            v = ctx.rng.next();
        }
        const double r = std::sqrt(u), theta = 2.0 * std::numbers::pi * v;
        const Vec3 dir = frame.map(Vec3(r * std::cos(theta), std::sqrt(std::max(0.0, 1.0 - u)), r * std::sin(theta)));
        if (perturbed && !(glm::dot(dir, raw_normal) > 0.0)) continue;  // below the true surface
        ++used;
        st.depth = depth + 1;
        st.gather = true;
        st.importance_queried = 0.0f;
        st.importance_found = 1.0f;
        st.hit_depth = kInfinity;
        const TraceColour c = integ.trace(Ray{p, dir}, ctx, level, ray_weight, no_media, RayKind::Radiosity, false);
        st.gather = false;
        st.depth = depth;
        RGB col = c.rgb;
        const double brightest = max3(col);
        if (s_.max_sample > 0.0 && brightest > s_.max_sample) col *= s_.max_sample / brightest;
        sum += col;
    }
    ctx.alpha_background = saved_alpha;
    return used > 0 ? sum / double(used) : RGB(0.0);
}

// ---- the pretrace (POV-Ray's RadiosityTask, with a fixed tile order) ----

void Radiosity::pretrace(const Integrator& integ, const RenderSettings& rs, RayCounts& counts) {
    if (reference_rays_ > 0) return;  // the reference mode has no cache to fill
    const double max_wh = std::max(rs.width, rs.height);
    double start = max_wh * s_.pretrace_start;
    const double end = std::max(1.0, max_wh * s_.pretrace_end);
    int steps = int(std::floor(std::log(start / end) / std::log(2.0) + (1.0 - 1e-10))) + 1;
    constexpr int kMaxSteps = 60;
    if (steps > kMaxSteps) {
        steps = kMaxSteps;
        start = end * std::pow(2.0, steps);
    }
    struct TileState {
        int x0, y0, x1, y1;
        bool active = true;
    };
    std::vector<TileState> tiles;
    for (int y = 0; y < rs.height; y += kPretraceTile)
        for (int x = 0; x < rs.width; x += kPretraceTile)
            tiles.push_back({x, y, std::min(rs.width, x + kPretraceTile), std::min(rs.height, y + kPretraceTile)});
    const int coverage = s_.nearest_count_adaptive;
    // After the pretrace steps, one more pass over every pixel centre with the final pass's
    // rules: the samples POV-Ray's final render takes itself (and shares within its tile) are
    // taken here, tile by tile, so the render proper only reads the cache.
    for (int pass = 0; pass <= steps; ++pass) {
        const bool final_rules = pass == steps;
        const double size = final_rules ? 1.0 : std::max(start * std::pow(0.5, pass), end);
        const double jitter = final_rules ? 0.0 : std::min(1.0, size / 2.0);
        const double offset = (size - 1.0) / 2.0;
        if (final_rules)
            for (TileState& t : tiles) t.active = true;
        std::vector<RadiositySampleIndex> found(tiles.size());
        std::vector<RadiosityTileStats> stats(tiles.size());
        std::vector<RayCounts> rays(tiles.size());
        std::vector<int> pixels(tiles.size(), 0);
        tbb::parallel_for(size_t(0), tiles.size(), [&](size_t ti) {
            const TileState& t = tiles[ti];
            if (!t.active) return;
            RadiosityRayState state;
            state.pretrace = true;
            state.final_pass = final_rules;
            state.local = &found[ti];
            state.stats = &stats[ti];
            // The mosaic: a global grid of `size` pixels, so the positions do not depend on tiles.
            const double sx = std::ceil((t.x0 - 0.5) / size) * size;
            const double sy = std::ceil((t.y0 - 0.5) / size) * size;
            for (double y = sy; y < t.y1; y += size)
                for (double x = sx; x < t.x1; x += size) {
                    Rng rng(hash_position(x, y, kJitterSalt ^ uint64_t(pass)));
                    const double jx = jitter > 0.0 ? jitter * (2.0 * rng.next() - 1.0) : 0.0;
                    const double jy = jitter > 0.0 ? jitter * (2.0 * rng.next() - 1.0) : 0.0;
                    integ.sample(x + offset + jx, y + offset + jy, rays[ti], &state);
                    ++pixels[ti];
                }
        });
        for (size_t ti = 0; ti < tiles.size(); ++ti) {
            cache_.merge(found[ti]);
            counts.camera += rays[ti].camera;
            counts.reflected += rays[ti].reflected;
            counts.refracted += rays[ti].refracted;
            counts.shadow += rays[ti].shadow;
            TileState& t = tiles[ti];
            if (!t.active) continue;
            // POV-Ray's rule for another pass over this part of the image.
            bool again = true;
            if (pixels[ti] >= 9) {
                if (stats[ti].queries == 0) again = false;
                else if (coverage != 0 && stats[ti].reuse / double(stats[ti].queries) >= coverage) again = false;
            }
            t.active = again;
        }
    }
}

}  // namespace pov::trace
