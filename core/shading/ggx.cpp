// glTF 2.0's BRDF for one punctual light (docs/gltf.md; glTF 2.0 Appendix B).
#include "core/shading/ggx.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace shadelab {

double ggx_distribution(double n_dot_h, double alpha) {
    // D = alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2)
    const double a2 = alpha * alpha;
    const double d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (M_PI * d * d);
}

double smith_ggx_visibility(double n_dot_l, double n_dot_v, double alpha) {
    // V = 0.5 / (N.L sqrt((N.V)^2 (1 - a^2) + a^2) + N.V sqrt((N.L)^2 (1 - a^2) + a^2))
    const double a2 = alpha * alpha;
    const double ggx_v = n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
    const double ggx_l = n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    const double sum = ggx_v + ggx_l;
    return sum > 0.0 ? 0.5 / sum : 0.0;
}

double fresnel_schlick(double f0, double f90, double v_dot_h) {
    // F = F0 + (F90 - F0) (1 - V.H)^5
    const double m = std::clamp(1.0 - v_dot_h, 0.0, 1.0);
    return f0 + (f90 - f0) * m * m * m * m * m;
}

Color ggx_radiance(const GgxMaterial& material, const Vec3& n, const Vec3& l, const Vec3& v, const Color& irradiance) {
    const double n_dot_l = glm::dot(n, l);
    const double n_dot_v = glm::dot(n, v);
    if (n_dot_l <= 0.0 || n_dot_v <= 0.0) return Color(0.0);
    const Vec3 sum = l + v;
    const Vec3 h = glm::length(sum) > 0.0 ? glm::normalize(sum) : n;
    const double n_dot_h = std::max(glm::dot(n, h), 0.0);
    const double v_dot_h = std::max(glm::dot(v, h), 0.0);
    const double alpha = material.roughness * material.roughness;
    const double vd = smith_ggx_visibility(n_dot_l, n_dot_v, alpha) * ggx_distribution(n_dot_h, alpha);
    Color out;
    for (int i = 0; i < 3; ++i) {
        const double f0_d = std::min(material.f0_ior * material.specular_color[i], 1.0) * material.specular;
        const double f_d = fresnel_schlick(f0_d, material.specular, v_dot_h);
        // mix(c_diff / pi, V D, F): the diffuse layer gets what the specular one does not reflect.
        const double dielectric = (1.0 - f_d) * material.base[i] / M_PI + f_d * vd;
        const double metal = fresnel_schlick(material.base[i], 1.0, v_dot_h) * vd;
        const double f = (1.0 - material.metallic) * dielectric + material.metallic * metal;
        out[i] = f * irradiance[i] * n_dot_l;
    }
    return out;
}

}  // namespace shadelab
