// Turntables: the camera carried around its target.
#pragma once

#include "core/model/model.h"

namespace shadelab {

// The camera with its eye rotated by `angle` radians about the axis through
// `target` along `up` (counter-clockwise seen from above, the right-hand
// rule): distance to the target, height along `up` and field of view stay.
Camera orbit_camera(const Camera& camera, double angle);

// Frame `frame` of an `frames`-frame turntable: angle 2 pi frame / frames.
Camera turntable_camera(const Camera& camera, int frame, int frames);

}  // namespace shadelab
