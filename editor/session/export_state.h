// The Export panel's writing: the editor's current state as a file, the same
// bytes `shadelab export` (glTF, glb), `shadelab export-mtl` (MTL) and
// `shadelab render` (PNG, with the preset in its metadata) write for it.
#pragma once

#include "core/model/mesh.h"
#include "core/formats/preset_io.h"
#include "core/formats/export_format.h"

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::editor {

struct ExportChoice {
    ExportFormat format = ExportFormat::png;
    bool include_mesh = true;     // glTF: the preview mesh, or the material alone
    bool include_lights = false;  // glTF: KHR_lights_punctual and the camera
};

// Writes `preset` (the document, with a material and a scene) to `path`
// atomically; `mesh` is the preview mesh, or null when it cannot be built (an
// export that needs it then fails). Returns the warnings (clamped values);
// throws std::exception with a message naming the file on failure.
std::vector<std::string> export_state(const std::filesystem::path& path, const Preset& preset, const Mesh* mesh,
                                      const ExportChoice& choice);

}  // namespace shadelab::editor
