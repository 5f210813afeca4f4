// area_illumination: an area light shaded from each of its grid points (POV-Ray 3.7's "full area
// lighting", trace.cpp ComputeFullAreaDiffuseLight; docs/blender.md). The shadow is the area
// light's usual one, tested from the centre; then every point of the n1 x n2 grid lights the
// surface with 1/(n1 n2) of that colour, its own direction and its own distance attenuation
// (fade, spotlight cone), each with the usual diffuse, phong and specular terms.
#include <algorithm>
#include <cmath>

#include "tracer/render/constants.hpp"
#include "tracer/render/integrator.hpp"
#include "tracer/render/optics.hpp"

namespace pov::trace {

RGB Integrator::full_area_light(const PreparedLight& pl, size_t index, const Finish& fin,
                                const Vec3& point, const Vec3& d, const Vec3& normal,
                                const RGB& pigment, double attenuation, const SurfaceInfo& info,
                                const InteriorStack& media, TraceContext& ctx, RGB* shadow_cache) const {
    const Light& l = *pl.light;
    const AreaLight& al = l.area_light;
    Vec3 ldir;
    double depth;
    light_ray(pl, point, Vec3(0.0), ldir, depth);
    // The centre's colour before attenuation (each grid point is attenuated on its own); no
    // test of the surface's side here: each grid point makes its own.
    RGB lc = l.color;
    if (!l.shadowless || pl.projector) {
        if (shadow_cache[index].r < 0.0) shadow_cache[index] = shadow_colour(pl, point, ldir, depth, lc, media, ctx);
        lc = shadow_cache[index];
    }
    if (std::abs(lc.r) < kEpsilon && std::abs(lc.g) < kEpsilon && std::abs(lc.b) < kEpsilon) return RGB(0.0);

    const int n1 = std::max(1, al.size1), n2 = std::max(1, al.size2);
    Vec3 axis1 = al.axis1, axis2 = al.axis2;
    if (al.orient) {  // as area_shadow: the light turned to face the point, square
        const double len = glm::length(axis1);
        const Vec3 up = std::abs(std::abs(ldir.z) - 1.0) < 0.01 ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, 0.0, 1.0);
        axis1 = glm::normalize(glm::cross(ldir, up)) * len;
        axis2 = glm::normalize(glm::cross(ldir, glm::normalize(axis1))) * len;
    }
    const RGB sample_colour = lc / double(n1 * n2);
    const bool phong = fin.phong > 0.0, specular = fin.specular > 0.0;
    const Vec3 mirror = d - 2.0 * glm::dot(d, normal) * normal;
    const bool phong_cutoff = !(fin.phong_size < 60.0);
    const bool highlights_allowed = !l.shadowless;
    RGB out(0.0);
    for (int v = 0; v < n2; ++v) {
        for (int u = 0; u < n1; ++u) {
            const Vec3 offset = area_offset(al, n1, n2, axis1, axis2, u, v, &ctx);
            Vec3 sdir;
            double sdepth;
            light_ray(pl, point, offset, sdir, sdepth);
            const RGB c = sample_colour * light_attenuation(pl, sdir, sdepth, point);
            const double n_dot_l = glm::dot(normal, sdir);
            bool backside = false;
            if (!info.flags.double_illuminate && n_dot_l < kEpsilon) {
                if (fin.diffuse_back == 0.0) continue;
                backside = true;
            }
            RGB acc(0.0);
            const double diffuse = backside ? fin.diffuse_back : fin.diffuse;
            if (diffuse > 0.0) {
                const double cos_in = std::abs(n_dot_l);
                double intensity = fin.brilliance != 1.0 ? std::pow(cos_in, fin.brilliance) : cos_in;
                acc += intensity * diffuse * attenuation * pigment * c;
            }
            if (highlights_allowed && !backside) {
                const RGB cs = fin.metallic > 0.0 ? c * metallic_tint(fin.metallic, n_dot_l, pigment) : c;
                if (phong) {
                    const double k = glm::dot(mirror, sdir);
                    if (k > 0.0 && (!phong_cutoff || k > 0.0008)) acc += fin.phong * std::pow(k, fin.phong_size) * cs;
                }
                if (specular) {
                    const Vec3 h = 0.5 * (sdir - d);
                    const double hl = glm::length(h);
                    if (hl > 0.0) {
                        const double k = glm::dot(h, normal) / hl;
                        if (k > 0.0) acc += fin.specular * std::pow(k, 1.0 / fin.roughness) * cs;
                    }
                }
            }
            // irid tints each grid point's terms, with the centre's direction (as POV-Ray)
            if (fin.irid > 0.0) acc *= irid_factor(fin, ldir, d, normal, point);
            out += acc;
        }
    }
    return out;
}

}  // namespace pov::trace
