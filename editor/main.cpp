// shadelab: the material editor, and the same renderer on the command line.
#include "editor/commands/commands.h"

#include <iostream>

int main(int argc, char** argv) {
    using namespace shadelab::cli;
    CLI::App app{"Shadelab " SHADELAB_VERSION ": a Phong / Blinn-Phong material editor with a CPU renderer", "shadelab"};
    app.set_version_flag("--version", std::string("shadelab ") + SHADELAB_VERSION);
    app.require_subcommand(0, 1);
    int exit_code = kExitOk;
    add_render_command(app, exit_code);
    add_preset_command(app, exit_code);
    add_import_command(app, exit_code);
    add_export_command(app, exit_code);
    add_export_mtl_command(app, exit_code);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int printed = app.exit(e);  // prints help, the version, or the error and the usage hint
        return printed == 0 ? kExitOk : kExitBadInput;
    }
    if (app.get_subcommands().empty()) {
        std::cout << app.help();
        return kExitOk;
    }
    return exit_code;
}
