// Material: the seed's material properties ka, kd, ks and n, and OpenGL's emission ke.
#include "ui/panels.h"

#include <cmath>
#include <limits>

namespace shadelab::ui {

void material_panel(PanelContext& ctx, Material& material, SpecularModel specular_model) {
    section("Reflection coefficients");
    color_field(ctx, "ka", material.ka, preset_field("material.ka"));
    color_field(ctx, "kd", material.kd, preset_field("material.kd"));
    color_field(ctx, "ks", material.ks, preset_field("material.ks"));
    color_field(ctx, "ke", material.emission, preset_field("material.emission"));

    section("Shininess");
    log_slider(ctx, "n", material.shininess, preset_field("material.shininess"));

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
