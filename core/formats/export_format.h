// The formats the editor's Export writes, with their names and file
// extensions: the same files `shadelab export` (glTF, glb), `shadelab
// export-mtl` (MTL) and `shadelab render` (PNG) write.
#pragma once

namespace shadelab {

enum class ExportFormat { gltf, glb, mtl, png };

inline constexpr ExportFormat kExportFormats[] = {ExportFormat::gltf, ExportFormat::glb, ExportFormat::mtl, ExportFormat::png};

// What a user reads when choosing the format.
constexpr const char* export_format_name(ExportFormat format) {
    switch (format) {
        case ExportFormat::gltf: return "glTF 2.0 (.gltf + .bin)";
        case ExportFormat::glb: return "glTF 2.0 binary (.glb)";
        case ExportFormat::mtl: return "Wavefront material (.mtl)";
        case ExportFormat::png: return "PNG image of the preview (.png)";
    }
    return "?";
}

// The file name extension, with its dot.
constexpr const char* extension(ExportFormat format) {
    switch (format) {
        case ExportFormat::gltf: return ".gltf";
        case ExportFormat::glb: return ".glb";
        case ExportFormat::mtl: return ".mtl";
        case ExportFormat::png: return ".png";
    }
    return "";
}

}  // namespace shadelab
