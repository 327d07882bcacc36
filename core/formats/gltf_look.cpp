// The Phong and glTF looks of a material, side by side (docs/gltf.md).
#include "core/formats/gltf_look.h"

#include "core/formats/material_mapping.h"
#include "core/shading/ggx.h"
#include "core/shading/illumination.h"

#include <algorithm>
#include <cmath>

namespace shadelab {

double srgb_encode(double linear) {
    // IEC 61966-2-1: 12.92 x below 0.0031308, else 1.055 x^(1/2.4) - 0.055.
    const double x = std::clamp(linear, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

LookPreview gltf_look_preview(const Material& material, SpecularModel model, int size) {
    LookPreview out;
    out.size = std::max(size, 1);
    const std::size_t count = static_cast<std::size_t>(out.size) * out.size;
    out.phong.assign(count, Color(0.0));
    out.gltf.assign(count, Color(0.0));
    out.covered.assign(count, false);

    const PbrFactors f = phong_to_pbr(material, model).value;
    GgxMaterial ggx;
    ggx.base = Color(f.base_color);
    ggx.metallic = f.metallic;
    ggx.roughness = f.roughness;
    ggx.specular_color = f.specular_color;
    ggx.specular = f.specular;
    ggx.f0_ior = dielectric_f0(f.ior);

    const Vec3 l = kLookLightDirection;
    const Vec3 v(0, 0, 1);
    for (int y = 0; y < out.size; ++y) {
        for (int x = 0; x < out.size; ++x) {
            // The pixel's centre on the unit disc, +y up.
            const double px = (x + 0.5) / out.size * 2.0 - 1.0;
            const double py = 1.0 - (y + 0.5) / out.size * 2.0;
            const double r2 = px * px + py * py;
            if (r2 >= 1.0) continue;
            const Vec3 n(px, py, std::sqrt(1.0 - r2));
            const std::size_t i = static_cast<std::size_t>(y) * out.size + x;
            out.covered[i] = true;
            // docs/model.md: Ld kd max(N.L, 0) + Ls ks spec, with Ld = Ls = 1.
            const glm::vec3 nf(n), lf(l), vf(v);
            const float spec = model == SpecularModel::phong
                                   ? specular_phong(nf, lf, vf, static_cast<float>(material.shininess))
                                   : specular_blinn_phong(nf, lf, vf, static_cast<float>(material.shininess));
            const double n_dot_l = std::max(glm::dot(n, l), 0.0);
            const Color phong = material.kd * n_dot_l + material.ks * double(n_dot_l > 0.0 ? spec : 0.0f);
            // The light units give a glTF viewer the irradiance pi times Phong's light.
            const Color gltf = ggx_radiance(ggx, n, l, v, Color(M_PI));
            for (int c = 0; c < 3; ++c) {
                out.phong[i][c] = srgb_encode(phong[c]);
                out.gltf[i][c] = srgb_encode(gltf[c]);
            }
        }
    }
    return out;
}

}  // namespace shadelab
