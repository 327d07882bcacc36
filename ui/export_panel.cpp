#include "ui/export_panel.h"

#include "ui/theme.h"
#include "ui/widgets.h"

#include <imgui.h>

namespace shadelab::ui {

namespace {

// One small image, a filled square per pixel (no texture: the panel draws no GPU images).
void draw_look(const LookPreview& look, const std::vector<Color>& pixels, const char* label, float side) {
    ImGui::BeginGroup();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float cell = side / look.size;
    draw->AddRectFilled(origin, ImVec2(origin.x + side, origin.y + side), IM_COL32(0, 0, 0, 255));
    for (int y = 0; y < look.size; ++y)
        for (int x = 0; x < look.size; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * look.size + x;
            if (!look.covered[i]) continue;
            const Color& c = pixels[i];
            const ImVec2 a(origin.x + x * cell, origin.y + y * cell);
            draw->AddRectFilled(a, ImVec2(a.x + cell + 0.5f, a.y + cell + 0.5f),
                                ImGui::ColorConvertFloat4ToU32(ImVec4(float(c.r), float(c.g), float(c.b), 1.0f)));
        }
    ImGui::Dummy(ImVec2(side, side));
    ImGui::TextUnformatted(label);
    ImGui::EndGroup();
}

}  // namespace

std::optional<std::filesystem::path> export_panel(ExportPanelState& state, const std::vector<ExportFormat>& formats,
                                                  const LookPreview* look) {
    std::optional<std::filesystem::path> chosen;
    if (ImGui::BeginCombo("format", export_format_name(state.format))) {
        for (ExportFormat f : formats)
            if (ImGui::Selectable(export_format_name(f), f == state.format)) state.format = f;
        ImGui::EndCombo();
    }
    // Keep the file name's extension in step with the format.
    const std::string ext = extension(state.format);
    state.browser.extensions = {ext};
    if (!state.browser.file_name.empty()) {
        std::filesystem::path name(state.browser.file_name);
        if (name.extension() != ext) state.browser.file_name = name.replace_extension(ext).string();
    }
    if (state.format == ExportFormat::gltf || state.format == ExportFormat::glb) {
        ImGui::Checkbox("with the preview mesh", &state.include_mesh);
        tooltip("Off: the material alone, with no mesh (glTF viewers then show nothing).");
        ImGui::Checkbox("with lights and camera", &state.include_lights);
        tooltip("The scene's lights as KHR_lights_punctual and the camera as a glTF camera.");
        if (look && look->size > 0) {
            const float side = ImGui::GetFontSize() * 5.0f;
            draw_look(*look, look->phong, "Phong", side);
            ImGui::SameLine();
            draw_look(*look, look->gltf, "glTF (GGX)", side);
            tooltip("The material under one light, no ambient, in linear light encoded to sRGB: by the Phong\n"
                    "model, and by glTF's BRDF with the exported roughness and specular, as a glTF viewer\n"
                    "draws it (docs/gltf.md).");
        }
    }
    if (auto picked = file_browser(state.browser, ImGui::GetFontSize() * 12.0f)) chosen = picked;
    ImGui::BeginDisabled(state.browser.file_name.empty());
    if (ImGui::Button("Export", ImVec2(ImGui::GetFontSize() * 7.0f, 0))) chosen = state.browser.chosen();
    ImGui::EndDisabled();
    if (!state.message.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, state.ok ? kOkColour : kErrorColour);
        ImGui::TextWrapped("%s", state.message.c_str());
        ImGui::PopStyleColor();
    }
    return chosen;
}

}  // namespace shadelab::ui
