// glTF 2.0: presets exported as materials on a preview mesh, materials imported
// back as presets, and glTF meshes loaded as preview meshes (docs/gltf.md).
// Only the gltf_*.cpp files beside it know tinygltf, through their private door
// gltf_tinygltf.h (docs/architecture.md); this header speaks our types.
#pragma once

#include "core/model/mesh.h"
#include "core/formats/light_units.h"
#include "core/formats/preset_io.h"

#include "core/formats/bounded_read.h"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// A glTF file that cannot be read or written. what() is "<file>: <problem>",
// the problem naming the glTF field, e.g.
// `chair.glb: accessors[2]: reads bytes [0, 4800) of bufferViews[1], which has 1200 bytes`.
class GltfError : public std::runtime_error {
public:
    GltfError(const std::string& source, const std::string& problem)
        : std::runtime_error(source + ": " + problem) {}
};

struct GltfExportOptions {
    bool binary = false;        // .glb (one binary file) instead of .gltf (JSON, buffer embedded)
    std::optional<Mesh> mesh;   // the preview mesh the material is shown on; none: material only
    bool lights = false;        // the scene's lights as KHR_lights_punctual, its camera as a glTF camera
    double metallic = 0.0;      // metallicFactor (docs/gltf.md: how kd and ks are solved for it)
    LightUnits light_units = LightUnits::spec;  // how the lights' intensities are written (docs/gltf.md)
};

struct GltfExport {
    std::string bytes;                  // the whole .gltf text or .glb file
    std::vector<std::string> warnings;  // each value that had to be clamped, each thing glTF cannot hold
};

// The asset for `preset`: its material (Material{} for a scene-only preset)
// mapped to metallic-roughness + KHR_materials_specular, the whole preset in
// the material's `extras` so that import gives it back exactly.
GltfExport export_gltf(const Preset& preset, const GltfExportOptions& options);

// export_gltf, written atomically to `path` (core/formats/atomic_file.h: a temporary
// file in the same folder, fsync, rename): a failed export never leaves a
// half-written file. Throws AtomicFileError when the file cannot be written.
std::vector<std::string> write_gltf(const std::filesystem::path& path, const Preset& preset,
                                    const GltfExportOptions& options);

// One material of a glTF asset, as the preset it imports as. A material without a
// Shadelab preset in its extras gets the file's KHR_lights_punctual lights and camera
// as its preset's scene (docs/gltf.md, "The file's lights and camera"), when the file places a light.
struct GltfMaterial {
    std::string name;                   // as in the file; may be empty
    bool from_shadelab = false;         // its extras hold a Shadelab preset, read back exactly
    std::optional<Preset> preset;       // none when `error` says why it cannot be imported
    std::string error;
    std::vector<std::string> warnings;  // what the inverse mapping clamped or dropped
};

// Every material of a .gltf or .glb file (the format is told by the content).
std::vector<GltfMaterial> read_gltf_materials(const std::filesystem::path& path);
// The same from bytes in memory; `source` names them in messages, external
// buffers are looked up in `base_dir`.
std::vector<GltfMaterial> parse_gltf_materials(std::string_view bytes, const std::string& source,
                                               const std::filesystem::path& base_dir = {});

// The triangles of every primitive of every mesh node of the default scene
// (or of every root node when there is no scene), in world space by the node
// transforms, then scaled and moved into the unit sphere at the origin.
// Normals are taken from the file, or averaged from the faces where missing.
// Points and lines are skipped with a warning; strips and fans become
// triangles. Every index, accessor and buffer view is checked before it is read.
Mesh load_gltf_mesh(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr);
Mesh parse_gltf_mesh(std::string_view bytes, const std::string& source, const std::filesystem::path& base_dir = {},
                     std::vector<std::string>* warnings = nullptr);

// The largest file and the most vertices or indices this reads; beyond, the file is refused.
inline constexpr std::uintmax_t kMaxGltfFileBytes = kMaxGltfBytes;
inline constexpr std::size_t kMaxGltfElements = std::size_t{1} << 26;

}  // namespace shadelab
