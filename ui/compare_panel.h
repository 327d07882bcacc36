// Compare: split the preview between two variants with the same camera and lights.
#pragma once

#include "core/model/model.h"

#include <optional>
#include <string>
#include <vector>

namespace shadelab::ui {

struct CompareState {
    enum class Mode { off, shading, specular_model, preset };
    Mode mode = Mode::off;
    Shading left_shading = Shading::gouraud, right_shading = Shading::phong;
    SpecularModel left_specular = SpecularModel::phong, right_specular = SpecularModel::blinn_phong;
    float split = 0.5f;               // where the right side starts, a fraction of the width
    std::string preset_name;          // Mode::preset: the other material's preset
    std::optional<Material> preset_material;
};

// `presets` names the materials that can be compared against; choosing one
// sets state.preset_name and drops preset_material; the session
// (editor/session/session.h) then reads the preset's material.
void compare_panel(CompareState& state, const std::vector<std::string>& presets);

}  // namespace shadelab::ui
