#include "tracer/render/camera_rays.hpp"

#include <cmath>
#include <numbers>

#include "tracer/render/constants.hpp"
#include "tracer/render/mesh_camera.hpp"
#include "tracer/texture/material.hpp"

namespace pov::trace {

namespace {

// POV-Ray's aperture grids: a 4-point square and hexagonal grids of 7, 19 and 37 points,
// in rings so that each confidence test sees a symmetric set (points on a hex lattice of
// unit diameter, listed ring by ring).
const Vec2 kGrid4[] = {{-0.25, 0.25}, {0.25, 0.25}, {-0.25, -0.25}, {0.25, -0.25}};
const Vec2 kHex7[] = {{-0.288675, 0.0},      {0.0, 0.0},           {0.288675, 0.0},
                      {-0.144338, 0.25},     {-0.144338, -0.25},   {0.144338, 0.25},
                      {0.144338, -0.25}};
const int kHex7Steps[] = {7, 0};
const Vec2 kHex19[] = {{-0.192450, 0.333333},  {-0.192450, -0.333333}, {0.192450, 0.333333},
                       {0.192450, -0.333333},  {0.384900, 0.0},        {-0.384900, 0.0},
                       {0.0, 0.0},             {0.0, 0.333333},        {0.0, -0.333333},
                       {-0.288675, 0.166667},  {-0.288675, -0.166667}, {0.288675, 0.166667},
                       {0.288675, -0.166667},  {-0.096225, 0.166667},  {-0.096225, -0.166667},
                       {0.096225, 0.166667},   {0.096225, -0.166667},  {-0.192450, 0.0},
                       {0.192450, 0.0}};
const int kHex19Steps[] = {7, 6, 6, 0};
const Vec2 kHex37[] = {
    {0.0, 0.0},         {-0.216506, 0.375},  {0.216506, -0.375}, {-0.216506, -0.375},
    {0.216506, 0.375},  {-0.433013, 0.0},    {0.433013, 0.0},    {-0.144338, 0.25},
    {0.144338, -0.25},  {-0.144338, -0.25},  {0.144338, 0.25},   {-0.288675, 0.0},
    {0.288675, 0.0},    {-0.072169, 0.125},  {0.072169, -0.125}, {-0.072169, -0.125},
    {0.072169, 0.125},  {-0.144338, 0.0},    {0.144338, 0.0},    {-0.360844, 0.125},
    {-0.360844, -0.125}, {0.360844, 0.125},  {0.360844, -0.125}, {-0.288675, 0.25},
    {-0.288675, -0.25}, {0.288675, 0.25},    {0.288675, -0.25},  {-0.072169, 0.375},
    {-0.072169, -0.375}, {0.072169, 0.375},  {0.072169, -0.375}, {-0.216506, 0.125},
    {-0.216506, -0.125}, {0.216506, 0.125},  {0.216506, -0.125}, {0.0, 0.25},
    {0.0, -0.25}};
const int kHex37Steps[] = {7, 6, 6, 4, 4, 4, 4, 2, 0};

// POV-Ray's sub-random disc generator: point i (from 1) of the Halton sequences in bases 2
// and 3, mapped to the disc of radius 0.5 by r^2 = 0.25 h2, angle = 2 pi h3.
double radical_inverse(unsigned i, unsigned base) {
    double f = 1.0, r = 0.0;
    while (i > 0) {
        f /= base;
        r += f * (i % base);
        i /= base;
    }
    return r;
}
Vec2 disc_point(unsigned i) {
    const double r = std::sqrt(radical_inverse(i, 2) * 0.25);
    const double phi = 2.0 * std::numbers::pi * radical_inverse(i, 3);
    return {r * std::cos(phi), r * std::sin(phi)};
}

}  // namespace

CameraRays::CameraRays(const Camera& camera, int width, int height, int noise_generator)
    : cam_(camera), width_(width), height_(height) {
    using K = Camera::Kind;
    right_ = cam_.right;
    up_ = cam_.up;
    dir_ = cam_.direction;
    len_right_ = glm::length(right_);
    len_up_ = glm::length(up_);
    bool unit = true;
    switch (cam_.kind) {
        case K::Cylinder1:
        case K::Cylinder3: aspect_ = len_up_; break;
        case K::Cylinder2:
        case K::Cylinder4: aspect_ = len_right_; break;
        case K::UltraWideAngle: aspect_ = len_up_ / len_right_; break;
        case K::Omnimax:
        case K::Fisheye: aspect_ = len_right_ / len_up_; break;
        default:
            aspect_ = len_right_ / len_up_;
            unit = false;
            break;
    }
    if (unit) {
        right_ = glm::normalize(right_);
        up_ = glm::normalize(up_);
        dir_ = glm::normalize(dir_);
    }
    if (cam_.kind == K::Mesh && cam_.mesh) {
        // POV-Ray reads the camera location's z as the origin's offset along the normal and
        // a direction z below -1e-10 as "shoot backwards". Focal blur keeps its sample loop
        // but moves no ray through the aperture (docs/atmosphere.md, mesh_camera).
        mesh_ = std::make_unique<MeshCameraRays>(*cam_.mesh, width, height, cam_.location.z,
                                                 cam_.direction.z < -kEpsilon);
    }
    if (cam_.normal) {
        normal_pool_ = std::make_unique<tex::TexturePool>(noise_generator);
        normal_ = normal_pool_->normal(*cam_.normal);
    }
    if (cam_.focal_blur()) setup_focal_blur();
}

CameraRays::~CameraRays() = default;
CameraRays::CameraRays(CameraRays&&) noexcept = default;

Vec2 CameraRays::plane_offset(double x, double y) const {
    return {(x + 0.5) / width_ - 0.5, 0.5 - (y + 0.5) / height_};
}

namespace {
// POV-Ray's rotation about a unit-normalised axis by `angle` radians, applied to v as its
// matrices apply to points (row vector times matrix).
Vec3 axis_rotate(const Vec3& v, const Vec3& axis, double angle) {
    const Vec3 a = glm::normalize(axis);
    const double c = std::cos(angle), s = std::sin(angle);
    const double m00 = a.x * a.x + c * (1.0 - a.x * a.x), m01 = a.x * a.y * (1.0 - c) + a.z * s,
                 m02 = a.x * a.z * (1.0 - c) - a.y * s;
    const double m10 = a.x * a.y * (1.0 - c) - a.z * s, m11 = a.y * a.y + c * (1.0 - a.y * a.y),
                 m12 = a.y * a.z * (1.0 - c) + a.x * s;
    const double m20 = a.x * a.z * (1.0 - c) + a.y * s, m21 = a.y * a.z * (1.0 - c) - a.x * s,
                 m22 = a.z * a.z + c * (1.0 - a.z * a.z);
    return {v.x * m00 + v.y * m10 + v.z * m20, v.x * m01 + v.y * m11 + v.z * m21, v.x * m02 + v.y * m12 + v.z * m22};
}
}  // namespace

bool CameraRays::base_ray(double x, double y, Ray& r, Vec2& pert) const {
    using K = Camera::Kind;
    constexpr double kPi = std::numbers::pi;
    if (mesh_) {  // the camera normal sees the image-plane point (0, 0) there
        pert = {0.0, 0.0};
        return mesh_->ray(x, y, 0, r);
    }
    const Vec2 o = plane_offset(x, y);  // each in [-0.5, 0.5]
    double x0 = o.x, y0 = o.y;
    r.origin = cam_.location;
    switch (cam_.kind) {
        case K::Mesh:  // (no meshes: the perspective frame)
        case K::Perspective: r.dir = dir_ + x0 * right_ + y0 * up_; break;
        case K::Orthographic:
            r.dir = dir_;
            r.origin = cam_.location + x0 * right_ + y0 * up_;
            break;
        case K::Fisheye:
        case K::Omnimax: {
            x0 *= 2.0;  // -1 .. 1
            y0 *= 2.0;
            if (cam_.kind == K::Fisheye) {
                x0 *= len_right_;
                y0 *= len_up_;
            } else if (aspect_ > 1.0) {
                if (aspect_ > 1.283458) {
                    x0 *= aspect_ / 1.283458;
                    y0 = (y0 - 1.0) / 1.283458 + 1.0;
                } else {
                    y0 = (y0 - 1.0) / aspect_ + 1.0;
                }
            } else {
                y0 /= aspect_;
            }
            const double rad = std::sqrt(x0 * x0 + y0 * y0);
            if (rad > 1.0) return false;
            double phi = 0.0;
            if (rad != 0.0) phi = x0 < 0.0 ? kPi - std::asin(y0 / rad) : std::asin(y0 / rad);
            x0 = phi;
            if (cam_.kind == K::Fisheye)
                y0 = rad * cam_.angle * kPi / 360.0;
            else
                y0 = 1.411269 * rad - 0.09439 * rad * rad * rad + 0.25674 * rad * rad * rad * rad * rad;
            const double cx = std::cos(x0), sx = std::sin(x0), cy = std::cos(y0), sy = std::sin(y0);
            // The omnimax dome shows nothing below 45 degrees under its axis.
            if (cam_.kind == K::Omnimax && sx * sy < std::tan(135.0 * kPi / 180.0) * cy) return false;
            r.dir = cx * sy * right_ + sx * sy * up_ + cy * dir_;
            break;
        }
        case K::Panoramic: {
            const double u = (1.0 - (x + 0.5) / width_) * kPi;
            y0 = 2.0 * y0 * (kPi / 2.0);
            x0 = u;
            double ty;
            if (std::abs(kPi / 2.0 - std::abs(y0)) < kEpsilon)
                ty = y0 > 0.0 ? kBoundHuge : -kBoundHuge;
            else
                ty = std::tan(y0);
            r.dir = std::cos(x0) * right_ + ty * up_ + std::sin(x0) * dir_;
            break;
        }
        case K::UltraWideAngle: {
            x0 *= cam_.angle * kPi / 180.0;
            y0 *= cam_.angle * aspect_ * kPi / 180.0;
            r.dir = std::sin(x0) * right_ + std::sin(y0) * up_ + std::cos(x0) * std::cos(y0) * dir_;
            break;
        }
        case K::Cylinder1:
        case K::Cylinder3:
            x0 *= cam_.angle * kPi / 180.0;
            y0 *= aspect_;
            if (cam_.kind == K::Cylinder1) {
                r.dir = std::sin(x0) * right_ + y0 * up_ + std::cos(x0) * dir_;
            } else {
                r.dir = std::sin(x0) * right_ + std::cos(x0) * dir_;
                r.origin = cam_.location + y0 * up_;
            }
            break;
        case K::Cylinder2:
        case K::Cylinder4:
            y0 *= cam_.angle * kPi / 180.0;
            x0 *= aspect_;
            if (cam_.kind == K::Cylinder2) {
                r.dir = x0 * right_ + std::sin(y0) * up_ + std::cos(y0) * dir_;
            } else {
                r.dir = std::sin(y0) * up_ + std::cos(y0) * dir_;
                r.origin = cam_.location + x0 * right_;
            }
            break;
        case K::Spherical: {
            y0 *= cam_.v_angle / 360.0 * 2.0 * kPi;
            x0 *= cam_.h_angle / 360.0 * 2.0 * kPi;
            const Vec3 v1 = axis_rotate(dir_, right_, -y0);  // latitude
            r.dir = axis_rotate(v1, up_, x0);                // longitude
            break;
        }
    }
    pert = {x0, y0};
    return true;
}

void CameraRays::finish_direction(Vec3& dir, const Vec2& pert) const {
    if (normal_) {
        dir = glm::normalize(dir);
        normal_->perturb(dir, Vec3(pert.x, pert.y, 0.0));
    }
    dir = glm::normalize(dir);
}

bool CameraRays::try_ray(double x, double y, Ray& out) const {
    Vec2 pert;
    if (!base_ray(x, y, out, pert)) return false;
    finish_direction(out.dir, pert);
    return true;
}

int CameraRays::rays_per_pixel() const { return mesh_ ? mesh_->rays_per_pixel() : 1; }
double CameraRays::max_distance() const { return mesh_ ? mesh_->max_distance() : 0.0; }

bool CameraRays::mesh_ray(double x, double y, int n, Ray& out) const {
    if (!mesh_) return n == 0 && try_ray(x, y, out);
    if (!mesh_->ray(x, y, n, out)) return false;
    finish_direction(out.dir, Vec2(0.0));
    return true;
}

Ray CameraRays::ray(double x, double y) const {
    Ray r;
    if (!try_ray(x, y, r)) r.dir = Vec3(0.0);
    return r;
}

void CameraRays::setup_focal_blur() {
    blur_ = true;
    const int n = cam_.blur_samples_max;
    thresholds_.assign(n, 0.0);
    if (n > 1) {
        const double t1 = cam_.variance / chi_square_inverse_upper(n - 1, cam_.confidence);
        for (int i = 0; i < n; ++i)
            thresholds_[i] = t1 * chi_square_inverse_upper(i + 1, cam_.confidence);
    }

    const Vec2* base = kGrid4;
    int base_size = 4;
    const int* steps = nullptr;
    if (n >= 37) { base = kHex37; base_size = 37; steps = kHex37Steps; }
    else if (n >= 19) { base = kHex19; base_size = 19; steps = kHex19Steps; }
    else if (n >= 7) { base = kHex7; base_size = 7; steps = kHex7Steps; }
    if (steps)
        for (const int* s = steps;; ++s) {
            steps_.push_back(*s);
            if (*s == 0) break;
        }
    switch (n) {
        case 7: max_jitter_ = 0.144338; break;
        case 19: max_jitter_ = 0.096225; break;
        case 37: max_jitter_ = 0.0721688; break;
        default: max_jitter_ = 0.5 / std::sqrt(double(n)); break;
    }
    grid_.assign(base, base + std::min(base_size, n));
    if (n > base_size) {
        // Remaining samples: sub-random points in the disc, one per free cell of an odd grid
        // (as POV-Ray does, so samples spread evenly).
        const int gs = 2 * int(std::ceil(std::sqrt(n / std::numbers::pi))) + 1;
        std::vector<int> used(gs * gs, 0);
        auto cell = [gs](const Vec2& v) {
            const int xi = std::min(int((v.x + 0.5) * gs), gs - 1);
            const int yi = std::min(int((v.y + 0.5) * gs), gs - 1);
            return std::max(0, yi) * gs + std::max(0, xi);
        };
        for (const Vec2& v : grid_) used[cell(v)]++;
        unsigned next = 1;
        long remain = long(n) * 10;
        for (int i = base_size; i < n; ++i) {
            Vec2 v = disc_point(next++);
            --remain;
            while ((used[cell(v)] || glm::dot(v, v) > 0.25) && remain > n - i) {
                v = disc_point(next++);
                --remain;
            }
            grid_.push_back(v);
            used[cell(v)]++;
        }
    }
    xperp_ = glm::normalize(glm::cross(cam_.up, cam_.direction));
    yperp_ = glm::normalize(glm::cross(cam_.direction, xperp_));
    focal_scale_ = glm::length(cam_.focal_point - cam_.location) / glm::length(cam_.direction);
}

Ray CameraRays::blur_ray(double x, double y, int index, double jx, double jy) const {
    Ray base;
    Vec2 pert;
    if (!base_ray(x, y, base, pert)) {  // no ray there (see try_ray): a zero direction
        base.dir = Vec3(0.0);
        return base;
    }
    Vec3 dir = base.dir;
    // Move the eye inside the aperture and aim back at the same focal-plane point.
    const double r = cam_.aperture * 0.5;
    const double xlen = r * (grid_[index].x + jx * max_jitter_ * 2.0);
    const double ylen = r * (grid_[index].y + jy * max_jitter_ * 2.0);
    const Vec3 deflection = xperp_ * xlen - yperp_ * ylen;
    Ray ray;
    // POV-Ray's JitterCameraRay starts every blurred ray at the camera location plus the
    // deflection, whatever the projection: an orthographic camera (or cylinder 3 and 4)
    // loses its spread of origins there, so its blurred image is a view from the location.
    ray.origin = cam_.location + deflection;
    ray.dir = glm::normalize(dir * focal_scale_ - deflection);
    finish_direction(ray.dir, pert);
    return ray;
}

}  // namespace pov::trace
