// shadelab export-mtl PRESET -o OUT.mtl: a preset's material as Wavefront MTL.
#include "editor/cli/commands.h"

#include "core/formats/atomic_file.h"
#include "core/formats/mtl_io.h"
#include "core/formats/preset_io.h"
#include "core/library/preset_library.h"

#include <iostream>
#include <memory>

namespace shadelab::cli {

namespace {

struct ExportMtlOptions {
    std::string preset, output;
};

int run_export_mtl(const ExportMtlOptions& o) {
    const char* prefix = "shadelab export-mtl: ";
    Preset preset;
    std::vector<std::string> warnings;
    const bool is_file = o.preset.find('/') != std::string::npos || std::filesystem::path(o.preset).extension() == ".json";
    try {
        preset = is_file ? load_preset(o.preset, &warnings) : PresetLibrary::from_environment().load(o.preset, &warnings);
    } catch (const PresetError& e) {
        std::cerr << prefix << e.what() << "\n";
        return kExitBadInput;
    } catch (const LibraryError& e) {
        std::cerr << prefix << e.what() << "\n";
        return kExitBadInput;
    }
    for (const std::string& w : warnings) std::cerr << prefix << "warning: " << w << "\n";
    if (!preset.material) {
        std::cerr << prefix << o.preset << ": has no material to export (it is a scene-only preset)\n";
        return kExitBadInput;
    }
    const std::string name = !preset.name.empty() ? preset.name : std::filesystem::path(o.preset).stem().string();
    std::string comment = "From the Shadelab preset " + (is_file ? o.preset : "\"" + o.preset + "\"");
    if (!preset.description.empty()) comment += "\n" + preset.description;
    const std::string text = format_mtl(name, *preset.material, comment);
    if (o.output == "-") {
        std::cout << text;
        return kExitOk;
    }
    try {
        write_file_atomically(o.output, text);
    } catch (const AtomicFileError& e) {
        std::cerr << prefix << e.what() << "\n";
        return kExitFailure;
    }
    std::cout << "wrote " << o.output << " (newmtl " << name << ")\n";
    return kExitOk;
}

}  // namespace

void add_export_mtl_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<ExportMtlOptions>();
    CLI::App* cmd = app.add_subcommand("export-mtl", "Write a preset's material as a Wavefront .mtl file");
    cmd->footer(
        "\nKa, Kd, Ks are ka, kd, ks; Ns is the shininess n; illum 2 (illum 1 when ks = 0).\n"
        "Examples:\n"
        "  shadelab export-mtl presets/materials/gold.json -o gold.mtl\n"
        "  shadelab export-mtl jade -o -        # a library preset, to standard output\n");
    cmd->add_option("preset", o->preset, "A preset file, or a library name")->required();
    cmd->add_option("-o,--output", o->output, "The .mtl file to write (- for standard output)")->required();
    cmd->callback([o, &exit_code] { exit_code = run_export_mtl(*o); });
}

}  // namespace shadelab::cli
