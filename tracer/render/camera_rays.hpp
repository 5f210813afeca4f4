#pragma once
// Camera rays exactly as POV-Ray 3.7 maps pixels (docs/povray-3.7.md §5, and
// docs/atmosphere.md for every other projection and camera normal{}), plus the focal-blur aperture sample set and
// its confidence thresholds.
#include <memory>
#include <vector>

#include "tracer/render/chi_square.hpp"
#include "scene/camera.hpp"
#include "tracer/geometry/ray.hpp"

namespace pov::tex {
struct NormalEval;
class TexturePool;
}  // namespace pov::tex

namespace pov::trace {

class MeshCameraRays;  // tracer/render/mesh_camera.hpp

class CameraRays {
public:
    // `noise_generator`: the scene's, for a camera normal{} pattern.
    CameraRays(const Camera& camera, int width, int height, int noise_generator = 2);
    ~CameraRays();
    CameraRays(CameraRays&&) noexcept;

    // Image-plane offsets of position (x, y) in POV-Ray pixel units (integers are pixel
    // centres, row 0 at the top): x0 = (x + 1/2)/W - 1/2, y0 = 1/2 - (y + 1/2)/H.
    Vec2 plane_offset(double x, double y) const;
    // The camera ray through image position (x, y) (direction unit length). False where the
    // projection has no ray (outside a fisheye's or omnimax's circle): POV-Ray makes that
    // pixel black and fully transparent.
    bool try_ray(double x, double y, Ray& out) const;
    // try_ray without the test (a zero direction where there is no ray).
    Ray ray(double x, double y) const;
    bool orthographic() const { return cam_.kind == Camera::Kind::Orthographic; }
    // Rays start at different points (orthographic, cylinder 3 and 4): the media around
    // each origin must be found per ray.
    bool moving_origin() const {
        return cam_.kind == Camera::Kind::Orthographic || cam_.kind == Camera::Kind::Cylinder3 ||
               cam_.kind == Camera::Kind::Cylinder4 || cam_.kind == Camera::Kind::Mesh;
    }

    // mesh_camera: several rays per position (each from its own mesh or face), and a
    // longest distance for the hits (0: none).
    bool mesh() const { return mesh_ != nullptr; }
    int rays_per_pixel() const;
    double max_distance() const;
    // Ray `n` of position (x, y) (try_ray is ray 0); false where POV-Ray traces none.
    bool mesh_ray(double x, double y, int n, Ray& out) const;

    // Focal blur ------------------------------------------------------------------
    bool focal_blur() const { return blur_; }
    int blur_samples_min() const { return cam_.blur_samples_min; }
    int blur_samples_max() const { return cam_.blur_samples_max; }
    // How many samples to take before each confidence test (POV-Ray's hex-grid rings);
    // 0-terminated, empty when every step takes 4 samples.
    const std::vector<int>& samples_per_step() const { return steps_; }
    // Variance bound for the mean after n samples (index n - 1).
    double threshold(int n) const { return thresholds_[n - 1]; }
    // The ray of aperture sample `index` for image position (x, y); (jx, jy) in
    // [-0.5, 0.5) jitter the aperture point within its grid cell.
    Ray blur_ray(double x, double y, int index, double jx, double jy) const;

    const Camera& camera() const { return cam_; }

private:
    void setup_focal_blur();
    // The projection's ray before normalisation and before the camera normal, and the
    // image-plane point (POV-Ray's x0, y0 after the projection) the normal is evaluated at.
    bool base_ray(double x, double y, Ray& r, Vec2& pert) const;
    void finish_direction(Vec3& dir, const Vec2& pert) const;

    Camera cam_;
    // POV-Ray's frame for the projection: unit vectors for fisheye, ultra_wide_angle,
    // omnimax and cylinder cameras, as given otherwise; their lengths; the aspect ratio.
    Vec3 right_{1.0, 0.0, 0.0}, up_{0.0, 1.0, 0.0}, dir_{0.0, 0.0, 1.0};
    double len_right_ = 1.0, len_up_ = 1.0, aspect_ = 1.0;
    std::unique_ptr<MeshCameraRays> mesh_;
    std::unique_ptr<tex::TexturePool> normal_pool_;
    const tex::NormalEval* normal_ = nullptr;
    int width_, height_;
    bool blur_ = false;
    std::vector<Vec2> grid_;
    std::vector<int> steps_;
    std::vector<double> thresholds_;
    double max_jitter_ = 0.0;
    Vec3 xperp_{1.0, 0.0, 0.0}, yperp_{0.0, 1.0, 0.0};
    double focal_scale_ = 1.0;  // focal distance / |direction|
};


}  // namespace pov::trace
