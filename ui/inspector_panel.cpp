// Pixel inspector: the seed's equation at one pixel, term by term.
#include "core/render/display.h"
#include "core/render/image.h"
#include "ui/panels.h"

#include <algorithm>
#include <cstdio>

namespace shadelab::ui {

namespace {

void row(const char* name, const char* help, const char* format, ...) IM_FMTARGS(3);
void row(const char* name, const char* help, const char* format, ...) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(name);
    tooltip(help);
    ImGui::TableSetColumnIndex(1);
    va_list args;
    va_start(args, format);
    ImGui::TextV(format, args);
    va_end(args);
}

void vec_row(const char* name, const char* help, glm::vec3 v) { row(name, help, "(%.4f, %.4f, %.4f)", v.x, v.y, v.z); }

void colour_row(const char* name, const char* help, glm::vec3 v) {
    vec_row(name, help, v);
    ImGui::SameLine();
    const ImVec4 c(std::clamp(v.x, 0.0f, 1.0f), std::clamp(v.y, 0.0f, 1.0f), std::clamp(v.z, 0.0f, 1.0f), 1.0f);
    ImGui::ColorButton("##swatch", c, ImGuiColorEditFlags_NoTooltip, ImVec2(ImGui::GetFontSize(), ImGui::GetFontSize()));
}

}  // namespace

void inspector_panel(const std::optional<PixelProbe>& probe, const Scene& scene, float display_scale) {
    if (!probe) {
        ImGui::TextWrapped("Hover the preview to see every term of the equation at that pixel.");
        return;
    }
    ImGui::Text("pixel (%d, %d)", probe->x, probe->y);
    if (!probe->hit) {
        const glm::vec3 bg(scene.render.background);
        ImGui::Text("background (%.3f, %.3f, %.3f)", bg.x, bg.y, bg.z);
        return;
    }
    const bool blinn = scene.render.specular_model == SpecularModel::blinn_phong;
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp;
    if (ImGui::BeginTable("point", 2, flags)) {
        ImGui::TableSetupColumn("term", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 5.5f);
        ImGui::TableSetupColumn("value");
        row("triangle", "The mesh triangle the z-buffer kept at this pixel.", "%u", probe->triangle);
        vec_row("P", probe->shading == Shading::flat ? "The polygon's centroid (flat shading evaluates there)."
                                                     : "The surface point, interpolated.",
                probe->position);
        vec_row("N", probe->shading == Shading::flat ? "The face normal." : "The interpolated normal, renormalised.",
                probe->normal);
        vec_row("V", "Unit vector from P to the viewer.", probe->view);
        colour_row("La·ka", "The ambient term.", probe->ambient);
        ImGui::EndTable();
    }
    if (probe->shading == Shading::gouraud)
        ImGui::TextWrapped("Gouraud: each light's diffuse and specular are its vertex values interpolated; "
                           "the vectors are shown at the interpolated point.");

    for (const LightContribution& c : probe->lights) {
        const Light& light = scene.lights[c.light];
        char title[48];
        std::snprintf(title, sizeof title, "Light %zu (%s)", c.light + 1, std::string(enum_name(light.type)).c_str());
        ImGui::PushID(int(c.light));
        if (ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen) && ImGui::BeginTable("light", 2, flags)) {
            ImGui::TableSetupColumn("term", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 5.5f);
            ImGui::TableSetupColumn("value");
            const LightTerms& t = c.terms;
            vec_row("L", "Unit vector from P to the light.", t.l);
            vec_row(blinn ? "H" : "R", blinn ? "Halfway vector H = (L+V)/|L+V|." : "Reflection R = 2(N·L)N − L.", t.r_or_h);
            row("N·L", "cos θ between N and L (no light where <= 0).", "%.4f", t.n_dot_l);
            row(blinn ? "N·H" : "R·V", "The specular cosine, raised to n.", "%.4f", t.spec_cos);
            if (light.type != LightType::directional) row("d", "Distance from P to the light.", "%.4f", t.distance);
            if (light.type == LightType::spot) row("spot", "The spot factor max(−L·D, 0)^e inside the cone, 0 outside.", "%.4f", t.spot);
            row("f_att", "min(1/(c1 + c2·d + c3·d²), 1).", "%.4f", t.f_att);
            colour_row("diffuse", "f_att·Ld·kd·max(N·L, 0)", c.diffuse);
            colour_row("specular", blinn ? "f_att·Ls·ks·max(N·H, 0)^n" : "f_att·Ls·ks·max(R·V, 0)^n", c.specular);
            ImGui::EndTable();
        }
        ImGui::PopID();
    }

    ImGui::Separator();
    const glm::vec3 shown = glm::clamp(probe->radiance * display_scale, 0.0f, 1.0f);
    if (ImGui::BeginTable("sum", 2, flags)) {
        ImGui::TableSetupColumn("term", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 5.5f);
        ImGui::TableSetupColumn("value");
        colour_row("I", "La·ka + Σ f_att·[Ld·kd·max(N·L,0) + Ls·ks·spec]: the sum of the rows above.", probe->radiance);
        colour_row("shown", scene.render.overflow == Overflow::clamp ? "I clamped to [0,1]." : "I divided by the image's largest channel value.",
                   shown);
        const ColorSpace space = scene.render.color_space;
        row("bytes", space == ColorSpace::linear ? "round(255·sRGB(I)): linear light, sRGB-encoded." : "round(255·I), no gamma.",
            "(%d, %d, %d)", display_byte(shown.x, space), display_byte(shown.y, space), display_byte(shown.z, space));
        ImGui::EndTable();
    }
}

}  // namespace shadelab::ui
