#include "scene/math.hpp"

#include <cmath>
#include <stdexcept>

namespace pov {

namespace {
constexpr double kPi = 3.14159265358979323846;

Transform make(const Mat4& m, const Mat4& inv) {
    Transform t;
    t.m = m;
    t.inv = inv;
    t.identity = (m == Mat4(1.0));
    return t;
}

// Rotation by `rad` about a principal axis; the numeric form POV-Ray uses
// (its row-vector matrices transpose to these column-vector ones).
Mat4 principal_rotation(int axis, double rad) {
    const double c = std::cos(rad), s = std::sin(rad);
    Mat4 r(1.0);
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    // column-major: r[col][row]
    r[a][a] = c;
    r[b][a] = -s;
    r[a][b] = s;
    r[b][b] = c;
    return r;
}
}  // namespace

Transform Transform::translate(const Vec3& v) {
    Mat4 m(1.0), inv(1.0);
    m[3] = Vec4(v, 1.0);
    inv[3] = Vec4(-v, 1.0);
    return make(m, inv);
}

Transform Transform::scale(const Vec3& v) {
    if (v.x == 0.0 || v.y == 0.0 || v.z == 0.0) throw std::domain_error("scale by zero");
    Mat4 m(1.0), inv(1.0);
    for (int i = 0; i < 3; ++i) {
        m[i][i] = v[i];
        inv[i][i] = 1.0 / v[i];
    }
    return make(m, inv);
}

Transform Transform::rotate(const Vec3& degrees) {
    Transform t;
    for (int axis = 0; axis < 3; ++axis) {
        if (degrees[axis] == 0.0) continue;
        const double rad = degrees[axis] * kPi / 180.0;
        const Mat4 r = principal_rotation(axis, rad);
        t = t.then(make(r, glm::transpose(r)));
    }
    return t;
}

Transform Transform::axis_rotate(const Vec3& axis, double degrees) {
    const double len = glm::length(axis);
    if (len == 0.0) throw std::domain_error("rotation about a zero axis");
    const Vec3 a = axis / len;
    const double rad = degrees * kPi / 180.0;
    const double c = std::cos(rad), s = std::sin(rad), k = 1.0 - c;
    Mat4 r(1.0);
    // Rodrigues' formula, column-major r[col][row]
    r[0][0] = c + a.x * a.x * k;
    r[1][0] = a.x * a.y * k - a.z * s;
    r[2][0] = a.x * a.z * k + a.y * s;
    r[0][1] = a.y * a.x * k + a.z * s;
    r[1][1] = c + a.y * a.y * k;
    r[2][1] = a.y * a.z * k - a.x * s;
    r[0][2] = a.z * a.x * k - a.y * s;
    r[1][2] = a.z * a.y * k + a.x * s;
    r[2][2] = c + a.z * a.z * k;
    return make(r, glm::transpose(r));
}

Transform Transform::from_pov_matrix(const double v[12]) {
    Mat4 m(1.0);
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 3; ++col) m[row][col] = v[row * 3 + col];
    const double det = glm::determinant(m);
    if (!std::isfinite(det) || std::abs(det) < 1e-300) throw std::domain_error("singular matrix");
    return make(m, glm::inverse(m));
}

Transform Transform::then(const Transform& next) const {
    if (identity) return next;
    if (next.identity) return *this;
    return make(next.m * m, inv * next.inv);
}

Transform Transform::inverse() const { return make(inv, m); }

}  // namespace pov
