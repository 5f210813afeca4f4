#pragma once
// mesh / mesh2 in render form: the triangles with a BVH of their own. With inside_vector
// the mesh bounds a volume found by crossing parity along the line; without it the mesh is
// a surface (sheets only).
#include <memory>
#include <vector>

#include "scene/object.hpp"
#include "tracer/geometry/bvh.hpp"
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

class MeshAccel {
public:
    explicit MeshAccel(std::shared_ptr<const MeshData> data);

    void hits(const Leaf* leaf, const Vec3& o, const Vec3& d, double wlo, double whi, Hits& out) const;
    // Surface meshes (not solid()), for the lone-mesh fast paths of the ray queries, which
    // shrink the BVH range as closer hits are found / stop at the first hit:
    // the lowest (t, triangle) crossing with tmin <= t <= tmax - the first sheet hits()
    // would give - or false if there is none;
    bool nearest(const Vec3& o, const Vec3& d, double tmin, double tmax, double& t, int& tri) const;
    // whether some triangle crosses with tmin < t < tmax.
    bool any(const Vec3& o, const Vec3& d, double tmin, double tmax) const;
    bool inside(const Vec3& p) const;
    Vec3 normal(int tri, const Vec3& p, Vec2& uv) const;
    Vec3 geometric_normal(int tri) const;
    AABB bounds() const { return bounds_; }
    bool solid() const { return data_->has_inside_vector; }
    // Index into MeshData::textures for this triangle, or -1 for the object's texture.
    int face_texture(int tri) const { return data_->faces[std::size_t(tri)].tex[0]; }
    // True when the triangle's three corners name three textures that are not all the same
    // (vertex colours); `tex` gets the indices (each -1 or an index into MeshData::textures).
    bool corner_textures(int tri, int tex[3]) const;
    // Barycentric weights of object-space point q (on the triangle's plane) for its corners.
    Vec3 barycentric(int tri, const Vec3& q) const;
    const MeshData& data() const { return *data_; }

private:
    struct Crossing {
        double t;
        int tri;
        bool front;  // d . geometric normal < 0
    };
    // Every triangle crossing of the line with wlo <= t <= whi, sorted, with duplicates from
    // shared edges removed (same t and same facing counts once; a silhouette graze stays two).
    void crossings(const Vec3& o, const Vec3& d, double wlo, double whi, std::vector<Crossing>& out) const;

    std::shared_ptr<const MeshData> data_;
    std::vector<Vec3> tri_;  // 3 vertices per triangle, in BVH order of faces
    Bvh bvh_;
    AABB bounds_;
};

}  // namespace pov::trace
