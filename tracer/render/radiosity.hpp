#pragma once
// POV-Ray 3.7's radiosity: Ward's irradiance cache, filled by pretrace passes over a coarse
// pixel mosaic and read in the final render (docs/radiosity.md).
//
// Determinism: every pretrace pass traces a fixed set of positions, tile by tile; a tile sees
// the samples of the earlier passes (read only) plus its own new ones, and after the pass the
// tiles' new samples join the cache in tile order. The final render only reads the cache; a
// sample it has to take lives in a list private to that one image sample. Nothing depends on
// the thread count or on which thread traced what.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

#include "scene/color.hpp"
#include "scene/math.hpp"
#include "scene/radiosity.hpp"

namespace pov::trace {

class Integrator;
struct TraceContext;
struct RayCounts;
struct RenderSettings;

// One cached irradiance sample (POV-Ray's ot_block).
struct RadiositySample {
    Vec3 point{0.0};
    Vec3 normal{0.0};      // the normal it was gathered around
    Vec3 to_nearest{0.0};  // direction of the nearest surface seen
    RGB irradiance{0.0};   // mean colour seen by the sample rays (cosine weighted by the directions)
    double harmonic_mean = 0.0;  // harmonic mean distance of the hits, clamped to the reuse bounds
    double nearest = 0.0;        // nearest hit distance
    double quality = 1.0;
};

// Samples of one bounce depth each, with a grid index per size class: a sample is filed in
// every cell of the class its sphere of influence overlaps (cells at least as large as the
// sphere's radius: at most 3 per axis), so a look-up reads one cell per class. A cell keeps
// what the first distance test needs in arrays, tested in chunks the compiler vectorises. The
// visiting order is the insertion order: deterministic.
class RadiositySampleIndex {
public:
    void add(int depth, const RadiositySample& s, double reach);
    // Calls f(sample) for every sample of `depth` whose reach may cover p and that lies
    // closer to p than its harmonic mean distance times `bound`.
    template <class F>
    void visit(int depth, const Vec3& p, double bound, F&& f) const {
        if (depth < 0 || size_t(depth) >= depths_.size()) return;
        const Depth& d = depths_[size_t(depth)];
        for (int level : d.levels) {
            const auto it = d.cells.find(key(level, p));
            if (it == d.cells.end()) continue;
            const CellList& c = it->second;
            const size_t n = c.index.size();
            for (size_t base = 0; base < n; base += kChunk) {
                const size_t m = std::min(kChunk, n - base);
                bool near[kChunk];
                for (size_t k = 0; k < m; ++k) {
                    const double dx = p.x - c.x[base + k], dy = p.y - c.y[base + k], dz = p.z - c.z[base + k];
                    const double quick = c.harmonic_mean[base + k] * bound;
                    near[k] = dx * dx + dy * dy + dz * dz < quick * quick;
                }
                for (size_t k = 0; k < m; ++k)
                    if (near[k]) f(d.samples[c.index[base + k]]);
            }
        }
    }
    // Every sample whose reach covers p (for tests).
    template <class F>
    void visit(int depth, const Vec3& p, F&& f) const {
        visit(depth, p, std::numeric_limits<double>::infinity(), f);
    }
    // Appends all of `other`'s samples, depth by depth, in their order.
    void merge(const RadiositySampleIndex& other);
    size_t size() const;
    bool empty() const { return size() == 0; }
    size_t size(int depth) const {
        return depth >= 0 && size_t(depth) < depths_.size() ? depths_[size_t(depth)].samples.size() : 0;
    }

private:
    static constexpr size_t kChunk = 16;
    struct Cell {
        int level;
        int64_t x, y, z;
        bool operator==(const Cell&) const = default;
    };
    // The samples filed in one cell, in insertion order: their points and harmonic mean
    // distances (for the first test) and their places in Depth::samples.
    struct CellList {
        std::vector<double> x, y, z, harmonic_mean;
        std::vector<uint32_t> index;
    };
    struct CellHash {
        size_t operator()(const Cell& c) const;
    };
    struct Depth {
        std::vector<RadiositySample> samples;
        std::vector<double> reach;
        std::vector<int> levels;  // sorted size classes in use
        std::unordered_map<Cell, CellList, CellHash> cells;
    };
    static Cell key(int level, const Vec3& p);
    std::vector<Depth> depths_;
};

// Counts of one pretrace tile's top-level look-ups (adaptive pretrace, nearest_count's second value).
struct RadiosityTileStats {
    long queries = 0;
    double reuse = 0.0;
};

// Per-ray radiosity state, carried in the TraceContext.
struct RadiosityRayState {
    int depth = 0;                // bounce depth: 0 for camera rays and what they spawn
    bool pretrace = false;        // tracing a pretrace position
    bool final_pass = true;       // false while pretracing
    bool gather = false;          // the next trace() is a sample ray: record its hit
    float importance_queried = -1.0f;
    float importance_found = 1.0f;
    double hit_depth = 0.0;       // distance to what the sample ray hit (huge: nothing)
    double quality = 1.0;
    RadiositySampleIndex* local = nullptr;         // this tile's / image sample's own new samples
    std::shared_ptr<RadiositySampleIndex> owned;  // the final pass's list, made when needed
    RadiosityTileStats* stats = nullptr;
};

class Radiosity {
public:
    Radiosity(const RadiositySettings& s, const Vec3& camera_location, double default_importance,
              int reference_rays = 0);

    const RadiositySettings& settings() const { return s_; }
    bool volume() const { return s_.media; }
    // The reference mode (no cache, no pretrace): rays per shading point at depth 0, or 0.
    int reference_rays() const { return reference_rays_; }

    // POV-Ray's ComputeAmbient: the irradiance at p for the normals given (facing the ray);
    // `weight` is the ray weight times the largest share the result can have in the pixel.
    RGB ambient(const Integrator& integ, const Vec3& p, const Vec3& raw_normal, const Vec3& layer_normal,
                double weight, TraceContext& ctx) const;

    // The pretrace passes (parallel over fixed tiles, merged in tile order).
    void pretrace(const Integrator& integ, const RenderSettings& rs, RayCounts& counts);

    const RadiositySampleIndex& cache() const { return cache_; }
    // For tests: add samples as if a pretrace pass had produced them.
    void add_to_cache(const RadiositySampleIndex& more) { cache_.merge(more); }

    // The importance of what a sample ray hit (objects' radiosity { importance }).
    float importance(float object_importance) const {
        return object_importance >= 0.0f ? object_importance : float(default_importance_);
    }

private:
    struct Bounce {
        int rays = 35;
        int reuse_count = 5;
        double error_factor = 1.0;
        double min_reuse = 0.015, max_reuse = 0.2;
        int trace_level = 1;
        double weight = 0.5;
        double reach_factor = 1.0;  // sphere of influence / harmonic mean distance, for the index
    };
    // The weighted mean of the cached samples usable at p (POV-Ray's FindReusableBlock).
    double reuse(const RadiositySampleIndex& idx, int depth, const Vec3& p, const Vec3& n, double bound,
                 bool final_pass, RGB& sum) const;
    // Shoots the sample rays and caches the result (POV-Ray's GatherLight); returns the quality.
    double gather(const Integrator& integ, const Vec3& p, const Vec3& raw_normal, const Vec3& normal,
                  RGB& irradiance, TraceContext& ctx) const;
    // The reference mode's estimate of the same irradiance: `reference_rays_` stratified
    // cosine-weighted rays at depth 0, one random ray deeper.
    RGB reference_gather(const Integrator& integ, const Vec3& p, const Vec3& raw_normal, const Vec3& normal,
                         TraceContext& ctx) const;
    Vec3 direction(size_t i) const { return directions_[i % directions_.size()]; }

    RadiositySettings s_;
    Vec3 camera_;
    double default_importance_ = 1.0;
    int reference_rays_ = 0;
    std::vector<Bounce> bounce_;
    std::vector<Vec3> directions_;  // the cosine-weighted direction sequence (+y is the normal)
    RadiositySampleIndex cache_;
};

}  // namespace pov::trace
