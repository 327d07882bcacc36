#include "core/model/preset.h"

namespace shadelab {

void apply_preset(const Preset& preset, Model& model) {
    if (preset.material) model.material = *preset.material;
    if (preset.scene) model.scene = *preset.scene;
}

}  // namespace shadelab
