#pragma once
// The render form of appearance: pigments, normals and textures prepared once per scene from
// the plain scene values (scene/texture.hpp) into evaluators that own their pattern, warps
// and maps. POV-Ray 3.7's Compute_Pigment (texture/pigment.cpp), Perturb_Normal
// (texture/normal.cpp) and the texture tree of ComputeOneTextureColour (render/trace.cpp).
#include <deque>
#include <map>
#include <memory>
#include <vector>

#include "scene/texture.hpp"
#include "tracer/texture/noise.hpp"
#include "tracer/texture/pattern_eval.hpp"

namespace pov::tex {

// POV-Ray's Search_Blend_Map over ascending values: at or above the last value the last
// entry; otherwise the first entry whose value is >= v and the one before it, with the
// fraction of the way between them (0 and prev == cur on an exact hit or below the first).
struct MapPick {
    int prev = 0, cur = 0;
    double f = 0.0;  // weight of cur
};
MapPick search_map(const std::vector<double>& values, double v);

// <u, v, 0> of the point being shaded (uv_mapping), from the ShadingContext.
Vec3 uv_point();

struct PigmentEval {
    bool solid = true;
    bool uv = false;             // uv_mapping: evaluated at uv_point()
    bool uses_uv = false;        // it or a part of it is uv-mapped
    RGBFT color;                 // solid
    PatternEval pat;
    std::vector<double> values;  // map values (float precision)
    std::vector<RGBFT> colors;   // colour map; empty: pigment map
    std::vector<const PigmentEval*> pigments;
    bool opaque = true;          // every colour it can return has filter = transmit = 0
    bool average = false;        // average: the weighted mean of all entries

    RGBFT eval(const Vec3& world) const { return solid ? color : eval_patterned(world); }
    RGBFT eval_patterned(const Vec3& world) const;
};

struct NormalEval {
    PatternEval pat;
    bool uv = false;        // uv_mapping
    bool uses_uv = false;
    double amount = 0.5;    // float precision
    double accuracy = 0.02;
    bool no_bump_scale = false;
    std::vector<double> slope_values;
    std::vector<Vec2> slopes;
    std::vector<double> values;               // normal_map / list
    std::vector<const NormalEval*> normals;   // null entry: no perturbation
    bool average = false;   // average: the weighted mean of every entry's perturbed normal

    // POV-Ray's Perturb_Normal: `n` (unit, facing the ray) perturbed at world point p.
    void perturb(Vec3& n, const Vec3& world) const;
};

struct LayerEval {
    const PigmentEval* pigment = nullptr;
    const NormalEval* normal = nullptr;  // null: flat
    const Finish* finish = nullptr;
};

struct TextureEval {
    std::vector<LayerEval> layers;  // plain texture, top first
    const PatternEval* pattern = nullptr;  // patterned texture
    std::vector<double> values;
    std::vector<const TextureEval*> children;
    bool opaque = false;  // shadows: some layer is opaque everywhere (every child, if patterned)
    bool average = false;  // average: the weighted mean of every child's result
    bool uv = false;       // uv_mapping: shaded at uv_point() instead of the surface point
    bool uses_uv = false;  // it or a part of it needs the surface's uv coordinates
    bool patterned() const { return pattern != nullptr; }
};

// Owns the evaluators of a scene; each scene value is prepared once (shared textures stay
// shared).
class TexturePool {
public:
    explicit TexturePool(int noise_generator = 2, int number_of_waves = kDefaultNumberOfWaves)
        : noise_generator_(noise_generator), waves_(make_wave_table(number_of_waves)) {}
    const TextureEval* texture(const Texture& t);
    const PigmentEval* pigment(const Pigment& p);
    const NormalEval* normal(const NormalPerturbation& n);
    // A pattern's evaluator with what it reads from the pool (pigment_pattern's pigment, the
    // waves table); the pool must outlive it.
    PatternEval prepare(const Pattern& p);

private:
    int noise_generator_;
    WaveTable waves_;  // waves and ripples sources for the scene's number_of_waves
    std::deque<TextureEval> textures_;
    std::deque<PigmentEval> pigments_;
    std::deque<NormalEval> normals_;
    std::deque<PatternEval> patterns_;
    std::map<const void*, const void*> done_;
};

}  // namespace pov::tex
