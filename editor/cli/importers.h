// The formats `shadelab import FILE` reads, chosen by FILE's extension.
//
// To add a format: write `int import_<format>(const ImportRequest&)` in its own
// editor/commands/import_<format>.cpp (say what it made with status(), return an exit code
// of commands.h), declare it here, and add one row to kImporters in
// import_command.cpp.
#pragma once

#include "editor/cli/conventions.h"

#include <string>

namespace shadelab::cli {

struct ImportRequest {
    std::string input;       // the file to import
    std::string output_dir;  // where the presets go; empty: the user library
    bool force = false;      // replace presets that already exist (keeping a .bak)
    std::string material;    // glTF: which material, by name or index
    Verbosity verbosity;     // -q/-v: status lines and warnings on standard error
};

// Wavefront .mtl: one material preset per newmtl (editor/cli/import_mtl.cpp).
int import_mtl(const ImportRequest& request);
// glTF 2.0 .gltf/.glb: one material as one preset file, -o PRESET.json (editor/cli/import_gltf.cpp).
int import_gltf(const ImportRequest& request);

// IMAGE.png | IMAGE.exr written by shadelab render: the preset in its metadata
// (editor/cli/import_image.cpp). -o names a .json file or a folder
// (<stem>.json inside it); without -o the preset goes to standard output.
int import_image(const ImportRequest& request);

}  // namespace shadelab::cli
