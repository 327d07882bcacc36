// shadelab import FILE [-o DIR]: presets made from other formats, by FILE's extension.
#include "editor/cli/commands.h"
#include "editor/cli/importers.h"

#include "core/formats/file_kind.h"
#include "core/library/preset_library.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string_view>

namespace shadelab::cli {

namespace {

struct Importer {
    std::string_view extension;    // lower case, with the dot
    std::string_view description;  // for --help
    int (*run)(const ImportRequest&);
};

// One row per format (see importers.h).
constexpr Importer kImporters[] = {
    {".mtl", "Wavefront MTL: one material preset per newmtl", import_mtl},
    {".png", "an image from shadelab render: the preset it was rendered from", import_image},
    {".exr", "an image from shadelab render: the preset it was rendered from", import_image},
    {".gltf", "glTF 2.0: one material (--material) as the preset file -o PRESET.json", import_gltf},
    {".glb", "binary glTF 2.0: as .gltf", import_gltf},
};

int run_import(const ImportRequest& request) {
    const PresetLibrary library = PresetLibrary::from_environment();
    const ResolvedInput input = resolve_input(request.input, library);
    detail(request.verbosity, "import", input.how);
    if (!input.found) {
        std::cerr << "shadelab import: " << not_found_message(request.input, library) << "\n";
        return kExitBadInput;
    }
    if (input.library) {
        std::cerr << "shadelab import: " << request.input << ": is the library preset " << input.path
                  << ", already a preset (shadelab preset show " << request.input << " prints it)\n";
        return kExitBadInput;
    }
    const std::string ext = lower_extension(request.input);
    for (const Importer& importer : kImporters)
        if (importer.extension == ext) return importer.run(request);
    std::string known;
    for (const Importer& importer : kImporters) known += (known.empty() ? "" : ", ") + std::string(importer.extension);
    std::cerr << "shadelab import: " << request.input << ": cannot import "
              << (ext.empty() ? "a file without an extension" : "\"" + ext + "\" files") << " (known: " << known << ")\n";
    return kExitBadInput;
}

}  // namespace

void add_import_command(CLI::App& app, int& exit_code) {
    auto request = std::make_shared<ImportRequest>();
    CLI::App* import = app.add_subcommand("import", "Make presets from another format (chosen by the file's extension)");
    std::string formats = "\nFormats:\n";
    for (const Importer& importer : kImporters)
        formats += "  " + std::string(importer.extension) + "  " + std::string(importer.description) + "\n";
    import->footer(formats +
                   "\nExamples:\n"
                   "  shadelab import materials.mtl              # into the user library\n"
                   "  shadelab import materials.mtl -o presets/  # into a folder\n"
                   "  shadelab import thumbs/gold.png -o gold.json  # the preset an image was rendered from\n"
                   "  shadelab import render.exr                 # ... printed on standard output\n"
                   "  shadelab import gold.glb -o gold.json       # a glTF material as a preset file\n"
                   "  shadelab import scene.gltf --material 2 -o chair.json\n");
    import->add_option("INPUT", request->input, "The file to import")->required();
    import->add_option("-o,--output", request->output_dir,
                       "The folder to write presets into (default: the user library, $XDG_DATA_HOME/shadelab/presets)");
    import->add_option("--material", request->material,
                       "glTF: which material, by name or index (listed when the file has several)");
    import->add_flag("-f,--force", request->force, "Replace presets that exist (the old ones are kept as .bak)");
    add_verbosity_flags(*import, request->verbosity);
    import->callback([request, import, &exit_code] {
        inherit_verbosity(*import, request->verbosity);
        exit_code = run_import(*request);
    });
}

}  // namespace shadelab::cli
