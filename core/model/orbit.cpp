#include "core/model/orbit.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace shadelab {

Camera orbit_camera(const Camera& camera, double angle) {
    const double length = glm::length(camera.up);
    if (!(length > 0.0)) return camera;
    const Vec3 k = camera.up / length;
    const Vec3 v = camera.eye - camera.target;
    // Rodrigues' rotation: v cos a + (k x v) sin a + k (k . v)(1 - cos a).
    const double c = std::cos(angle), s = std::sin(angle);
    Camera rotated = camera;
    rotated.eye = camera.target + v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0 - c);
    return rotated;
}

Camera turntable_camera(const Camera& camera, int frame, int frames) {
    if (frames <= 0) return camera;
    return orbit_camera(camera, 2.0 * std::numbers::pi * frame / frames);
}

}  // namespace shadelab
