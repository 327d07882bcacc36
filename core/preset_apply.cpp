#include "core/preset.h"

namespace shadelab {

void apply_preset(const Preset& preset, Material& material, Scene& scene) {
    if (preset.material) material = *preset.material;
    if (preset.scene) scene = *preset.scene;
}

}  // namespace shadelab
