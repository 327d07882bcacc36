// The mesh a preset names: a built-in shape or a glTF file, and where that file
// is found relative to the preset (docs/gltf.md).
#pragma once

#include "core/model/mesh.h"
#include "core/model/model.h"

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab {

// The mesh a MeshSpec names. A `file` mesh (core/formats/gltf_io.h) is looked up
// relative to `base_dir` (the preset's folder) unless its path is absolute;
// it throws GltfError when the file cannot be read, and appends what it
// skipped to `warnings`.
Mesh build_mesh(const MeshSpec& spec, const std::filesystem::path& base_dir = {},
                std::vector<std::string>* warnings = nullptr);

// A `file` mesh's path as an editor keeps it while it edits: absolute, found
// from `preset_dir`, the folder of the preset it was read from, so the mesh
// stays found wherever the work is saved next. Other shapes are unchanged.
MeshSpec mesh_found_from(MeshSpec spec, const std::filesystem::path& preset_dir);
// The path as a preset saved into `preset_dir` writes it: relative to that
// folder when the file lies inside it (the two move together), else absolute.
MeshSpec mesh_relative_to(MeshSpec spec, const std::filesystem::path& preset_dir);

}  // namespace shadelab
