#include "tracer/geometry/halfspace_bounds.hpp"

namespace pov::trace {

namespace {
// Stand-in for an infinite side of `within`: vertices found on it mean the polytope is
// unbounded along that axis (POV-Ray's BOUND_HUGE is 2e10; any finite scene is far inside).
constexpr double kHuge = 1e12;
// More planes than this are not resolved (the vertex search is cubic in their number).
constexpr std::size_t kMaxPlanes = 48;
}  // namespace

AABB halfspace_bounds(const std::vector<HalfSpace>& input, const AABB& within) {
    if (input.empty() || within.empty()) return within;
    std::vector<HalfSpace> hs;
    for (const HalfSpace& h : input) {
        const double len = glm::length(h.n);
        if (!(len > 0.0) || !std::isfinite(len) || !std::isfinite(h.d)) return within;
        hs.push_back(HalfSpace{h.n / len, h.d / len});
    }
    // The box's six faces, an infinite side replaced by the stand-in.
    for (int i = 0; i < 3; ++i) {
        const double lo = std::isinf(within.lo[i]) ? -kHuge : within.lo[i];
        const double hi = std::isinf(within.hi[i]) ? kHuge : within.hi[i];
        Vec3 e(0.0);
        e[i] = 1.0;
        hs.push_back(HalfSpace{e, hi});
        hs.push_back(HalfSpace{-e, -lo});
    }
    if (hs.size() > kMaxPlanes) return within;
    // A vertex is where three planes with independent normals meet (Cramer's rule); it
    // counts if it lies in every half-space, with a tolerance (relative to the vertex's
    // size) generous enough that rounding never drops a true vertex: a point slightly
    // outside only enlarges the box.
    auto tolerance = [](double x) { return 1e-7 * std::max(1.0, std::abs(x)); };
    AABB box;
    double pad = 0.0;  // the largest tolerance of a vertex taken (its possible error)
    const std::size_t m = hs.size();
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = i + 1; j < m; ++j) {
            const Vec3 njk_i = glm::cross(hs[i].n, hs[j].n);
            for (std::size_t k = j + 1; k < m; ++k) {
                const double det = glm::dot(njk_i, hs[k].n);
                if (std::abs(det) < 1e-14) continue;  // (nearly) parallel: no vertex
                const Vec3 p = (hs[i].d * glm::cross(hs[j].n, hs[k].n) + hs[j].d * glm::cross(hs[k].n, hs[i].n) +
                                hs[k].d * njk_i) /
                               det;
                // an ill-conditioned vertex (planes meeting at a small angle) is less exact
                const double size = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
                const double tol = tolerance(size) / std::min(1.0, std::abs(det));
                bool in = true;
                for (const HalfSpace& h : hs)
                    if (glm::dot(h.n, p) - h.d > tol) {
                        in = false;
                        break;
                    }
                if (in) {
                    box.extend(p);
                    pad = std::max(pad, tol);
                }
            }
        }
    if (box.empty()) return within;  // empty or degenerate: keep the children's box
    // A vertex on a stand-in face: the polytope is unbounded (the far vertices' coordinates
    // are too rough to bound the other axes), so keep the children's box.
    for (int i = 0; i < 3; ++i)
        if (box.lo[i] <= -0.5 * kHuge || box.hi[i] >= 0.5 * kHuge) return within;
    AABB r;
    r.lo = glm::max(within.lo, box.lo - Vec3(pad));
    r.hi = glm::min(within.hi, box.hi + Vec3(pad));
    return r;
}

}  // namespace pov::trace
