// A Phong light's strength in the photometric units of glTF's KHR_lights_punctual, and
// back (docs/gltf.md, "Light units"). Pure functions.
#pragma once

#include "core/model/model.h"

#include <optional>
#include <string_view>

namespace shadelab {

// How a glTF viewer reads a light's `intensity`: `spec`, as the glTF specification says
// (candela and lux, with 683 lm/W between them and the renderer's watts: Blender's
// default), or `unitless`, as the number itself (three.js, the Khronos Sample Viewer,
// Blender's importer in its "Unitless" mode).
enum class LightUnits { spec, unitless };

std::optional<LightUnits> parse_light_units(std::string_view name);
const char* light_units_name(LightUnits units);

// The luminous efficacy the glTF specification converts with: 683 lm per W.
inline constexpr double kLumensPerWatt = 683.0;

// Where a light is matched: the camera's target, its distance to the light and the
// attenuation f_att (docs/model.md) there; 1 and 1 for directional lights. A light
// exactly at the target has no distance to match at: it is matched at distance 1.
struct LightAtTarget {
    double distance = 1.0;
    double attenuation = 1.0;
};
LightAtTarget light_at_target(const Light& light, const Scene& scene);

// The glTF intensity of a light whose Phong strength (a channel of Ld * intensity) is
// `phong`: the irradiance a glTF renderer gives the target, E = intensity / d^2 (point,
// spot) or intensity (directional), divided by 683 in `spec` units, equals pi times the
// Phong light there, pi * phong * f_att, because a Lambertian surface of albedo kd
// reflects E * kd / pi where Phong's diffuse term gives phong * f_att * kd. Hence
// candela = 683 pi d^2 f_att phong and lux = 683 pi phong (without the 683: unitless).
double gltf_light_intensity(double phong, LightType type, const LightAtTarget& at, LightUnits units);

// The exact inverse: phong = intensity / (683 pi d^2 f_att), or / (683 pi).
double phong_light_strength(double gltf_intensity, LightType type, const LightAtTarget& at, LightUnits units);

}  // namespace shadelab
