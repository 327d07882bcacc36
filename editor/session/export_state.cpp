#include "editor/session/export_state.h"

#include "core/formats/atomic_file.h"
#include "core/formats/gltf_io.h"
#include "core/formats/image_io.h"
#include "core/formats/mtl_io.h"
#include "core/render/display.h"
#include "core/render/renderer.h"

#include <stdexcept>

namespace shadelab::editor {

std::vector<std::string> export_state(const std::filesystem::path& path, const Preset& preset, const Mesh* mesh,
                                      const ExportChoice& choice) {
    if (!preset.material || !preset.scene) throw std::invalid_argument(path.string() + ": nothing to export");
    const auto preview_mesh = [&]() -> const Mesh& {
        if (!mesh) throw std::runtime_error(path.string() + ": the preview mesh could not be built");
        return *mesh;
    };
    switch (choice.format) {
        case ExportFormat::gltf:
        case ExportFormat::glb: {
            GltfExportOptions gltf;
            gltf.binary = choice.format == ExportFormat::glb;
            gltf.lights = choice.include_lights;
            if (choice.include_mesh) gltf.mesh = preview_mesh();
            return write_gltf(path, preset, gltf);
        }
        case ExportFormat::mtl: {
            const std::string name = preset.name.empty() ? path.stem().string() : preset.name;
            std::string comment = "From the Shadelab editor";
            if (!preset.description.empty()) comment += "\n" + preset.description;
            write_file_atomically(path, format_mtl(name, *preset.material, comment));
            return {};
        }
        case ExportFormat::png: {
            // The preview at full resolution, rendered exactly as `shadelab render` renders it.
            Renderer renderer;
            const DisplayImage display = render_display(Model{*preset.material, *preset.scene}, preview_mesh(), renderer);
            ImageWriteOptions write;
            write.preset_json = format_preset(preset);
            write_image(path, image_from_display_bytes(display.rgb, display.width, display.height), write);
            return {};
        }
    }
    throw std::invalid_argument(path.string() + ": unknown export format");
}

}  // namespace shadelab::editor
