// Where a preset's `file` mesh is found: absolute while edited, relative to
// the preset's folder when saved (core/formats/mesh_source.h).
#include "core/formats/mesh_source.h"

#include "core/formats/gltf_io.h"

#include <stdexcept>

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

Mesh build_mesh(const MeshSpec& spec, const std::filesystem::path& base_dir, std::vector<std::string>* warnings) {
    switch (spec.shape) {
        case MeshShape::file: {
            const std::filesystem::path path(spec.path);
            return load_gltf_mesh(path.is_absolute() || base_dir.empty() ? path : base_dir / path, warnings);
        }
        case MeshShape::sphere: return make_uv_sphere(spec.stacks, spec.slices);
        case MeshShape::cube: return make_cube();
        case MeshShape::torus: return make_torus(spec.stacks, spec.slices);
        case MeshShape::plane: return make_plane(spec.stacks, spec.slices);
        case MeshShape::t_junction: return make_t_junction();
        case MeshShape::corrugated: return make_corrugated(spec.stacks, spec.slices);
        case MeshShape::quad_pair: return make_quad_pair();
    }
    throw std::invalid_argument("unknown mesh shape");
}

}  // namespace shadelab
