#include "tracer/render/mesh_camera.hpp"

#include <algorithm>
#include <cmath>

#include "scene/object.hpp"
#include "tracer/render/constants.hpp"

namespace pov::trace {

namespace {
Vec3 single(const Vec3& v) { return Vec3(float(v.x), float(v.y), float(v.z)); }

int uv_cell(double c) { return std::clamp(int(c * 10.0), 0, 9); }
}  // namespace

MeshCameraRays::MeshCameraRays(const MeshCamera& mc, int width, int height, double offset, bool reverse)
    : distribution_(mc.distribution),
      rays_per_pixel_(mc.rays_per_pixel),
      max_distance_(mc.max_distance),
      smooth_(mc.smooth),
      width_(width),
      height_(height),
      offset_(offset),
      reverse_(reverse) {
    size_t total = 0;
    for (const MeshCamera::Part& mp : mc.meshes) {
        Part part;
        part.transform = mp.transform;
        const MeshData& d = *mp.data;
        for (const MeshData::Face& mf : d.faces) {
            const Vec3 a = d.vertices[size_t(mf.v[0])], b = d.vertices[size_t(mf.v[1])],
                       c = d.vertices[size_t(mf.v[2])];
            // POV-Ray keeps no zero-area triangle (its Degenerate test).
            if (glm::length(glm::cross(a - b, c - b)) == 0.0) continue;
            Face f;
            f.p[0] = single(a);
            f.p[1] = single(b);
            f.p[2] = single(c);
            f.normal = single(glm::normalize(glm::cross(c - a, b - a)));
            for (int k = 0; k < 3; ++k) f.n[k] = f.normal;
            if (mf.n[0] >= 0 && mf.n[1] >= 0 && mf.n[2] >= 0) {
                Vec3 n[3];
                bool usable = true;
                for (int k = 0; k < 3; ++k) {
                    n[k] = d.normals[size_t(mf.n[k])];
                    const double len = glm::length(n[k]);
                    if (len == 0.0) usable = false;
                    else n[k] /= len;
                }
                // Three equal normals make a flat triangle in POV-Ray (its face normal).
                const Vec3 d1 = n[0] - n[1], d2 = n[0] - n[2];
                if (usable && (glm::dot(d1, d1) > kEpsilon || glm::dot(d2, d2) > kEpsilon)) {
                    f.smooth = true;
                    for (int k = 0; k < 3; ++k) f.n[k] = single(n[k]);
                }
            }
            if (mf.uv[0] >= 0 && mf.uv[1] >= 0 && mf.uv[2] >= 0) {
                f.has_uv = true;
                for (int k = 0; k < 3; ++k) f.uv[k] = Vec2(float(d.uvs[size_t(mf.uv[k])].x), float(d.uvs[size_t(mf.uv[k])].y));
            }  // else all three uv are (0, 0), as POV-Ray sets them: no point lies inside
            part.faces.push_back(f);
        }
        total += part.faces.size();
        face_end_.push_back(total);
        meshes_.push_back(std::move(part));
    }
    if (distribution_ == 3 && !meshes_.empty()) {
        const std::vector<Face>& faces = meshes_[0].faces;
        const size_t words = (faces.size() + 31) / 32;
        for (int i = 0; i < 10; ++i) {
            u_cells_[size_t(i)].assign(words, 0u);
            v_cells_[size_t(i)].assign(words, 0u);
        }
        for (size_t i = 0; i < faces.size(); ++i) {
            const Face& f = faces[i];
            const uint32_t bit = 1u << (i % 32);
            const double u0 = std::min({f.uv[0].x, f.uv[1].x, f.uv[2].x}), u1 = std::max({f.uv[0].x, f.uv[1].x, f.uv[2].x});
            const double v0 = std::min({f.uv[0].y, f.uv[1].y, f.uv[2].y}), v1 = std::max({f.uv[0].y, f.uv[1].y, f.uv[2].y});
            for (int c = uv_cell(u0); c <= uv_cell(u1); ++c) u_cells_[size_t(c)][i / 32] |= bit;
            for (int c = uv_cell(v0); c <= uv_cell(v1); ++c) v_cells_[size_t(c)][i / 32] |= bit;
        }
    }
}

void MeshCameraRays::face_ray(const Part& part, const Face& f, const Vec3* bary, Ray& out) const {
    if (bary) {
        const Vec3& b = *bary;
        out.origin = b.x * f.p[0] + b.y * f.p[1] + b.z * f.p[2];
        out.dir = (smooth_ && f.smooth) ? b.x * f.n[0] + b.y * f.n[1] + b.z * f.n[2] : f.normal;
    } else {
        out.origin = (f.p[0] + f.p[1] + f.p[2]) / 3.0;
        out.dir = f.normal;
    }
    // The camera location's z moves the origin along the normal; a negative direction z
    // turns the ray round. Then the mesh's own transformation.
    out.origin += offset_ * out.dir;
    if (reverse_) out.dir = -out.dir;
    if (!part.transform.identity) {
        out.origin = part.transform.point(out.origin);
        out.dir = part.transform.normal(out.dir);
    }
}

bool MeshCameraRays::ray(double x, double y, int ray_number, Ray& out) const {
    // POV-Ray's CreateCameraRay: x moves by +1/2 and y by -1/2 first, then the mesh camera
    // clamps both into the image and (types 0-2) truncates them to a face index.
    x = std::clamp(x + 0.5, 0.0, width_ - 1.0);
    y = std::clamp(y - 0.5, 0.0, height_ - 1.0);
    const size_t xi = size_t(x), yi = size_t(y), w = size_t(width_);
    switch (distribution_) {
        case 0: {  // ray n of each pixel from mesh n, face = pixel index
            // (With focal blur n is the blur sample: POV-Ray reads past its mesh list there
            // and crashes; here a sample without a mesh traces no ray.)
            if (size_t(ray_number) >= meshes_.size()) return false;
            const Part& part = meshes_[size_t(ray_number)];
            const size_t face = yi * w + xi;
            if (face >= part.faces.size()) return false;
            face_ray(part, part.faces[face], nullptr, out);
            return true;
        }
        case 1: {  // the meshes' faces counted as one list
            const size_t total = face_end_.back();
            // POV-Ray adds ray_number times the face count: only the first ray finds a face.
            const size_t face = yi * w + xi + size_t(ray_number) * total;
            if (face >= total) return false;
            size_t first = 0;
            for (size_t m = 0; m < meshes_.size(); first = face_end_[m++])
                if (face < face_end_[m]) {
                    face_ray(meshes_[m], meshes_[m].faces[face - first], nullptr, out);
                    return true;
                }
            return false;
        }
        case 2: {  // the meshes side by side, each a band of width W / count
            const size_t count = meshes_.size();
            const size_t m = std::min(size_t(x / (double(width_) / double(count))), count - 1);
            const Part& part = meshes_[m];
            // POV-Ray's index: the row times the band width plus the image column (not the
            // column within the band).
            const size_t face = yi * (w / count) + xi;
            if (face >= part.faces.size()) return false;
            face_ray(part, part.faces[face], nullptr, out);
            return true;
        }
        default: {  // 3: the first face of mesh 1 whose uv triangle holds the pixel's uv
            const double u = (x - 0.5) / width_;
            const double v = 1.0 - (y + 0.5) / height_;
            const Part& part = meshes_[0];
            const std::vector<uint32_t>& uc = u_cells_[size_t(uv_cell(u))];
            const std::vector<uint32_t>& vc = v_cells_[size_t(uv_cell(v))];
            for (size_t word = 0; word < uc.size(); ++word) {
                uint32_t both = uc[word] & vc[word];
                while (both) {
                    const int bit = __builtin_ctz(both);
                    both &= both - 1;
                    const Face& f = part.faces[word * 32 + size_t(bit)];
                    const Vec2 &a = f.uv[0], &b = f.uv[1], &c = f.uv[2];
                    const double scale = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
                    if (scale == 0.0) continue;
                    const Vec3 bary(((b.x - u) * (c.y - v) - (c.x - u) * (b.y - v)) / scale,
                                    ((c.x - u) * (a.y - v) - (a.x - u) * (c.y - v)) / scale,
                                    ((a.x - u) * (b.y - v) - (b.x - u) * (a.y - v)) / scale);
                    if (bary.x < 0.0 || bary.y < 0.0 || bary.z < 0.0) continue;
                    face_ray(part, f, &bary, out);
                    return true;
                }
            }
            return false;
        }
    }
}

}  // namespace pov::trace
