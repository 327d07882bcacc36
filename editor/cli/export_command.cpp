// shadelab export INPUT -o OUT.gltf|OUT.glb (INPUT: a preset file or a library name): the preset's material as a
// glTF 2.0 asset on a preview mesh (docs/gltf.md).
#include "editor/cli/commands.h"

#include "core/formats/atomic_file.h"
#include "core/formats/file_kind.h"
#include "core/model/enum_names.h"
#include "core/formats/gltf_io.h"
#include "core/formats/mesh_source.h"
#include "core/formats/preset_io.h"
#include "core/library/preset_library.h"
#include "editor/cli/conventions.h"

#include <iostream>
#include <memory>

namespace shadelab::cli {

namespace {

struct ExportOptions {
    std::string preset;
    std::string output;
    std::string mesh;  // a shape name or a .gltf/.glb file; empty: the preset's own mesh
    bool no_mesh = false;
    bool lights = false;
    double metallic = 0.0;
    std::string light_units = "spec";
    Verbosity verbosity;
};

int run_export(ExportOptions options) {
    const PresetLibrary library = PresetLibrary::from_environment();
    const ResolvedInput input = resolve_input(options.preset, library);
    detail(options.verbosity, "export", input.how);
    if (!input.found) {
        std::cerr << "shadelab export: " << not_found_message(options.preset, library) << "\n";
        return kExitBadInput;
    }
    options.preset = input.path;
    const std::string ext = lower_extension(options.output);
    if (ext != ".gltf" && ext != ".glb") {
        std::cerr << "shadelab export: " << options.output << ": the output must end in .gltf or .glb\n";
        return kExitBadInput;
    }
    Preset preset;
    std::vector<std::string> warnings;
    try {
        preset = load_preset(options.preset, &warnings);
    } catch (const PresetError& e) {
        std::cerr << "shadelab export: " << e.what() << "\n";
        return kExitBadInput;
    }

    GltfExportOptions gltf;
    gltf.binary = ext == ".glb";
    gltf.lights = options.lights;
    gltf.metallic = options.metallic;
    gltf.light_units = *parse_light_units(options.light_units);  // CLI11 checked the name
    if (!options.no_mesh) {
        MeshSpec spec = preset.scene.value_or(Scene{}).mesh;
        std::filesystem::path base = std::filesystem::path(options.preset).parent_path();
        if (!options.mesh.empty()) {
            if (auto shape = parse_enum<MeshShape>(options.mesh); shape && *shape != MeshShape::file) {
                spec.shape = *shape;
            } else {
                spec.shape = MeshShape::file;  // a file named on the command line is relative to here
                spec.path = options.mesh;
                base.clear();
            }
        }
        try {
            gltf.mesh = build_mesh(spec, base, &warnings);
        } catch (const GltfError& e) {
            std::cerr << "shadelab export: " << e.what() << "\n";
            return kExitBadInput;
        }
    }

    try {
        const std::vector<std::string> more = write_gltf(options.output, preset, gltf);
        warnings.insert(warnings.end(), more.begin(), more.end());
    } catch (const AtomicFileError& e) {
        std::cerr << "shadelab export: " << e.what() << "\n";
        return kExitFailure;
    }
    for (const std::string& w : warnings) status(options.verbosity, "export", "warning: " + w);
    std::string line = "wrote " + options.output + ": material \"" + (preset.name.empty() ? "Shadelab material" : preset.name) + "\"";
    if (gltf.mesh) line += " on " + std::to_string(gltf.mesh->triangle_count()) + " triangles";
    if (gltf.lights) line += ", with the lights and the camera";
    status(options.verbosity, "export", line);
    return kExitOk;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<ExportOptions>();
    CLI::App* command = app.add_subcommand("export", "Export a preset's material as glTF 2.0 (.gltf or .glb)");
    command->footer(
        "\nThe material maps onto glTF's metallic-roughness model with KHR_materials_specular;\n"
        "the exact preset is kept in the material's extras (docs/gltf.md).\n"
        "\nExamples:\n"
        "  shadelab export gold -o gold.glb              # a library preset\n"
        "  shadelab export gold -o gold.gltf --mesh torus --lights\n"
        "  shadelab export gold -o gold.glb --mesh chair.glb\n"
        "  shadelab export gold -o gold-material.gltf --no-mesh\n");
    command->add_option("INPUT", options->preset, "A preset file (JSON), or a library name")->required();
    command->add_option("-o,--output", options->output, "The asset to write: OUT.gltf (JSON, buffer embedded) or OUT.glb")
        ->required();
    CLI::Option* mesh = command->add_option(
        "--mesh", options->mesh, "The preview mesh: sphere|cube|torus|plane or a .gltf/.glb file (default: the preset's)");
    command->add_flag("--no-mesh", options->no_mesh, "Write the material only, on no mesh")->excludes(mesh);
    command->add_flag("--lights", options->lights,
                      "Also write the scene's lights (KHR_lights_punctual) and its camera");
    command->add_option("--metallic", options->metallic, "metallicFactor, 0 to 1 (default 0: kd and ks are kept exactly)")
        ->check(CLI::Range(0.0, 1.0));
    command->add_option("--light-units", options->light_units,
                        "How the lights' intensities are written: spec (candela and lux, the glTF specification's "
                        "683 lm/W: Blender) or unitless (viewers that read the number as it is: three.js, the Khronos "
                        "Sample Viewer); default spec")
        ->check(CLI::IsMember({"spec", "unitless"}));
    add_verbosity_flags(*command, options->verbosity);
    command->callback([options, command, &exit_code] {
        inherit_verbosity(*command, options->verbosity);
        exit_code = run_export(*options);
    });
}

}  // namespace shadelab::cli
