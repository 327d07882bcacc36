#include "core/model/camera.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace shadelab {

Projection make_projection(const Camera& camera, int width, int height) {
    glm::dvec3 forward = camera.target - camera.eye;
    if (!(glm::length(forward) > 0.0)) forward = {0, 0, -1};
    forward = glm::normalize(forward);
    glm::dvec3 up = camera.up;
    // An up vector along the view direction leaves the roll undefined: pick the
    // world axis least aligned with the view instead.
    if (!(glm::length(glm::cross(forward, up)) > 1e-9 * glm::length(up))) {
        up = std::abs(forward.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    }
    const glm::dvec3 right = glm::normalize(glm::cross(forward, up));
    const glm::dvec3 true_up = glm::cross(right, forward);

    const double f = 1.0 / std::tan(glm::radians(camera.fov_y) / 2.0);
    const double aspect = static_cast<double>(width) / height;
    glm::dmat4 m(0.0);  // column-major: m[column][row]
    for (int c = 0; c < 3; ++c) {
        m[c][0] = right[c] * f / aspect;
        m[c][1] = true_up[c] * f;
        m[c][3] = forward[c];
    }
    m[3][0] = -glm::dot(right, camera.eye) * f / aspect;
    m[3][1] = -glm::dot(true_up, camera.eye) * f;
    m[3][3] = -glm::dot(forward, camera.eye);

    Projection projection;
    projection.world_to_clip = glm::mat4(m);
    projection.width = width;
    projection.height = height;
    return projection;
}

}  // namespace shadelab
