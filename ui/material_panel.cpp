// Material: the seed's material properties ka, kd, ks and n.
#include "ui/panels.h"

#include <cmath>
#include <limits>

namespace shadelab::ui {

void material_panel(PanelContext& ctx, Material& material, SpecularModel specular_model) {
    section("Reflection coefficients");
    color_field(ctx, "ka", material.ka, 1.0,
                "ka: coefficient of ambient reflection, per RGB channel in [0,1].\n"
                "Enters the ambient term  La·ka.");
    color_field(ctx, "kd", material.kd, 1.0,
                "kd: coefficient of diffuse reflection, per RGB channel in [0,1].\n"
                "Enters the diffuse (Lambert) term  f_att·Ld·kd·max(N·L, 0).");
    color_field(ctx, "ks", material.ks, 1.0,
                "ks: coefficient of specular reflection, per RGB channel in [0,1].\n"
                "Enters the specular term  f_att·Ls·ks·max(R·V, 0)^n  (or (N·H)^n).");

    section("Shininess");
    log_slider(ctx, "n", material.shininess, 1.0, 1000.0,
               "n: the specular (shininess) exponent, 1 to 1000 on a logarithmic scale.\n"
               "Enters the specular term as the power  (R·V)^n  or  (N·H)^n: larger n, smaller and sharper highlight.");

    // The specular lobe: cos^n of the angle between R and V (or between N and H).
    const float n = static_cast<float>(material.shininess);
    const bool blinn = specular_model == SpecularModel::blinn_phong;
    plot_function("lobe", [n](float degrees) { return std::pow(std::cos(degrees * 3.14159265f / 180.0f), n); }, 0.0f,
                  90.0f, 0.0f, 1.0f, std::numeric_limits<float>::quiet_NaN(),
                  blinn ? "(N·H)^n against the angle between N and H, 0° to 90°"
                        : "(R·V)^n = cos^n against the angle between R and V, 0° to 90°",
                  ImVec2(0, ImGui::GetFontSize() * 5.0f));
}

}  // namespace shadelab::ui
