// Export: the current state as a file. The panel chooses the format and the
// file; the editor writes it and hands back the outcome to show.
#pragma once

#include "core/formats/export_format.h"
#include "core/formats/gltf_look.h"
#include "ui/file_browser.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::ui {

using shadelab::ExportFormat;

struct ExportPanelState {
    ExportFormat format = ExportFormat::png;
    FileBrowser browser{{}, "", {".png"}, false, ""};
    bool include_mesh = true;    // glTF: the preview mesh, or the material alone
    bool include_lights = false; // glTF: KHR_lights_punctual and the camera
    std::string message;         // the outcome of the last export
    bool ok = false;
};

// Returns the path to write when the user presses Export (or Enter in the name field).
// For glTF, `look` (when given) is shown: the material by Phong beside the exported one.
std::optional<std::filesystem::path> export_panel(ExportPanelState& state, const std::vector<ExportFormat>& formats,
                                                  const LookPreview* look = nullptr);

}  // namespace shadelab::ui
