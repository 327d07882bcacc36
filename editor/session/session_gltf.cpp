// `shadelab FILE.glb` and File > Open of a glTF asset: its materials as
// presets to edit, shown on the asset's own triangles (session.h, open_gltf).
#include "editor/session/session.h"

#include "core/formats/file_kind.h"
#include "core/formats/gltf_io.h"
#include "core/formats/preset_import.h"

#include <exception>
#include <utility>

namespace shadelab::editor {

bool Session::open_gltf(const std::filesystem::path& path) {
    std::vector<std::string> warnings;
    std::vector<Preset> presets;
    try {
        presets = import_presets(path, &warnings);
    } catch (const std::exception& e) {  // PresetImportError, GltfError, PresetError: all name the file
        log_.error(e.what());
        return false;
    }
    for (const std::string& w : warnings) log_.error("warning: " + w);

    // The asset's triangles are what the materials were made for; a
    // materials-only asset (no mesh node) leaves each material's own mesh.
    std::optional<MeshSpec> mesh;
    try {
        load_gltf_mesh(path);
        MeshSpec spec;
        spec.shape = MeshShape::file;
        spec.path = std::filesystem::absolute(path).lexically_normal().string();
        mesh = spec;
    } catch (const GltfError& e) {
        log_.info(std::string(e.what()) + "; each material keeps its own preview mesh");
    }
    for (Preset& preset : presets) {
        if (!mesh) continue;
        if (!preset.scene) preset.scene = Scene{};
        preset.scene->mesh = *mesh;
    }

    gltf_file_ = path;
    gltf_materials_ = std::move(presets);
    std::string names;
    for (const Preset& p : gltf_materials_) names += (names.empty() ? "" : ", ") + p.name;
    log_.info("Opened " + path.string() + ": " + std::to_string(gltf_materials_.size()) +
              (gltf_materials_.size() == 1 ? " material (" : " materials (") + names + ")" +
              (mesh ? ", on its own mesh" : "") + (gltf_materials_.size() > 1 ? "; File > glTF materials opens the others" : ""));
    return open_gltf_material(0);
}

bool Session::open_gltf_material(std::size_t index) {
    if (index >= gltf_materials_.size()) {
        log_.error("no glTF material " + std::to_string(index) + " is open");
        return false;
    }
    const Preset& preset = gltf_materials_[index];
    // Unsaved and without a file: Save asks for a name, and the asset is never written over.
    document_.restore(preset, "Import " + preset.name + " from " + gltf_file_.filename().string());
    library_name_.clear();
    disk_stamp_ = {};
    log_.info("Editing \"" + preset.name + "\" from " + gltf_file_.string() + " (unsaved)");
    return true;
}

}  // namespace shadelab::editor
