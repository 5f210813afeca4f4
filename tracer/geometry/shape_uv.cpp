// uv coordinates per shape (see shape_uv.hpp and docs/textures.md, "uv_mapping").
#include "tracer/geometry/shape_uv.hpp"

#include <cmath>
#include <numbers>

#include "tracer/geometry/mesh.hpp"

namespace pov::trace {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kEps = 1e-10;

// The angle of (x, z) from +x towards +z as a fraction of a turn (0 on the axis, as POV-Ray).
double turn_xz(double x, double z) {
    const double len2 = x * x + z * z;
    if (!(len2 > kEps)) return 0.0;
    const double len = std::sqrt(len2);
    double theta;
    if (z == 0.0) theta = x > 0.0 ? 0.0 : std::numbers::pi;
    else {
        theta = std::acos(x / len);
        if (z < 0.0) theta = kTwoPi - theta;
    }
    return theta / kTwoPi;
}

// Sphere: longitude from +x towards +z, latitude from the south pole (0) to the north (1),
// both of the point as seen from the centre in the sphere's own frame.
Vec2 shape_uv_of(const OvusShape& s, const Vec3& op, int) { return s.uv(op); }

Vec2 shape_uv_of(const SphereShape& s, const Vec3& op, int) {
    Vec3 d = op - s.c;
    const double len = glm::length(d);
    if (len == 0.0) return Vec2(0.0);
    d /= len;
    return {turn_xz(d.x, d.z), 0.5 + std::asin(d.y) / std::numbers::pi};
}

// Box: POV-Ray's cube map, the six faces laid out as a cross in a 4 x 3 grid.
Vec2 shape_uv_of(const BoxShape& b, const Vec3& op, int part) {
    const Vec3 p = (op - b.lo) / (b.hi - b.lo);
    switch (part) {
        case 0: return {p.z / 4.0, 1.0 / 3.0 + p.y / 3.0};                // x low
        case 1: return {3.0 / 4.0 - p.z / 4.0, 1.0 / 3.0 + p.y / 3.0};    // x high
        case 2: return {1.0 / 4.0 + p.x / 4.0, p.z / 3.0};                // y low
        case 3: return {1.0 / 4.0 + p.x / 4.0, 3.0 / 3.0 - p.z / 3.0};    // y high
        case 4: return {1.0 - p.x / 4.0, 1.0 / 3.0 + p.y / 3.0};          // z low
        default: return {1.0 / 4.0 + p.x / 4.0, 1.0 / 3.0 + p.y / 3.0};   // z high
    }
}

// Torus: u around the y axis (1 - (atan2(z, x) + pi) / 2 pi), v around the tube.
Vec2 shape_uv_of(const TorusShape& t, const Vec3& op, int) {
    const double u = 1.0 - (std::atan2(op.z, op.x) + std::numbers::pi) / kTwoPi;
    const double x = std::sqrt(op.x * op.x + op.z * op.z) - t.R;
    const double v = (std::atan2(op.y, x) + std::numbers::pi) / kTwoPi;
    return {u, v};
}

// sor: u around the axis; v from 0 to 1 over the segments, each taking an equal share; the
// caps run from -1 (base centre) to 0 and from 1 to 2 (cap centre).
Vec2 shape_uv_of(const SorShape& s, const Vec3& op, int part) {
    const double u = turn_xz(op.x, op.z);
    const int n = int(s.segs.size());
    const double r = std::sqrt(op.x * op.x + op.z * op.z);
    if (part >= 0 && part < n) {
        const double h1 = s.y0[std::size_t(part)], h2 = s.y0[std::size_t(part) + 1];
        const double per = 1.0 / n;
        return {u, (op.y - h1) / (h2 - h1) * per + part * per};
    }
    if (part == n) return {u, r / std::sqrt(s.base_r2) - 1.0};
    return {u, -r / std::sqrt(s.cap_r2) + 2.0};
}

// mesh / mesh2: the uv_vectors of the face's corners, blended by barycentric weights.
Vec2 shape_uv_of(const MeshShape& m, const Vec3& op, int part) {
    Vec2 uv(0.0);
    m.mesh->normal(part, op, uv);
    return uv;
}

template <class S>
Vec2 dispatch(const S& s, const Vec3& op, int part, const Vec3& world) {
    if constexpr (requires { shape_uv_of(s, op, part); }) return shape_uv_of(s, op, part);
    else return {world.x, world.y};  // POV-Ray's default UVCoord
}
}  // namespace

Vec2 shape_uv(const Shape& s, const Vec3& op, int part, const Vec3& world) {
    return std::visit([&](const auto& x) { return dispatch(x, op, part, world); }, s);
}

}  // namespace pov::trace
