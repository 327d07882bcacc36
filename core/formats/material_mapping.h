// The Phong material of docs/model.md and glTF 2.0's metallic-roughness material (with
// KHR_materials_specular), mapped onto each other. Pure functions; the
// reasoning, the formulas and a table of n against roughness are in docs/gltf.md.
#pragma once

#include "core/model/model.h"

#include <glm/vec4.hpp>

#include <string>
#include <vector>

namespace shadelab {

// The glTF factors of one material. Defaults are glTF's own defaults.
struct PbrFactors {
    glm::dvec4 base_color{1, 1, 1, 1};  // pbrMetallicRoughness.baseColorFactor, each in [0,1]
    double metallic = 1.0;              // pbrMetallicRoughness.metallicFactor, [0,1]
    double roughness = 1.0;             // pbrMetallicRoughness.roughnessFactor, [0,1]
    Color specular_color{1, 1, 1};      // KHR_materials_specular.specularColorFactor, >= 0
    double specular = 1.0;              // KHR_materials_specular.specularFactor, [0,1]
    double ior = 1.5;                   // KHR_materials_ior.ior (glTF's dielectric default)
};

// Reflectance at normal incidence of a dielectric of index `ior` (Fresnel):
// F0 = ((ior - 1) / (ior + 1))^2; 0.04 for glTF's default ior 1.5.
double dielectric_f0(double ior);

// The Blinn-Phong exponent whose highlight has the width of the model's own:
// (R.V)^n falls off with the angle between R and V, which is about twice the
// angle between N and H, so a Phong exponent n is a Blinn-Phong exponent 4n.
double blinn_phong_exponent(double shininess, SpecularModel model);

// Shininess -> roughness through the microfacet correspondence of a
// Blinn-Phong exponent n_b with Beckmann/GGX alpha (Walter et al. 2007):
// alpha = sqrt(2 / (n_b + 2)), and glTF's roughness r with alpha = r^2:
// r = (2 / (n_b + 2))^(1/4). Strictly decreasing in n; n -> 0 gives r -> 1.
double roughness_from_shininess(double shininess, SpecularModel model);

// The exact inverse: n_b = 2 / r^4 - 2, then n = n_b / 4 for the Phong model.
// r = 0 gives +infinity and r = 1 gives 0: callers clamp (pbr_to_phong does).
double shininess_from_roughness(double roughness, SpecularModel model);

// The factor from Phong's ks to the F0 of the microfacet lobe of the same width whose
// highlight has Phong's peak (docs/gltf.md, "The specular lobe's peak and energy"): at
// the mirror direction the GGX lobe reflects F0 D(0) pi / 4 = F0 / (4 alpha^2) of the
// light, where Phong reflects ks, so F0 = 4 alpha^2 ks = 8 / (n_b + 2) ks.
double specular_lobe_scale(double shininess, SpecularModel model);

// The smallest and largest shininess an imported material gets (the preset
// format accepts (0, 1e6]).
inline constexpr double kMinImportedShininess = 1e-3;
inline constexpr double kMaxShininess = 1e6;

template <class T>
struct Mapped {
    T value;
    std::vector<std::string> warnings;  // one per value that had to be clamped or dropped
};

// Phong -> glTF. glTF's material is diffuse = base (1 - metallic) and
// F0 = mix(F0_dielectric, base, metallic) with F0_dielectric =
// min(0.04 specularColor, 1) specular (KHR_materials_specular). Solved for
// diffuse = kd and F0 = s ks (s = specular_lobe_scale) at the chosen `metallic`;
// metallic 0 (the default) gives base = kd and specularColor = s ks / 0.04 exactly. Values outside
// glTF's ranges are clamped, each with a warning naming the glTF field.
Mapped<PbrFactors> phong_to_pbr(const Material& material, SpecularModel model, double metallic = 0.0);

// glTF -> Phong, the inverse of phong_to_pbr: kd = base (1 - metallic),
// ks = mix(F0_dielectric, base, metallic) / s, n from roughness, and ka = kd
// (glTF has no ambient coefficient; ambient light is taken to be reflected
// like diffuse light, as OpenGL's GL_AMBIENT_AND_DIFFUSE colour material does).
Mapped<Material> pbr_to_phong(const PbrFactors& factors, SpecularModel model);

}  // namespace shadelab
