#pragma once
// Basic math types shared by every layer. Geometry is double precision throughout.
#include <glm/glm.hpp>

namespace pov {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat4 = glm::dmat4;

// An affine transform kept together with its exact inverse. Composition multiplies
// both matrices so the inverse never has to be recomputed from a product.
// Convention: column vectors (glm), so `m * p` maps object space to world space.
struct Transform {
    Mat4 m{1.0};
    Mat4 inv{1.0};
    bool identity = true;

    static Transform translate(const Vec3& v);
    static Transform scale(const Vec3& v);          // components must be non-zero
    // POV-Ray `rotate <x,y,z>` in degrees: about x first, then y, then z.
    static Transform rotate(const Vec3& degrees);
    static Transform axis_rotate(const Vec3& axis, double degrees);
    // POV-Ray `matrix <m00,m01,m02, m10,m11,m12, m20,m21,m22, m30,m31,m32>`
    // (row-vector convention: p' = p * M). Throws std::domain_error if singular.
    static Transform from_pov_matrix(const double v[12]);

    // Apply `*this` first, then `next`.
    Transform then(const Transform& next) const;
    Transform inverse() const;

    Vec3 point(const Vec3& p) const { return Vec3(m * Vec4(p, 1.0)); }
    Vec3 vector(const Vec3& v) const { return Vec3(m * Vec4(v, 0.0)); }
    // Normals transform with the inverse transpose (not normalised here).
    Vec3 normal(const Vec3& n) const { return Vec3(glm::transpose(inv) * Vec4(n, 0.0)); }
    Vec3 inv_point(const Vec3& p) const { return Vec3(inv * Vec4(p, 1.0)); }
    Vec3 inv_vector(const Vec3& v) const { return Vec3(inv * Vec4(v, 0.0)); }
    Vec3 inv_normal(const Vec3& n) const { return Vec3(glm::transpose(m) * Vec4(n, 0.0)); }
};

}  // namespace pov
