// Phong light strength <-> glTF candela and lux (docs/gltf.md, "Light units").
#include "core/formats/light_units.h"

#include "core/shading/illumination.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace shadelab {

std::optional<LightUnits> parse_light_units(std::string_view name) {
    if (name == "spec") return LightUnits::spec;
    if (name == "unitless") return LightUnits::unitless;
    return std::nullopt;
}

const char* light_units_name(LightUnits units) { return units == LightUnits::spec ? "spec" : "unitless"; }

LightAtTarget light_at_target(const Light& light, const Scene& scene) {
    if (light.type == LightType::directional) return {};
    double d = glm::length(light.position - scene.camera.target);
    if (!(d > 0)) d = 1.0;
    const Attenuation& a = light.attenuation;
    // f_att of docs/model.md, the renderer's own function, at the target's distance.
    const double f_att = attenuation(static_cast<float>(a.c1), static_cast<float>(a.c2), static_cast<float>(a.c3),
                                     static_cast<float>(d), scene.render.attenuation_limit);
    return {d, f_att};
}

namespace {

// glTF intensity per unit of Phong strength (docs/gltf.md): 683 pi d^2 f_att for
// point and spot lights (candela), 683 pi for directional lights (lux).
double scale(LightType type, const LightAtTarget& at, LightUnits units) {
    const double efficacy = units == LightUnits::spec ? kLumensPerWatt : 1.0;
    const double geometry = type == LightType::directional ? 1.0 : at.distance * at.distance * at.attenuation;
    return efficacy * M_PI * geometry;
}

}  // namespace

double gltf_light_intensity(double phong, LightType type, const LightAtTarget& at, LightUnits units) {
    return phong * scale(type, at, units);
}

double phong_light_strength(double gltf_intensity, LightType type, const LightAtTarget& at, LightUnits units) {
    const double s = scale(type, at, units);
    return s > 0 ? gltf_intensity / s : 0.0;
}

}  // namespace shadelab
