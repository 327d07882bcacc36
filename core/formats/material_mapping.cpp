#include "core/formats/material_mapping.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shadelab {

namespace {

std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", x);
    return text;
}

// Clamps `x` into [lo, hi]; a value that moves (or is not a number) gets a warning.
double clamped(double x, double lo, double hi, const std::string& field, std::vector<std::string>& warnings) {
    if (std::isnan(x)) {
        warnings.push_back(field + ": not a number, set to " + number(lo));
        return lo;
    }
    if (x < lo || x > hi) {
        const double to = std::clamp(x, lo, hi);
        warnings.push_back(field + ": " + number(x) + " is outside [" + number(lo) + ", " + number(hi) +
                           "], clamped to " + number(to));
        return to;
    }
    return x;
}

std::string channel(const char* field, int i) { return std::string(field) + "[" + std::to_string(i) + "]"; }

}  // namespace

double dielectric_f0(double ior) {
    // Fresnel reflectance at normal incidence, from air into a medium of index ior.
    const double r = (ior - 1.0) / (ior + 1.0);
    return r * r;
}

double blinn_phong_exponent(double shininess, SpecularModel model) {
    // cos(psi)^n ~ exp(-n psi^2 / 2) and cos(psi/2)^m ~ exp(-m psi^2 / 8): equal widths for m = 4n.
    return model == SpecularModel::phong ? 4.0 * shininess : shininess;
}

double roughness_from_shininess(double shininess, SpecularModel model) {
    const double n_b = blinn_phong_exponent(shininess, model);
    // alpha = sqrt(2 / (n_b + 2)); roughness = sqrt(alpha).
    return std::pow(2.0 / (n_b + 2.0), 0.25);
}

double shininess_from_roughness(double roughness, SpecularModel model) {
    const double alpha_squared = roughness * roughness * roughness * roughness;  // alpha = r^2
    const double n_b = 2.0 / alpha_squared - 2.0;                                // alpha^2 = 2 / (n_b + 2)
    return model == SpecularModel::phong ? n_b / 4.0 : n_b;
}

double specular_lobe_scale(double shininess, SpecularModel model) {
    // 4 alpha^2 with alpha^2 = 2 / (n_b + 2), the width correspondence above.
    return 8.0 / (blinn_phong_exponent(shininess, model) + 2.0);
}

Mapped<PbrFactors> phong_to_pbr(const Material& material, SpecularModel model, double metallic) {
    Mapped<PbrFactors> out;
    std::vector<std::string>& warnings = out.warnings;
    PbrFactors& f = out.value;
    f.metallic = clamped(metallic, 0.0, 1.0, "metallicFactor", warnings);
    const double m = f.metallic;
    const double f0_dielectric = dielectric_f0(f.ior);
    const double scale = specular_lobe_scale(material.shininess, model);
    for (int i = 0; i < 3; ++i) {
        const double ks = scale * material.ks[i];  // the lobe's F0 giving Phong's peak
        double base, f0;
        if (m < 1.0) {
            // diffuse = base (1 - m) = kd;  F0 = (1 - m) F0_d + m base = s ks.
            base = material.kd[i] / (1.0 - m);
            base = clamped(base, 0.0, 1.0, channel("baseColorFactor", i), warnings);
            f0 = (ks - m * base) / (1.0 - m);
            f0 = clamped(f0, 0.0, 1.0, channel("specularColorFactor", i) + " (as F0)", warnings);
        } else {
            // A pure metal has no diffuse term: F0 = base = s ks.
            base = clamped(ks, 0.0, 1.0, channel("baseColorFactor", i), warnings);
            f0 = 0.0;
        }
        f.base_color[i] = base;
        f.specular_color[i] = f0 / f0_dielectric;  // F0_d = min(0.04 specularColor, 1) specular, specular = 1
    }
    if (m >= 1.0 && (material.kd.x > 0 || material.kd.y > 0 || material.kd.z > 0))
        warnings.push_back("kd: a fully metallic glTF material has no diffuse colour; kd is kept in extras only");
    f.base_color.a = 1.0;
    f.specular = 1.0;
    f.roughness = clamped(roughness_from_shininess(material.shininess, model), 0.0, 1.0, "roughnessFactor", warnings);
    return out;
}

Mapped<Material> pbr_to_phong(const PbrFactors& factors, SpecularModel model) {
    Mapped<Material> out;
    std::vector<std::string>& warnings = out.warnings;
    Material& material = out.value;
    const double m = clamped(factors.metallic, 0.0, 1.0, "metallicFactor", warnings);
    const double specular = clamped(factors.specular, 0.0, 1.0, "specularFactor", warnings);
    double ior = factors.ior;
    if (std::isnan(ior) || (ior != 0.0 && ior < 1.0)) {
        warnings.push_back("ior: " + number(ior) + " is not 0 or >= 1, using 1.5");
        ior = 1.5;
    }
    // KHR_materials_ior: ior = 0 is an infinitely dense medium, F0 = 1.
    const double f0_dielectric = ior == 0.0 ? 1.0 : dielectric_f0(ior);
    const double r = clamped(factors.roughness, 0.0, 1.0, "roughnessFactor", warnings);
    const double n = shininess_from_roughness(r, model);
    if (!(n <= kMaxShininess)) {
        warnings.push_back("shininess: roughness " + number(r) + " gives n = " + number(n) + ", clamped to " +
                           number(kMaxShininess));
        material.shininess = kMaxShininess;
    } else if (!(n >= kMinImportedShininess)) {
        warnings.push_back("shininess: roughness " + number(r) + " gives n = " + number(n) +
                           " (the model needs n > 0), raised to " + number(kMinImportedShininess));
        material.shininess = kMinImportedShininess;
    } else {
        material.shininess = n;
    }
    const double scale = specular_lobe_scale(material.shininess, model);
    for (int i = 0; i < 3; ++i) {
        const double base = clamped(factors.base_color[i], 0.0, 1.0, channel("baseColorFactor", i), warnings);
        const double color = clamped(factors.specular_color[i], 0.0, HUGE_VAL, channel("specularColorFactor", i), warnings);
        const double f0 = std::min(f0_dielectric * color, 1.0) * specular;
        material.kd[i] = base * (1.0 - m);
        material.ks[i] = ((1.0 - m) * f0 + m * base) / scale;
        if (material.ks[i] > 1.0) {
            warnings.push_back(channel("ks", i) + ": F0 " + number((1.0 - m) * f0 + m * base) + " at roughness " +
                               number(r) + " is a highlight brighter than Phong's ks can hold, clamped to 1");
            material.ks[i] = 1.0;
        }
    }
    material.ka = material.kd;
    if (factors.base_color.a < 1.0)
        warnings.push_back("baseColorFactor[3]: alpha " + number(factors.base_color.a) +
                           " has no Phong equivalent and is ignored");
    return out;
}

}  // namespace shadelab
