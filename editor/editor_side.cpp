// The side window: the pixel inspector over the history of edits.
#include "editor/editor.h"

#include "ui/widgets.h"

#include <imgui.h>
#include <imgui_internal.h>  // FindWindowByName: the window keeps the width the user gave it

#include <algorithm>

namespace shadelab::editor {

void Editor::draw_side(float top, float bottom) {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    const float height = bottom - top;
    float width = ImGui::GetFontSize() * 22.0f;
    if (ImGuiWindow* side = ImGui::FindWindowByName(kInspectorWindow)) width = side->Size.x;
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x - width, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSizeConstraints(ImVec2(ImGui::GetFontSize() * 15.0f, height),
                                        ImVec2(std::max(ImGui::GetFontSize() * 15.0f, viewport->WorkSize.x * 0.4f), height));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin(kInspectorWindow, nullptr, flags)) {
        Document& document = session_.document();
        const float history_height = std::max(ImGui::GetFontSize() * 6.0f, height * 0.3f);
        ui::section("Pixel inspector");
        if (ImGui::BeginChild("inspector", ImVec2(0, -history_height), false)) {
            const Model& probed = view_.probed_model ? *view_.probed_model : document.model();
            ui::inspector_panel(view_.probe, probed.scene, view_.shown ? view_.shown->display_scale[view_.probe_side] : 1.0f);
        }
        ImGui::EndChild();
        ui::section("History");
        if (ImGui::BeginChild("history", ImVec2(0, 0), true)) {
            std::vector<std::string> labels;
            for (const Document::Step& step : document.history()) labels.push_back(step.label);
            if (auto step = ui::history_panel(labels, document.current_step())) {
                document.jump_to(*step);
                schedule_autosave();
            }
        }
        ImGui::EndChild();
    }
    ImGui::End();
}

}  // namespace shadelab::editor
