#pragma once
#include <memory>

#include <vector>

#include "scene/math.hpp"

namespace pov {
struct NormalPerturbation;
struct MeshData;
}

namespace pov {

// mesh_camera { rays_per_pixel, distribution_type [, max_distance] mesh {...} ... [smooth] }
// (POV-Ray 3.7; docs/atmosphere.md, "mesh_camera"): every camera ray starts on a face of
// one of the meshes and leaves along its normal.
struct MeshCamera {
    struct Part {
        std::shared_ptr<const MeshData> data;
        Transform transform;  // the mesh's own modifiers (the camera's transforms do not apply)
    };
    int rays_per_pixel = 1;
    int distribution = 0;       // 0 to 3
    double max_distance = 0.0;  // 0: unlimited
    bool smooth = false;        // distribution 3: interpolate the vertex normals
    std::vector<Part> meshes;
};

// The final camera frame after POV-Ray's modifier order has been applied
// (see scene/camera.cpp, Camera::from_spec). Vectors are in world space and keep
// their lengths: `right` and `up` span the image plane, `direction` reaches it.
struct Camera {
    // POV-Ray 3.7's projections (docs/atmosphere.md).
    enum class Kind {
        Perspective, Orthographic, Fisheye, UltraWideAngle, Omnimax, Panoramic,
        Cylinder1, Cylinder2, Cylinder3, Cylinder4, Spherical, Mesh
    };
    Kind kind = Kind::Perspective;
    std::shared_ptr<const MeshCamera> mesh;  // Kind::Mesh
    double angle = 90.0;    // degrees, as written (fisheye, ultra_wide_angle, cylinder use it)
    double h_angle = 360.0, v_angle = 180.0;  // spherical
    // camera normal{}: perturbs each ray direction at the image-plane point (null: none)
    std::shared_ptr<const NormalPerturbation> normal;
    Vec3 location{0.0};
    Vec3 direction{0.0, 0.0, 1.0};
    Vec3 up{0.0, 1.0, 0.0};
    Vec3 right{1.33, 0.0, 0.0};

    // focal blur
    double aperture = 0.0;
    int blur_samples_min = 0;  // `blur_samples a, b` -> min a, max b; `blur_samples b` -> min 0? (see spec)
    int blur_samples_max = 0;
    Vec3 focal_point{0.0};
    double confidence = 0.9;
    double variance = 1.0 / 10000.0;

    bool focal_blur() const { return aperture != 0.0 && blur_samples_max > 0; }
};

// What the scene file said, in the order-independent form POV-Ray evaluates.
struct CameraSpec {
    Camera::Kind kind = Camera::Kind::Perspective;
    std::shared_ptr<const MeshCamera> mesh;
    Vec3 location{0.0};
    Vec3 direction{0.0, 0.0, 1.0};
    Vec3 up{0.0, 1.0, 0.0};
    Vec3 right{1.33, 0.0, 0.0};
    Vec3 sky{0.0, 1.0, 0.0};
    bool has_angle = false;
    double angle = 0.0;  // horizontal field of view, degrees
    double h_angle = 360.0, v_angle = 180.0;  // spherical `angle h [, v]`
    std::shared_ptr<const NormalPerturbation> normal;
    bool has_look_at = false;
    Vec3 look_at{0.0, 0.0, 1.0};  // POV-Ray's default look_at (used by orthographic sizing)
    bool has_up = false, has_right = false;  // written in the file (orthographic sizing)
    Transform transform;  // transforms written in the camera block, in order
    double aperture = 0.0;
    int blur_samples_min = 0, blur_samples_max = 0;
    bool has_focal_point = false;
    Vec3 focal_point{0.0};
    double confidence = 0.9;
    double variance = 1.0 / 10000.0;
};

// Applies right, direction, angle, up, sky, location, look_at, focal_point, then the
// transforms, as POV-Ray 3.7 does regardless of the written order.
Camera camera_from_spec(const CameraSpec& spec);

}  // namespace pov
