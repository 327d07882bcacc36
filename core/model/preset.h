// Presets: what users keep, as plain data. A preset holds a material, a scene,
// or both; applying it to the edited model replaces what it holds.
#pragma once

#include "core/model/model.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shadelab {

inline constexpr int kPresetFormatVersion = 1;

struct Preset {
    std::string name;
    std::string description;
    std::optional<Material> material;  // a preset may hold a material, a scene, or both
    std::optional<Scene> scene;
    // Fields this version does not know, kept so that a round trip loses
    // nothing: JSON pointer (e.g. "/scene/render/tonemap") -> the value as JSON text.
    std::vector<std::pair<std::string, std::string>> unknown_fields;
};

// Loads a preset into the edited model: its material replaces the model's
// material and its scene the model's scene, each only if the preset has one. A
// material-only preset keeps the current scene; a rig (scene-only) keeps the
// material.
void apply_preset(const Preset& preset, Model& model);

}  // namespace shadelab
