// bicubic_patch as POV-Ray 3.7 renders it (shape/bezier.cpp, docs/shapes.md): the patch is
// split by de Casteljau halving, in u and v together while both step counts allow, then in
// the one that is left, until a sub-patch is flat enough (all 16 control points within
// `flatness` of the plane through three of its corners) or u_steps / v_steps levels deep. Each
// leaf is intersected as two triangles of its corners, (u0,v0) (u0,v1) (u1,v1) and
// (u0,v0) (u1,v1) (u1,v0), shaded with the patch's exact normals at those corners. Types 0 and
// 1 give the same leaves (0 subdivides per ray, 1 once), so both are built once here.
#include "tracer/geometry/bicubic_patch.hpp"

#include <array>
#include <cmath>

namespace pov::trace {

namespace {

using Patch = Vec3[4][4];

constexpr double kBezierEpsilon = 1e-10;  // POV-Ray's BEZIER_EPSILON
constexpr double kEpsilon = 1e-10;        // POV-Ray's EPSILON

// Halve the cubic a b c d at t = 1/2: left l[0..3], right r[0..3].
void halve(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Vec3* l, Vec3* r) {
    const Vec3 ab = 0.5 * (a + b), bc = 0.5 * (b + c), cd = 0.5 * (c + d);
    const Vec3 abc = 0.5 * (ab + bc), bcd = 0.5 * (bc + cd), m = 0.5 * (abc + bcd);
    l[0] = a, l[1] = ab, l[2] = abc, l[3] = m;
    r[0] = m, r[1] = bcd, r[2] = cd, r[3] = d;
}

// split along u (the first index)
void split_u(const Patch& p, Patch& lo, Patch& hi) {
    for (int j = 0; j < 4; ++j) {
        Vec3 l[4], r[4];
        halve(p[0][j], p[1][j], p[2][j], p[3][j], l, r);
        for (int i = 0; i < 4; ++i) {
            lo[i][j] = l[i];
            hi[i][j] = r[i];
        }
    }
}
// split along v (the second index)
void split_v(const Patch& p, Patch& lo, Patch& hi) {
    for (int i = 0; i < 4; ++i) halve(p[i][0], p[i][1], p[i][2], p[i][3], lo[i], hi[i]);
}

// The patch's unit normal at (u, v) from its tangents; <1,0,0> where they degenerate.
Vec3 patch_normal(const Patch& cp, double u, double v) {
    const double C[4] = {1, 3, 3, 1};
    auto basis = [&](double t, double* b, double* db) {
        const double s = 1.0 - t;
        const double tp[4] = {1, t, t * t, t * t * t}, sp[4] = {1, s, s * s, s * s * s};
        for (int i = 0; i < 4; ++i) {
            b[i] = C[i] * tp[i] * sp[3 - i];
            const double dt = i > 0 ? i * tp[i - 1] * sp[3 - i] : 0.0;
            const double ds = i < 3 ? -(3 - i) * tp[i] * sp[2 - i] : 0.0;
            db[i] = C[i] * (dt + ds);
        }
    };
    double bu[4], dbu[4], bv[4], dbv[4];
    basis(u, bu, dbu);
    basis(v, bv, dbv);
    Vec3 tu(0.0), tv(0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            tu += dbu[i] * bv[j] * cp[i][j];
            tv += bu[i] * dbv[j] * cp[i][j];
        }
    const Vec3 n = glm::cross(tu, tv);
    const double nn = glm::dot(n, n);
    if (nn > kBezierEpsilon * glm::dot(tu, tu) * glm::dot(tv, tv)) return n / std::sqrt(nn);
    return Vec3(1.0, 0.0, 0.0);
}

// POV-Ray's flatness measure: the largest distance of a control point from the plane of three
// distinct corners; negative when no three distinct corners are found.
double flatness_of(const Patch& p) {
    auto far = [](const Vec3& a, const Vec3& b) { return std::abs(glm::length(a - b)) >= kEpsilon; };
    Vec3 v0 = p[0][0], v1 = p[0][3], v2;
    if (!far(v0, v1)) {
        v1 = p[3][3];
        if (!far(v0, v1)) return -1.0;
        v2 = p[3][0];
        if (!far(v1, v2)) return -1.0;
    } else {
        v2 = p[3][0];
        if (!far(v0, v1)) {  // (kept as POV-Ray tests it)
            v2 = p[3][3];
            if (!far(v0, v2) || !far(v1, v2)) return -1.0;
        } else if (!far(v1, v2)) {
            return -1.0;
        }
    }
    const Vec3 a = v0 - v1, b = v2 - v1;
    Vec3 n = glm::cross(a, b);
    const double len2 = glm::dot(n, n);
    if (len2 <= kBezierEpsilon * glm::dot(a, a) * glm::dot(b, b)) return -1.0;
    n /= std::sqrt(len2);
    const double d = -glm::dot(n, v0);
    double dist = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) dist = std::max(dist, std::abs(glm::dot(n, p[i][j]) + d));
    return dist;
}

struct PatchMeshBuilder {
    const BicubicPatch& b;
    Patch cp;
    MeshData& m;

    Vec2 st_of(double u, double v) const {
        // POV-Ray maps (v, u) bilinearly onto the uv_vectors quadrilateral
        const Vec2 u1 = b.st[0] + v * (b.st[1] - b.st[0]);
        const Vec2 u2 = b.st[3] + v * (b.st[2] - b.st[3]);
        return u1 + u * (u2 - u1);
    }

    int vertex(const Vec3& p, double u, double v) {
        m.vertices.push_back(p);
        m.normals.push_back(patch_normal(cp, u, v));
        m.uvs.push_back(st_of(u, v));
        return int(m.vertices.size()) - 1;
    }

    void leaf(const Patch& p, double u0, double u1, double v0, double v1) {
        const int a = vertex(p[0][0], u0, v0), c = vertex(p[0][3], u0, v1), e = vertex(p[3][3], u1, v1),
                  g = vertex(p[3][0], u1, v0);
        for (const auto& tri : {std::array<int, 3>{a, c, e}, std::array<int, 3>{a, e, g}}) {
            MeshData::Face f;
            for (int k = 0; k < 3; ++k) f.v[k] = f.n[k] = f.uv[k] = tri[std::size_t(k)];
            m.faces.push_back(f);
        }
    }

    void build(const Patch& p, double u0, double u1, double v0, double v1, int depth) {
        const double fl = flatness_of(p);
        if ((fl >= 0.0 && fl < b.flatness) || (depth >= b.u_steps && depth >= b.v_steps)) {
            leaf(p, u0, u1, v0, v1);
            return;
        }
        const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
        Patch lo, hi;
        if (depth >= b.u_steps) {
            split_v(p, lo, hi);
            build(lo, u0, u1, v0, vm, depth + 1);
            build(hi, u0, u1, vm, v1, depth + 1);
        } else if (depth >= b.v_steps) {
            split_u(p, lo, hi);
            build(lo, u0, um, v0, v1, depth + 1);
            build(hi, um, u1, v0, v1, depth + 1);
        } else {
            split_u(p, lo, hi);
            Patch ll, lh, hl, hh;
            split_v(lo, ll, lh);
            split_v(hi, hl, hh);
            build(ll, u0, um, v0, vm, depth + 1);
            build(lh, u0, um, vm, v1, depth + 1);
            build(hl, um, u1, v0, vm, depth + 1);
            build(hh, um, u1, vm, v1, depth + 1);
        }
    }
};

}  // namespace

std::shared_ptr<const MeshData> tessellate_bicubic_patch(const BicubicPatch& b) {
    auto m = std::make_shared<MeshData>();
    PatchMeshBuilder bl{b, {}, *m};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) bl.cp[i][j] = b.p[i][j];
    bl.build(bl.cp, 0.0, 1.0, 0.0, 1.0, 0);
    return m;
}

}  // namespace pov::trace
