// Where a preset's `file` mesh is found: absolute while edited, relative to
// the preset's folder when saved (core/mesh.h).
#include "core/mesh.h"

namespace shadelab {

MeshSpec mesh_found_from(MeshSpec spec, const std::filesystem::path& preset_dir) {
    if (spec.shape != MeshShape::file || spec.path.empty()) return spec;
    const std::filesystem::path path(spec.path);
    if (path.is_relative()) spec.path = std::filesystem::absolute(preset_dir / path).lexically_normal().string();
    return spec;
}

MeshSpec mesh_relative_to(MeshSpec spec, const std::filesystem::path& preset_dir) {
    if (spec.shape != MeshShape::file || spec.path.empty()) return spec;
    const std::filesystem::path file = std::filesystem::absolute(spec.path).lexically_normal();
    const std::filesystem::path dir = std::filesystem::absolute(preset_dir).lexically_normal();
    const std::filesystem::path relative = file.lexically_relative(dir);
    const bool inside = !relative.empty() && *relative.begin() != "..";
    spec.path = (inside ? relative : file).generic_string();
    return spec;
}

}  // namespace shadelab
