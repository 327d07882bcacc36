// shadelab: the material editor, and the same renderer on the command line.
// With a subcommand it runs headless; with none (or with a FILE) it opens the editor.
#include "editor/cli/commands.h"
#include "editor/cli/conventions.h"
#include "editor/cli/install_options.h"
#include "editor/cli/parse_errors.h"

#ifdef SHADELAB_HAS_GUI
#include "core/library/preset_library.h"
#include "core/render/term_view.h"
#include "editor/app.h"
#include "editor/cli/editor_input.h"
#endif

#include <iostream>

int main(int argc, char** argv) {
    using namespace shadelab::cli;
    CLI::App app{"Shadelab " SHADELAB_VERSION ": a Phong / Blinn-Phong material editor with a CPU renderer.\n"
                 "Without a subcommand, opens the editor (on FILE, if given: a preset file, a library name,\n"
                 "or a glTF asset, whose materials it imports).",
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
    // -q/-v before any subcommand reach it (inherit_verbosity), and the editor.
    Verbosity verbosity;
    add_verbosity_flags(app, verbosity);
#ifdef SHADELAB_HAS_GUI
    shadelab::editor::AppOptions editor;
    std::string size, file;
    bool dry_run = false;
    app.add_option("FILE", file, "Editor: open this preset (a file or a library name), or the materials of a glTF asset");
    CLI::Option* preset =
        app.add_option("--preset", editor.preset, "Editor: open this preset file (or glTF asset)")->check(CLI::ExistingFile);
    app.add_option("--screenshot", editor.screenshot, "Editor: save the window to this PNG once the preview is rendered, then exit");
    app.add_option("--frames", editor.frames, "Editor: with --screenshot, draw at least N frames first")->check(CLI::Range(1, 100000));
    app.add_option("--size", size, "Editor: the window size, WIDTHxHEIGHT");
    app.add_option("--frame-log", editor.frame_log, "Editor: write a line per drawn frame to FILE (the render serial submitted and shown)");
    app.add_option("--view", editor.view,
                   "Editor: what the preview shows: combined (the default), ambient, diffuse, specular, emission, light<i>, "
                   "n_dot_l<i>, spec_cos<i>, f_att<i>, spot<i>, normal or overflow (i: a 0-based light index)");
    app.add_flag("--histogram", editor.histogram, "Editor: show the histogram of the preview's R, G, B under it");
    // Test hooks (with --screenshot): the preview texture's pixels, the widgets' rectangles.
    app.add_option("--dump-preview", editor.dump_preview)->group("");
    app.add_option("--dump-layout", editor.dump_layout)->group("");
    // Test hook: print what the editor would open, and exit without a window.
    app.add_flag("--dry-run-editor", dry_run)->group("");
#endif
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return report_parse_error(app, e, args);
    }
    if (!app.get_subcommands().empty()) return exit_code;
#ifdef SHADELAB_HAS_GUI
    if (!size.empty() && std::sscanf(size.c_str(), "%dx%d", &editor.window_width, &editor.window_height) != 2) {
        std::cerr << "shadelab: --size: expected WIDTHxHEIGHT, got \"" << size << "\"\n";
        return kExitBadInput;
    }
    if (!shadelab::parse_view(editor.view)) {
        std::cerr << "shadelab: --view: unknown view \"" << editor.view
                  << "\" (combined, ambient, diffuse, specular, emission, light0, n_dot_l0, spec_cos0, f_att0, spot0, normal, "
                     "overflow)\n";
        return kExitBadInput;
    }
    if (!file.empty()) {
        if (preset->count() > 0) {
            std::cerr << "shadelab: give the preset as FILE or as --preset, not both\n";
            return kExitBadInput;
        }
        std::vector<std::string> subcommands;
        for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
            subcommands.push_back(sub->get_name());
        const EditorInput input = editor_input(file, shadelab::PresetLibrary::from_environment(), subcommands);
        if (!input.error.empty()) {
            std::cerr << "shadelab: " << input.error << "\n";
            return kExitBadInput;
        }
        detail(verbosity, "", input.how);
        editor.preset = input.preset;
    }
    if (dry_run) {
        std::cout << "preset: " << editor.preset.string() << "\n";
        return kExitOk;
    }
    return shadelab::editor::run_editor(editor);
#else
    std::cout << app.help();
    return kExitOk;
#endif
}
