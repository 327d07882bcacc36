#include "ui/presets_panel.h"

#include "ui/theme.h"

#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>

namespace shadelab::ui {

namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

bool matches(const LibraryEntry& e, const std::string& search) {
    if (search.empty()) return true;
    const std::string needle = lower(search);
    for (const std::string* field : {&e.name, &e.title, &e.description, &e.category})
        if (lower(*field).find(needle) != std::string::npos) return true;
    return false;
}

const char* part_name(ApplyPart part) {
    switch (part) {
        case ApplyPart::both: return "both";
        case ApplyPart::material: return "material";
        case ApplyPart::scene: return "scene";
    }
    return "";
}

}  // namespace

PresetAction presets_panel(PanelContext& ctx, PresetsPanelState& state, const std::vector<LibraryEntry>& entries,
                           const std::function<ImTextureID(const LibraryEntry&)>& thumbnail, const std::string& current,
                           bool dirty) {
    PresetAction action;
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 5.0f);
    ImGui::InputTextWithHint("##search", "search name, description, category", &state.search);
    ImGui::SameLine();
    if (ImGui::Button("Refresh")) action.kind = PresetAction::Kind::refresh;
    tooltip("Read the library folders again.");

    ImGui::TextUnformatted("a click applies");
    for (ApplyPart part : {ApplyPart::both, ApplyPart::material, ApplyPart::scene}) {
        ImGui::SameLine();
        if (ImGui::RadioButton(part_name(part), state.part == part)) state.part = part;
    }
    tooltip("both: the preset's material and scene; material or scene: only that part.\n"
            "A material-only preset keeps the current scene; a rig keeps the current material. Double-click opens.");

    const float thumb = ImGui::GetFontSize() * 3.2f;
    const float list_height = std::max(thumb * 3.0f, ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing() * 3.5f);
    const LibraryEntry* selected = nullptr;
    if (ImGui::BeginChild("##library", ImVec2(0, list_height), true)) {
        std::string category;
        for (const LibraryEntry& e : entries) {
            if (!matches(e, state.search)) continue;
            if (e.category != category) {
                category = e.category;
                ImGui::TextDisabled("%s", e.origin == PresetOrigin::user ? "your presets" : category.c_str());
                ImGui::Separator();
            }
            ImGui::PushID(e.path.string().c_str());
            const ImVec2 start = ImGui::GetCursorPos();
            const bool is_selected = state.selected == e.name;
            if (ImGui::Selectable("##entry", is_selected, ImGuiSelectableFlags_AllowDoubleClick, ImVec2(0, thumb))) {
                state.selected = e.name;
                state.new_name = e.name;
                if (e.problem.empty()) {
                    action.kind = ImGui::IsMouseDoubleClicked(0) ? PresetAction::Kind::open : PresetAction::Kind::apply;
                    action.name = e.name;
                    action.part = state.part;
                }
            }
            ctx.place("preset " + e.name);
            if (ImGui::IsItemHovered() && !e.description.empty()) {
                ImGui::BeginTooltip();
                ImGui::PushTextWrapPos(ImGui::GetFontSize() * 26.0f);
                ImGui::TextUnformatted(e.description.c_str());
                ImGui::TextDisabled("%s", e.path.string().c_str());
                ImGui::PopTextWrapPos();
                ImGui::EndTooltip();
            }
            ImGui::SetCursorPos(start);
            if (ImTextureID texture = e.problem.empty() ? thumbnail(e) : nullptr) {
                ImGui::Image(texture, ImVec2(thumb, thumb));
            } else {
                ImGui::Dummy(ImVec2(thumb, thumb));
                ImGui::GetWindowDrawList()->AddRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax(),
                                                    ImGui::GetColorU32(ImGuiCol_Border));
            }
            ImGui::SameLine();
            ImGui::BeginGroup();
            const bool open_now = e.name == current;
            ImGui::Text("%s%s%s", e.name.c_str(), open_now ? (dirty ? "  * (open, unsaved)" : "  (open)") : "",
                        e.shadows_shipped ? "  (shadows shipped)" : "");
            if (!e.problem.empty()) {
                ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
                ImGui::TextUnformatted(("broken: " + e.problem).c_str());
                ImGui::PopStyleColor();
            } else {
                ImGui::TextDisabled("%s%s%s", e.has_material ? "material" : "", e.has_material && e.has_scene ? " + " : "",
                                    e.has_scene ? "scene" : "");
            }
            ImGui::EndGroup();
            ImGui::PopID();
            if (is_selected) selected = &e;
        }
    }
    ImGui::EndChild();

    // The document and the selected entry.
    if (ImGui::Button("Save")) action.kind = PresetAction::Kind::save;
    tooltip("Ctrl+S: save the open preset (a shipped preset is saved as your own copy, which shadows it).");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 11.0f);
    ImGui::InputTextWithHint("##name", "new name", &state.new_name);
    ImGui::SameLine();
    ImGui::BeginDisabled(state.new_name.empty());
    if (ImGui::Button("Save as")) {
        action.kind = PresetAction::Kind::save_as;
        action.new_name = state.new_name;
    }
    ImGui::EndDisabled();
    tooltip("Save the current material and scene as a new preset in your library.");

    if (selected) {
        const bool user = selected->origin == PresetOrigin::user;
        ImGui::BeginDisabled(!selected->problem.empty());
        if (ImGui::Button("Open")) {
            action.kind = PresetAction::Kind::open;
            action.name = selected->name;
        }
        ImGui::EndDisabled();
        tooltip("Open the preset as the document (double-click does the same).");
        ImGui::SameLine();
        ImGui::BeginDisabled(state.new_name.empty() || state.new_name == selected->name);
        if (ImGui::Button("Duplicate")) {
            action.kind = PresetAction::Kind::duplicate;
            action.name = selected->name;
            action.new_name = state.new_name;
        }
        tooltip("Copy the selected preset to your library under the new name.");
        ImGui::SameLine();
        ImGui::BeginDisabled(!user);
        if (ImGui::Button("Rename")) {
            action.kind = PresetAction::Kind::rename;
            action.name = selected->name;
            action.new_name = state.new_name;
        }
        ImGui::EndDisabled();
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::BeginDisabled(!user);
        if (ImGui::Button("Delete")) {
            state.pending_delete = selected->name;
            ImGui::OpenPopup("Delete preset?");
        }
        ImGui::EndDisabled();
        if (!user) ImGui::TextDisabled("Shipped presets are read-only: duplicate one to change it.");
    }
    if (ImGui::BeginPopupModal("Delete preset?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("Delete %s from your library?", state.pending_delete.c_str());
        ImGui::TextDisabled("Its file is kept as %s.json.bak.", state.pending_delete.c_str());
        if (ImGui::Button("Delete", ImVec2(ImGui::GetFontSize() * 6.0f, 0))) {
            action.kind = PresetAction::Kind::remove;
            action.name = state.pending_delete;
            state.pending_delete.clear();
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("Cancel", ImVec2(ImGui::GetFontSize() * 6.0f, 0))) {
            state.pending_delete.clear();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    return action;
}

}  // namespace shadelab::ui
