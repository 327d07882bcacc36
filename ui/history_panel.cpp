// History: every undo step, the current one highlighted; click one to go there.
#include "ui/panels.h"

namespace shadelab::ui {

std::optional<std::size_t> history_panel(const std::vector<std::string>& labels, std::size_t current) {
    std::optional<std::size_t> clicked;
    for (std::size_t i = 0; i < labels.size(); ++i) {
        ImGui::PushID(int(i));
        const bool future = i > current;
        if (future) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        if (ImGui::Selectable(labels[i].c_str(), i == current)) clicked = i;
        if (future) ImGui::PopStyleColor();
        if (i == current && ImGui::IsWindowAppearing()) ImGui::SetScrollHereY();
        ImGui::PopID();
    }
    return clicked;
}

}  // namespace shadelab::ui
