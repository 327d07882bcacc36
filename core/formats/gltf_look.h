// How an exported material will look in a glTF viewer, beside its Phong look: two small
// images of a sphere under one light, one by the Phong model (docs/model.md), one by
// glTF's BRDF (core/shading/ggx.h) with the factors the export writes (docs/gltf.md).
// Pure functions; the editor's Export panel shows the result.
#pragma once

#include "core/model/model.h"

#include <vector>

namespace shadelab {

struct LookPreview {
    int size = 0;                 // size x size pixels, row 0 at the top
    std::vector<Color> phong;     // sRGB-encoded, each channel in [0, 1]
    std::vector<Color> gltf;      // the same for the exported (roughness, specular)
    std::vector<bool> covered;    // whether the pixel shows the sphere
};

// The sphere of radius 1 seen head-on from +z (an infinite viewer), lit from
// `kLookLightDirection` by a light of strength 1, no ambient: Phong's
// kd max(N.L, 0) + ks spec, and glTF's BRDF under the irradiance pi the light units give
// (docs/gltf.md), both linear light encoded to sRGB, as a glTF viewer shows it.
LookPreview gltf_look_preview(const Material& material, SpecularModel model, int size);

// Towards the light: up, right and in front, as the default rig's key light (3, 3, 4).
inline const Vec3 kLookLightDirection{3.0 / 5.830951894845301, 3.0 / 5.830951894845301, 4.0 / 5.830951894845301};

// The sRGB transfer function of a linear value, clamped to [0, 1].
double srgb_encode(double linear);

}  // namespace shadelab
