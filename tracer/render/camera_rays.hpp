#pragma once
// Camera rays exactly as POV-Ray 3.7 maps pixels (docs/povray-3.7.md §5), plus the focal-blur
// aperture sample set and its confidence thresholds.
#include <vector>

#include "scene/camera.hpp"
#include "tracer/geometry/ray.hpp"

namespace pov::trace {

class CameraRays {
public:
    CameraRays(const Camera& camera, int width, int height);

    // Image-plane offsets of position (x, y) in POV-Ray pixel units (integers are pixel
    // centres, row 0 at the top): x0 = (x + 1/2)/W - 1/2, y0 = 1/2 - (y + 1/2)/H.
    Vec2 plane_offset(double x, double y) const;
    // The pinhole / orthographic ray (direction unit length).
    Ray ray(double x, double y) const;
    bool orthographic() const { return cam_.kind == Camera::Kind::Orthographic; }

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

    Camera cam_;
    int width_, height_;
    bool blur_ = false;
    std::vector<Vec2> grid_;
    std::vector<int> steps_;
    std::vector<double> thresholds_;
    double max_jitter_ = 0.0;
    Vec3 xperp_{1.0, 0.0, 0.0}, yperp_{0.0, 1.0, 0.0};
    double focal_scale_ = 1.0;  // focal distance / |direction|
};

// Inverse of the complemented chi-square distribution (Cephes' chdtri): the x with
// P(chi2_df > x) = p.
double chi_square_inverse_complemented(double df, double p);

}  // namespace pov::trace
