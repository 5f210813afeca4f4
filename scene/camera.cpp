#include "scene/camera.hpp"

#include <cmath>

namespace pov {

// POV-Ray 3.7 evaluates the camera in a fixed order whatever the order written:
// right, direction, angle, up, sky, location, look_at, (orthographic sizing),
// focal_point, then the transforms (docs/povray-3.7.md §5).
Camera camera_from_spec(const CameraSpec& s) {
    constexpr double kEpsilon = 1e-10;
    constexpr double kPi = 3.14159265358979323846;
    Camera c;
    c.kind = s.kind;
    c.mesh = s.mesh;
    if (s.has_angle) c.angle = s.angle;
    c.h_angle = s.h_angle;
    c.v_angle = s.v_angle;
    c.normal = s.normal;
    c.location = s.location;
    Vec3 right = s.right, up = s.up, dir = s.direction;

    // angle: |D| = |R| / (2 tan(angle/2)); an orthographic `angle` without value is 0
    const bool planar = s.kind == Camera::Kind::Perspective || s.kind == Camera::Kind::Orthographic;
    if (planar && s.has_angle && s.angle > 0.0) {
        const double dl = glm::length(dir);
        if (dl > 0.0) dir /= dl;
        dir *= glm::length(right) / std::tan(s.angle * kPi / 360.0) / 2.0;
    }

    const Vec3 look_at = s.look_at;  // default <0,0,1> when not written
    if (s.has_look_at) {
        const double dir_len = glm::length(dir), up_len = glm::length(up), right_len = glm::length(right);
        const double handedness = glm::dot(glm::cross(up, dir), right);
        Vec3 d = look_at - s.location;
        if (glm::dot(d, d) >= kEpsilon) {
            d = glm::normalize(d);
            Vec3 r = glm::cross(s.sky, d);
            if (std::abs(r.x) < kEpsilon && std::abs(r.y) < kEpsilon && std::abs(r.z) < kEpsilon) r = right;
            r = glm::length(r) > 0.0 ? glm::normalize(r) : r;
            up = glm::cross(d, r) * up_len;
            dir = d * dir_len;
            // a left-handed frame as written (e.g. Blender's negative right) stays left-handed
            right = handedness > 0.0 ? r * right_len : r * -right_len;
        }
    }

    // orthographic: take the image area a perspective camera would show at look_at,
    // unless up/right were given without an angle
    if (s.kind == Camera::Kind::Orthographic && ((!s.has_up && !s.has_right) || s.has_angle)) {
        const double k1 = glm::length(look_at - s.location);
        const double k2 = glm::length(dir);
        if (k1 > kEpsilon && k2 > kEpsilon) {
            right *= k1 / k2;
            up *= k1 / k2;
        }
    }

    c.aperture = s.aperture;
    c.blur_samples_min = s.blur_samples_min;
    c.blur_samples_max = s.blur_samples_max;
    c.confidence = s.confidence;
    c.variance = s.variance;

    const Transform& t = s.transform;
    c.location = t.point(c.location);
    c.direction = t.vector(dir);
    c.up = t.vector(up);
    c.right = t.vector(right);
    // without focal_point POV-Ray focuses at the direction length
    c.focal_point = s.has_focal_point ? t.point(s.focal_point) : c.location + c.direction;
    return c;
}

}  // namespace pov
