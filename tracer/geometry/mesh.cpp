#include "tracer/geometry/mesh.hpp"
#include "tracer/geometry/spans.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pov::trace {

MeshAccel::MeshAccel(std::shared_ptr<const MeshData> data) : data_(std::move(data)) {
    const MeshData& m = *data_;
    auto check = [](int i, std::size_t n, bool optional) {
        if (optional && i < 0) return;
        if (i < 0 || std::size_t(i) >= n) throw std::out_of_range("mesh index out of range");
    };
    std::vector<AABB> boxes;
    boxes.reserve(m.faces.size());
    tri_.reserve(3 * m.faces.size());
    for (const MeshData::Face& f : m.faces) {
        AABB b;
        for (int k = 0; k < 3; ++k) {
            check(f.v[k], m.vertices.size(), false);
            check(f.n[k], m.normals.size(), true);
            check(f.uv[k], m.uvs.size(), true);
            check(f.tex[k], m.textures.size(), true);
            tri_.push_back(m.vertices[std::size_t(f.v[k])]);
            b.extend(tri_.back());
        }
        boxes.push_back(b);
        bounds_.extend(b);
    }
    bvh_.build(boxes, 4);
}

void MeshAccel::crossings(const Vec3& o, const Vec3& d, double wlo, double whi,
                          std::vector<Crossing>& out) const {
    out.clear();
    const RaySlab slab(o, d);
    double thi = whi;
    bvh_.traverse(slab, wlo, thi, [&](int tri) {
        const Vec3* p = &tri_[3 * std::size_t(tri)];
        double t, u, v;
        if (triangle_intersect(p[0], p[1], p[2], o, d, t, u, v) && t >= wlo && t <= whi) {
            const bool front = glm::dot(d, glm::cross(p[1] - p[0], p[2] - p[0])) < 0.0;
            out.push_back({t, tri, front});
        }
        return true;
    });
    std::sort(out.begin(), out.end(), [](const Crossing& a, const Crossing& b) {
        return a.t < b.t || (a.t == b.t && a.tri < b.tri);
    });
    std::size_t w = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (w > 0) {
            const Crossing& prev = out[w - 1];
            const double tol = 1e-12 * std::max(1.0, std::abs(out[i].t));
            if (out[i].t - prev.t <= tol && out[i].front == prev.front) continue;
        }
        out[w++] = out[i];
    }
    out.resize(w);
}

void MeshAccel::hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const {
    thread_local std::vector<Crossing> xs;
    if (!solid()) {
        crossings(o, d, wlo, whi, xs);
        for (const Crossing& c : xs) out.sheets.push_back(Sheet{c.t, Boundary{leaf, c.tri, false}});
        return;
    }
    // Parity along the whole line: the line starts and ends outside a finite mesh.
    crossings(o, d, -kInf, kInf, xs);
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
        if (!(xs[i].t < xs[i + 1].t)) continue;
        out.spans.push_back(
            Span{xs[i].t, xs[i + 1].t, Boundary{leaf, xs[i].tri, false}, Boundary{leaf, xs[i + 1].tri, false}});
    }
}

bool MeshAccel::nearest(const Vec3& o, const Vec3& d, double tmin, double tmax, double& t, int& tri) const {
    const RaySlab slab(o, d);
    // Boxes entered beyond the best t (plus a margin far above the slab test's rounding)
    // are skipped; the margin keeps equal-t ties on shared edges, so the choice is exact.
    double thi = tmax;
    tri = -1;
    bvh_.traverse(slab, tmin, thi, [&](int k) {
        const Vec3* p = &tri_[3 * std::size_t(k)];
        double tk, u, v;
        if (triangle_intersect(p[0], p[1], p[2], o, d, tk, u, v) && tk >= tmin && tk <= tmax &&
            (tri < 0 || tk < t || (tk == t && k < tri))) {
            t = tk;
            tri = k;
            thi = std::min(tmax, tk + coincidence_tolerance(tk));
        }
        return true;
    });
    return tri >= 0;
}

bool MeshAccel::any(const Vec3& o, const Vec3& d, double tmin, double tmax) const {
    const RaySlab slab(o, d);
    double thi = tmax;
    return !bvh_.traverse(slab, tmin, thi, [&](int k) {
        const Vec3* p = &tri_[3 * std::size_t(k)];
        double tk, u, v;
        return !(triangle_intersect(p[0], p[1], p[2], o, d, tk, u, v) && tk > tmin && tk < tmax);
    });
}

bool MeshAccel::inside(const Vec3& p) const {
    if (!solid()) return false;
    thread_local std::vector<Crossing> xs;
    crossings(p, data_->inside_vector, 0.0, kInf, xs);
    std::size_t n = 0;
    for (const Crossing& c : xs) n += c.t > 0.0 ? 1 : 0;
    return (n & 1) != 0;
}

Vec3 MeshAccel::geometric_normal(int tri) const {
    const Vec3* p = &tri_[3 * std::size_t(tri)];
    return glm::cross(p[1] - p[0], p[2] - p[0]);
}

bool MeshAccel::corner_textures(int tri, int tex[3]) const {
    const MeshData::Face& f = data_->faces[std::size_t(tri)];
    for (int k = 0; k < 3; ++k) tex[k] = f.tex[k];
    return !(f.tex[0] == f.tex[1] && f.tex[1] == f.tex[2]);
}

Vec3 MeshAccel::barycentric(int tri, const Vec3& q) const {
    const Vec3* p = &tri_[3 * std::size_t(tri)];
    const Vec3 g = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double gg = glm::dot(g, g);
    if (gg == 0.0) return Vec3(1.0, 0.0, 0.0);
    const double wb = glm::dot(glm::cross(q - p[0], p[2] - p[0]), g) / gg;
    const double wc = glm::dot(glm::cross(p[1] - p[0], q - p[0]), g) / gg;
    return Vec3(1.0 - wb - wc, wb, wc);
}

Vec3 MeshAccel::normal(int tri, const Vec3& q, Vec2& uv) const {
    const Vec3* p = &tri_[3 * std::size_t(tri)];
    const Vec3 g = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double gg = glm::dot(g, g);
    if (gg == 0.0) return g;
    const double wb = glm::dot(glm::cross(q - p[0], p[2] - p[0]), g) / gg;
    const double wc = glm::dot(glm::cross(p[1] - p[0], q - p[0]), g) / gg;
    const double wa = 1.0 - wb - wc;
    const MeshData::Face& f = data_->faces[std::size_t(tri)];
    if (f.uv[0] >= 0 && f.uv[1] >= 0 && f.uv[2] >= 0) {
        const auto& u = data_->uvs;
        uv = wa * u[std::size_t(f.uv[0])] + wb * u[std::size_t(f.uv[1])] + wc * u[std::size_t(f.uv[2])];
    }
    if (f.n[0] >= 0 && f.n[1] >= 0 && f.n[2] >= 0) {
        const auto& nn = data_->normals;
        const Vec3 n = wa * nn[std::size_t(f.n[0])] + wb * nn[std::size_t(f.n[1])] + wc * nn[std::size_t(f.n[2])];
        if (glm::dot(n, n) > 0.0) return n;
    }
    return g;
}

}  // namespace pov::trace
