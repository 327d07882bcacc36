// Presets made from other files, chosen by the file's extension, as
// `shadelab import` reads them (docs/cli.md): every material of a Wavefront
// MTL or a glTF 2.0 file, and the preset a PNG or OpenEXR image from
// `shadelab render` carries in its metadata.
#pragma once

#include "core/formats/preset_io.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

// A file that carries no preset this reads: an unknown extension, an image
// without Shadelab metadata, a glTF file with no importable material.
// what() is "<file>: <reason>".
class PresetImportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The extensions import_presets() reads, lower case with the dot.
inline constexpr std::string_view kPresetImportExtensions[] = {".mtl", ".gltf", ".glb", ".png", ".exr"};

// The presets of `path`, in file order: one per MTL newmtl, one per glTF
// material that can be imported (each that cannot is named in `warnings`),
// or the one preset an image carries (read as "<file> (metadata)"). What the
// formats clamp or drop is appended to `warnings`. Throws PresetImportError,
// and the formats' own errors (MtlError, GltfError, ImageIoError, PresetError,
// BoundedReadError for an image too large or not a regular file).
std::vector<Preset> import_presets(const std::filesystem::path& path, std::vector<std::string>* warnings = nullptr);

}  // namespace shadelab
