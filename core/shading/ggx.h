// glTF 2.0's metallic-roughness BRDF (the specification's Appendix B, with
// KHR_materials_specular), evaluated for one punctual light: what a glTF viewer draws
// for an exported material (docs/gltf.md). Pure functions in double precision; the
// factors are those of core/formats/material_mapping.h, passed in as plain numbers so
// that this room needs nothing above it.
#pragma once

#include "core/model/model.h"

namespace shadelab {

struct GgxMaterial {
    Color base{1, 1, 1};          // baseColorFactor (rgb)
    double metallic = 1.0;        // metallicFactor
    double roughness = 1.0;       // roughnessFactor; alpha = roughness^2
    Color specular_color{1, 1, 1};  // KHR_materials_specular.specularColorFactor
    double specular = 1.0;        // KHR_materials_specular.specularFactor (also F90)
    double f0_ior = 0.04;         // ((ior - 1) / (ior + 1))^2, 0.04 for ior 1.5
};

// The Trowbridge-Reitz (GGX) distribution D = alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2).
double ggx_distribution(double n_dot_h, double alpha);

// The height-correlated Smith visibility V = G / (4 N.L N.V) =
// 0.5 / (N.L sqrt((N.V)^2 (1 - alpha^2) + alpha^2) + N.V sqrt((N.L)^2 (1 - alpha^2) + alpha^2)).
double smith_ggx_visibility(double n_dot_l, double n_dot_v, double alpha);

// Schlick's Fresnel F = F0 + (F90 - F0) (1 - V.H)^5.
double fresnel_schlick(double f0, double f90, double v_dot_h);

// Outgoing radiance towards V from a surface of normal N lit from L (unit vectors, L to
// the light) by the irradiance `irradiance` (at normal incidence):
//   (f_diffuse + f_specular) irradiance (N.L), 0 where N.L <= 0 or N.V <= 0, with
//   dielectric = mix(c_diff / pi, V D, F_d), F_d from F0_d = min(f0_ior specularColor, 1) specular
//   and F90 = specular; metal = V D F_m, F_m from F0 = base and F90 = 1;
//   f = mix(dielectric, metal, metallic).
Color ggx_radiance(const GgxMaterial& material, const Vec3& n, const Vec3& l, const Vec3& v, const Color& irradiance);

}  // namespace shadelab
