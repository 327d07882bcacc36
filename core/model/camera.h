// The synthetic camera: world space to clip space and to pixels.
#pragma once

#include "core/model/model.h"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace shadelab {

// Clip space here keeps only what the rasterizer needs: x and y scaled by the
// field of view, and w = the distance in front of the eye along the view axis.
struct Projection {
    glm::mat4 world_to_clip{1.0f};
    int width = 1, height = 1;  // the viewport, in pixels

    glm::vec4 to_clip(const glm::vec3& p) const { return world_to_clip * glm::vec4(p, 1.0f); }
};

// Points closer to the eye than this (in w) are clipped away.
inline constexpr float kNearPlane = 1e-3f;

// A right-handed look-at camera with y up. An `up` parallel to the view
// direction is replaced by another axis rather than producing NaN.
Projection make_projection(const Camera& camera, int width, int height);

}  // namespace shadelab
