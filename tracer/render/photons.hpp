#pragma once
// Surface photon mapping as POV-Ray 3.7 does it (docs/photons.md): photons are shot from every
// light at every photon target, followed through refraction and reflection, stored where
// they land after at least one bounce, and gathered around shading points to add the
// caustic light through the ordinary diffuse / phong / specular terms.
#include <cstdint>
#include <memory>
#include <vector>

#include "scene/color.hpp"
#include "scene/scene.hpp"
#include "tracer/geometry/render_scene.hpp"

namespace pov::trace {

struct Photon {
    float pos[3];
    float colour[3];
    signed char theta = 0, phi = 0;  // direction towards where the photon came from (POV-Ray's 8-bit angles)
    unsigned char axis = 0;          // kd-tree split axis of this node
};

// The incoming direction POV-Ray decodes from a photon's 8-bit angles.
Vec3 photon_direction(signed char theta, signed char phi);
// ... and the angles it stores for the unit direction `d` (from the photon to its source).
void photon_angles(const Vec3& d, signed char& theta, signed char& phi);

// The photons found around a point: the nearest ones within a radius.
struct PhotonGather {
    std::vector<const Photon*> photons;
    std::vector<double> dist2;  // the (flattened) squared distances, a max-heap with photons
    double radius = 0.0;
    bool done = false;
};

class PhotonMap {
public:
    // Takes the photons and builds the kd-tree (a balanced tree stored in the array: the
    // median of each range on the axis of its largest extent).
    void build(std::vector<Photon> photons);
    // Takes photons already in that tree order, with their axis bytes (a map read from a
    // photon file, saved by POV-Ray or povtrace after building the same kind of tree).
    void adopt(std::vector<Photon> photons) { photons_ = std::move(photons); }
    size_t size() const { return photons_.size(); }
    const std::vector<Photon>& photons() const { return photons_; }

    // POV-Ray's gatherPhotons: the (up to) `max_count` nearest photons with squared distance
    // below size^2; with `flatten`, a photon's squared distance d grows by 16 |n.(x - p)| d
    // (photons off the surface's plane count as farther). Returns the count; out.radius is
    // `size`, or the distance of the farthest photon kept when more than max_count were in range.
    int gather(const Vec3& p, double size, int max_count, const Vec3* normal, bool flatten,
               PhotonGather& out) const;

    // POV-Ray's gatherPhotonsAdaptive: gathers at the minimum radius, then widens by the
    // radius step while fewer than gather_min were found and the density stays within the
    // expand thresholds.
    double gather_adaptive(const Vec3& p, const Vec3& normal, PhotonGather& out) const;

    // POV-Ray's setGatherOptions: the gather radius from `radius` or, when it is <= 0, from a
    // density estimate over sampled photons (fixed seed), times the multiplier.
    void set_gather_options(const PhotonSettings& s);
    double min_gather_radius() const { return min_radius_; }

private:
    void build_range(int start, int end);
    void gather_range(int start, int end, struct GatherQuery& q) const;
    std::vector<Photon> photons_;
    double min_radius_ = 0.0, radius_step_ = 0.0;
    int gather_steps_ = 2;
    int gather_min_ = 20, gather_max_ = 100;
    double expand_tolerance_ = 0.2;
    int expand_min_ = 35;
};

// The photons of a scene, built before rendering. Immutable afterwards and shared by the
// render threads.
class ScenePhotons {
public:
    // Shoots every light at every target (each light/target pair from its own fixed seed,
    // pairs spread over `threads` and merged in scene order: the same map for any count).
    ScenePhotons(const RenderScene& scene, int threads);
    bool active() const { return map_.size() > 0; }
    const PhotonMap& map() const { return map_; }
    size_t shot() const { return shot_; }
    double spacing() const { return spacing_; }  // the surface separation used (after `count`)

    // The photon light on one texture layer at `point` (POV-Ray's ComputePhotonDiffuseLight):
    // `layer_normal` the perturbed normal, `raw_normal` the unperturbed one facing the ray.
    // `gather` caches the photons found for the point across the layers of its texture.
    RGB layer_light(const Finish& fin, const Vec3& point, const Vec3& ray_dir, const Vec3& layer_normal,
                    const Vec3& raw_normal, const RGB& pigment, double attenuation, bool double_illuminate,
                    PhotonGather& gather) const;

    // POV-Ray's shadow rule: a shadow ray from a point that collects photons through a
    // target that photons refract through is black (those photons carry that light).
    static bool blocks_shadow(const SurfaceInfo& blocker, const Light& light);

private:
    PhotonMap map_;
    size_t shot_ = 0;
    double spacing_ = 1.0;
};

}  // namespace pov::trace
