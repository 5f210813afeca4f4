#pragma once
// POV-Ray 3.7's mesh_camera: camera rays that start on the faces of meshes and leave along
// the face normals, picked from the pixel by one of four distribution types
// (docs/atmosphere.md, "mesh_camera").
#include <array>
#include <cstdint>
#include <vector>

#include "scene/camera.hpp"
#include "tracer/geometry/ray.hpp"

namespace pov::trace {

class MeshCameraRays {
public:
    // `offset`: the camera location's z (how far along the normal the ray origin moves);
    // `reverse`: the camera direction's z is below -1e-10 (the rays go the other way).
    MeshCameraRays(const MeshCamera& mc, int width, int height, double offset, bool reverse);

    // Ray `ray_number` (0 .. rays_per_pixel - 1) of image position (x, y) in POV-Ray pixel
    // units (integers are pixel centres); false where POV-Ray traces no ray (no face there).
    // The direction is not normalised.
    bool ray(double x, double y, int ray_number, Ray& out) const;
    int rays_per_pixel() const { return rays_per_pixel_; }
    double max_distance() const { return max_distance_; }

    // One usable face (POV-Ray drops zero-area triangles when it reads a mesh).
    struct Face {
        Vec3 p[3];        // vertices, rounded to single precision as POV-Ray stores them
        Vec3 normal;      // unit geometric normal, (p3 - p1) x (p2 - p1) normalised
        Vec3 n[3];        // unit vertex normals (all = normal for a flat face)
        Vec2 uv[3];
        bool smooth = false;
        bool has_uv = false;
    };
    const std::vector<Face>& faces(size_t mesh) const { return meshes_[mesh].faces; }

private:
    struct Part {
        std::vector<Face> faces;
        Transform transform;
    };
    // The ray from the centroid (distributions 0-2) or from barycentric point b (3) of a face.
    void face_ray(const Part& part, const Face& f, const Vec3* bary, Ray& out) const;

    std::vector<Part> meshes_;
    std::vector<size_t> face_end_;  // running face counts (POV-Ray's Mesh_Index)
    int distribution_ = 0, rays_per_pixel_ = 1;
    double max_distance_ = 0.0;
    bool smooth_ = false;
    int width_, height_;
    double offset_;
    bool reverse_;
    // Distribution 3: faces of the first mesh by uv cell (10 x 10 columns and rows), as bit
    // sets; a point's candidates are the faces in both its u column and its v row.
    std::array<std::vector<uint32_t>, 10> u_cells_, v_cells_;
};

}  // namespace pov::trace
