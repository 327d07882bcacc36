#include "ui/export_panel.h"

#include "ui/theme.h"
#include "ui/widgets.h"

#include <imgui.h>

namespace shadelab::ui {

std::optional<std::filesystem::path> export_panel(ExportPanelState& state, const std::vector<ExportFormat>& formats) {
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
