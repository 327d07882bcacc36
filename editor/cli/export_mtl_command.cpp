// shadelab export-mtl INPUT -o OUT.mtl (INPUT: a preset file or a library name): a preset's material as Wavefront MTL.
#include "editor/cli/commands.h"

#include "core/formats/atomic_file.h"
#include "core/formats/mtl_io.h"
#include "core/formats/preset_io.h"
#include "core/library/preset_library.h"
#include "editor/cli/conventions.h"

#include <iostream>
#include <memory>

namespace shadelab::cli {

namespace {

struct ExportMtlOptions {
    std::string preset, output;
    Verbosity verbosity;
};

int run_export_mtl(const ExportMtlOptions& o) {
    const char* prefix = "shadelab export-mtl: ";
    Preset preset;
    std::vector<std::string> warnings;
    const PresetLibrary library = PresetLibrary::from_environment();
    const ResolvedInput input = resolve_input(o.preset, library);
    detail(o.verbosity, "export-mtl", input.how);
    if (!input.found) {
        std::cerr << prefix << not_found_message(o.preset, library) << "\n";
        return kExitBadInput;
    }
    const bool is_file = !input.library;
    try {
        preset = load_preset(input.path, &warnings);
    } catch (const PresetError& e) {
        std::cerr << prefix << e.what() << "\n";
        return kExitBadInput;
    }
    for (const std::string& w : warnings) status(o.verbosity, "export-mtl", "warning: " + w);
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
    status(o.verbosity, "export-mtl", "wrote " + o.output + " (newmtl " + mtl_name(name) + ")");  // the name as written
    return kExitOk;
}

}  // namespace

void add_export_mtl_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<ExportMtlOptions>();
    CLI::App* cmd = app.add_subcommand("export-mtl", "Write a preset's material as a Wavefront .mtl file");
    cmd->footer(
        "\nKa, Kd, Ks are ka, kd, ks; Ns is the shininess n; illum 2 (illum 1 when ks = 0).\n"
        "Examples:\n"
        "  shadelab export-mtl gold -o gold.mtl\n"
        "  shadelab export-mtl jade -o -        # a library preset, to standard output\n");
    cmd->add_option("INPUT", o->preset, "A preset file, or a library name")->required();
    cmd->add_option("-o,--output", o->output, "The .mtl file to write (- for standard output)")->required();
    add_verbosity_flags(*cmd, o->verbosity);
    cmd->callback([o, cmd, &exit_code] {
        inherit_verbosity(*cmd, o->verbosity);
        exit_code = run_export_mtl(*o);
    });
}

}  // namespace shadelab::cli
