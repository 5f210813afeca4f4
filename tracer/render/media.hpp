#pragma once
// The render form of participating media (docs/media.md): each media{} prepared once, with
// its density pigments as evaluators, and the interiors that carry media. The sampling itself
// (POV-Ray 3.7's methods 1, 2 and 3 along a ray segment, light intervals of spot and cylinder
// lights, scattering phase functions) is in media.cpp, as members of the Integrator.
#include <deque>
#include <unordered_map>
#include <vector>

#include "tracer/render/chi_square.hpp"
#include "scene/scene.hpp"
#include "tracer/texture/material.hpp"

namespace pov::trace {

struct MediaEval {
    const Media* media = nullptr;
    std::vector<const tex::PigmentEval*> density;  // multiplied; empty = constant 1
    bool constant = true;     // no density at all
    bool plain = true;        // every density is a plain colour
    RGB extinction{0.0};      // absorption + extinction * scattering
    bool use_extinction = false, use_emission = false, use_scattering = false;
    // Methods 1 and 2: the variance threshold after i + 1 samples (POV-Ray's chi-square test).
    std::vector<double> sample_threshold;

    // The product of the densities at world point p (white without densities).
    RGB density_at(const Vec3& p) const;
};

// POV-Ray's phase functions without the 1/(4 pi): k(c) for c = cos(angle between the
// direction to the light and the viewing ray's direction).
double media_phase(int type, double eccentricity, double c);


class MediaSet {
public:
    MediaSet(const Scene& scene);
    bool any() const { return any_; }
    const std::vector<MediaEval>& atmosphere() const { return atmosphere_; }
    // The media of an interior (null when it has none).
    const std::vector<MediaEval>* of(const Interior* in) const {
        auto it = interiors_.find(in);
        return it == interiors_.end() ? nullptr : &it->second;
    }
    bool interior_media() const { return !interiors_.empty(); }

private:
    void add_interiors(const Object& o);
    MediaEval prepare(const Media& m);
    tex::TexturePool pool_;
    std::vector<MediaEval> atmosphere_;
    std::unordered_map<const Interior*, std::vector<MediaEval>> interiors_;
    bool any_ = false;
};

}  // namespace pov::trace
