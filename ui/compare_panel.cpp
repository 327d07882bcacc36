#include "ui/compare_panel.h"

#include "core/model/enum_names.h"
#include "ui/widgets.h"

namespace shadelab::ui {

void compare_panel(CompareState& state, const std::vector<std::string>& presets) {
    PanelContext view;  // a view setting, not an edit of the document
    ImGui::TextWrapped("Split the preview: the left side shows one variant, the right side the other, "
                       "with the same camera, lights and mesh.");
    const char* modes[] = {"off", "two shading models", "two specular models", "another preset's material"};
    int mode = int(state.mode);
    const int mode_count = presets.empty() ? 3 : 4;
    if (ImGui::Combo("compare", &mode, modes, mode_count)) state.mode = CompareState::Mode(mode);
    switch (state.mode) {
        case CompareState::Mode::off: break;
        case CompareState::Mode::shading:
            enum_combo(view, "left", state.left_shading, EnumNames<Shading>::table, "Shading model of the left side.");
            enum_combo(view, "right", state.right_shading, EnumNames<Shading>::table, "Shading model of the right side.");
            break;
        case CompareState::Mode::specular_model:
            enum_combo(view, "left", state.left_specular, EnumNames<SpecularModel>::table, "Specular model of the left side.");
            enum_combo(view, "right", state.right_specular, EnumNames<SpecularModel>::table, "Specular model of the right side.");
            break;
        case CompareState::Mode::preset:
            ImGui::TextDisabled("left: the current material");
            if (ImGui::BeginCombo("right", state.preset_name.empty() ? "(choose a preset)" : state.preset_name.c_str())) {
                for (const std::string& name : presets)
                    if (ImGui::Selectable(name.c_str(), name == state.preset_name)) {
                        state.preset_name = name;
                        state.preset_material.reset();
                    }
                ImGui::EndCombo();
            }
            break;
    }
    if (state.mode != CompareState::Mode::off) {
        ImGui::SliderFloat("split", &state.split, 0.0f, 1.0f, "%.2f");
        tooltip("Where the right side starts, as a fraction of the width.");
    }
}

}  // namespace shadelab::ui
