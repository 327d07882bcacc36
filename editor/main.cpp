// shadelab: the material editor, and the same renderer on the command line.
// With a subcommand it runs headless; with none it opens the editor.
#include "editor/cli/commands.h"
#include "editor/cli/install_options.h"

#ifdef SHADELAB_HAS_GUI
#include "editor/app.h"
#endif

#include <iostream>

int main(int argc, char** argv) {
    using namespace shadelab::cli;
    CLI::App app{"Shadelab " SHADELAB_VERSION ": a Phong / Blinn-Phong material editor with a CPU renderer.\n"
                 "Without a subcommand, opens the editor.",
                 "shadelab"};
    app.set_version_flag("--version", std::string("shadelab ") + SHADELAB_VERSION);
    app.require_subcommand(0, 1);
    int exit_code = kExitOk;
    add_render_command(app, exit_code);
    add_preset_command(app, exit_code);
    add_import_command(app, exit_code);
    add_export_command(app, exit_code);
    add_export_mtl_command(app, exit_code);
    add_install_options(app);
#ifdef SHADELAB_HAS_GUI
    shadelab::editor::AppOptions editor;
    std::string size;
    app.add_option("--preset", editor.preset, "Editor: open this preset")->check(CLI::ExistingFile);
    app.add_option("--screenshot", editor.screenshot, "Editor: save the window to this PNG once the preview is rendered, then exit");
    app.add_option("--frames", editor.frames, "Editor: with --screenshot, draw at least N frames first")->check(CLI::Range(1, 100000));
    app.add_option("--size", size, "Editor: the window size, WIDTHxHEIGHT");
    app.add_option("--frame-log", editor.frame_log, "Editor: write a line per drawn frame to FILE (the render serial submitted and shown)");
    // Test hooks (with --screenshot): the preview texture's pixels, the widgets' rectangles.
    app.add_option("--dump-preview", editor.dump_preview)->group("");
    app.add_option("--dump-layout", editor.dump_layout)->group("");
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int printed = app.exit(e);  // prints help, the version, or the error and the usage hint
        return printed == 0 ? kExitOk : kExitBadInput;
    }
    if (!app.get_subcommands().empty()) return exit_code;
#ifdef SHADELAB_HAS_GUI
    if (!size.empty() && std::sscanf(size.c_str(), "%dx%d", &editor.window_width, &editor.window_height) != 2) {
        std::cerr << "shadelab: --size: expected WIDTHxHEIGHT, got \"" << size << "\"\n";
        return kExitBadInput;
    }
    return shadelab::editor::run_editor(editor);
#else
    std::cout << app.help();
    return kExitOk;
#endif
}
