// shadelab preset list | show | validate | save | rename | duplicate | delete | format:
// the preset library and preset files, from the command line (docs/presets.md).
#include "editor/cli/commands.h"

#include "core/formats/atomic_file.h"
#include "core/formats/preset_io.h"
#include "core/library/preset_library.h"
#include "editor/cli/conventions.h"

#include <algorithm>
#include <iostream>
#include <memory>

namespace shadelab::cli {

namespace {

namespace fs = std::filesystem;

struct PresetOptions {
    std::string name, new_name, file;
    std::vector<std::string> files;
    bool force = false;
    Verbosity verbosity;
};

const char* kPrefix = "shadelab preset: ";

void print_warnings(const Verbosity& v, const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) status(v, "preset", "warning: " + w);
}

// A file, or the library preset a name names (an existing file wins).
std::string input_file(const PresetOptions& o, const std::string& input) {
    const PresetLibrary library = PresetLibrary::from_environment();
    const ResolvedInput resolved = resolve_input(input, library);
    detail(o.verbosity, "preset", resolved.how);
    if (!resolved.found) throw LibraryError(not_found_message(input, library));
    return resolved.path;
}

// Runs `body`, turning the library's and the loader's errors into messages and exit codes.
template <class F>
int guarded(F&& body) {
    try {
        return body();
    } catch (const PresetError& e) {
        std::cerr << kPrefix << e.what() << "\n";
        return kExitBadInput;
    } catch (const LibraryError& e) {
        std::cerr << kPrefix << e.what() << "\n";
        return kExitBadInput;
    } catch (const AtomicFileError& e) {
        std::cerr << kPrefix << e.what() << "\n";
        return kExitFailure;
    } catch (const fs::filesystem_error& e) {
        std::cerr << kPrefix << e.what() << "\n";
        return kExitFailure;
    }
}

std::string contents(const LibraryEntry& e) {
    if (!e.problem.empty()) return "unreadable";
    if (e.has_material && e.has_scene) return "material+scene";
    return e.has_material ? "material" : e.has_scene ? "scene" : "empty";
}

int run_list(const PresetOptions& o) {
    const PresetLibrary library = PresetLibrary::from_environment();
    const std::vector<LibraryEntry> entries = library.list();
    std::size_t width = 4;
    for (const LibraryEntry& e : entries) width = std::max(width, e.name.size());
    std::cout << "user library: " << library.user_dir().string() << "\n"
              << "shipped presets: " << library.shipped_dir().string() << "\n\n";
    const auto pad = [](const std::string& s, std::size_t w) { return s + std::string(w > s.size() ? w - s.size() : 0, ' '); };
    std::cout << pad("NAME", width) << "  " << pad("CATEGORY", 9) << "  " << pad("CONTENTS", 14) << "  TITLE\n";
    int problems = 0;
    for (const LibraryEntry& e : entries) {
        std::cout << pad(e.name, width) << "  " << pad(e.category, 9) << "  " << pad(contents(e), 14) << "  " << e.title
                  << (e.shadows_shipped ? "  (shadows the shipped preset)" : "") << "\n";
        if (!e.problem.empty()) {
            status(o.verbosity, "preset", "warning: " + e.problem);
            ++problems;
        }
    }
    std::cout << "\n" << entries.size() << " presets\n";
    return kExitOk;
}

int run_show(const PresetOptions& o) {
    return guarded([&] {
        std::vector<std::string> warnings;
        const Preset preset = load_preset(input_file(o, o.name), &warnings);
        print_warnings(o.verbosity, warnings);
        std::cout << format_preset(preset);
        return kExitOk;
    });
}

int run_validate(const PresetOptions& o) {
    int bad = 0;
    const PresetLibrary library = PresetLibrary::from_environment();
    for (const std::string& input : o.files) {
        const ResolvedInput resolved = resolve_input(input, library);
        detail(o.verbosity, "preset", resolved.how);
        if (!resolved.found) {
            std::cerr << kPrefix << not_found_message(input, library) << "\n";
            ++bad;
            continue;
        }
        const std::string& file = resolved.path;
        std::vector<std::string> warnings;
        std::vector<PresetError> problems;
        try {
            problems = preset_problems(read_preset_text(file), file, &warnings);
        } catch (const PresetError& e) {  // missing or unreadable
            problems.push_back(e);
        }
        print_warnings(o.verbosity, warnings);
        // A line per problem: "shadelab preset: <file>: <field path>: <reason>".
        for (const PresetError& e : problems) std::cerr << kPrefix << e.what() << "\n";
        if (problems.empty()) std::cout << file << ": ok\n";
        else ++bad;
    }
    if (bad > 0) std::cerr << kPrefix << bad << " of " << o.files.size() << " files are not valid presets\n";
    return bad > 0 ? kExitBadInput : kExitOk;
}

int run_save(const PresetOptions& o) {
    return guarded([&] {
        std::vector<std::string> warnings;
        Preset preset = load_preset(input_file(o, o.file), &warnings);
        print_warnings(o.verbosity, warnings);
        const PresetLibrary library = PresetLibrary::from_environment();
        std::string name = o.name;
        if (name.empty()) name = sanitise_preset_name(preset.name.empty() ? fs::path(o.file).stem().string() : preset.name);
        if (!o.name.empty()) preset.name = o.name;  // an explicit name is the preset's new name
        const bool exists = fs::exists(library.user_path(name));
        if (exists && !o.force)
            throw LibraryError("a user preset named \"" + name + "\" already exists (" + library.user_path(name).string() +
                               "); use --force to replace it (the old one is kept as .bak)");
        const fs::path path = library.save(name, preset);
        status(o.verbosity, "preset",
               "saved \"" + name + "\" to " + path.string() +
                   (exists ? " (previous version kept as " + backup_path(path).string() + ")" : ""));
        return kExitOk;
    });
}

int run_rename(const PresetOptions& o) {
    return guarded([&] {
        const fs::path path = PresetLibrary::from_environment().rename(o.name, o.new_name);
        status(o.verbosity, "preset", "renamed \"" + o.name + "\" to \"" + o.new_name + "\": " + path.string());
        return kExitOk;
    });
}

int run_duplicate(const PresetOptions& o) {
    return guarded([&] {
        const fs::path path = PresetLibrary::from_environment().duplicate(o.name, o.new_name);
        status(o.verbosity, "preset", "duplicated \"" + o.name + "\" as \"" + o.new_name + "\": " + path.string());
        return kExitOk;
    });
}

int run_delete(const PresetOptions& o) {
    return guarded([&] {
        const PresetLibrary library = PresetLibrary::from_environment();
        library.remove(o.name);
        status(o.verbosity, "preset", "deleted \"" + o.name + "\" (kept as " + backup_path(library.user_path(o.name)).string() + ")");
        if (auto shipped = library.find(o.name))
            status(o.verbosity, "preset", "the shipped preset \"" + o.name + "\" is visible again");
        return kExitOk;
    });
}

int run_format(const PresetOptions& o) {
    int bad = 0;
    for (const std::string& file : o.files) {
        const int code = guarded([&] {
            std::vector<std::string> warnings;
            const Preset preset = load_preset(file, &warnings);
            print_warnings(o.verbosity, warnings);
            write_file_atomically(file, format_preset(preset));
            return kExitOk;
        });
        bad = std::max(bad, code == kExitOk ? 0 : code);
    }
    return bad;
}

}  // namespace

void add_preset_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<PresetOptions>();
    CLI::App* preset = app.add_subcommand("preset", "List, show, validate and manage presets");
    preset->require_subcommand(1);
    preset->footer(
        "\nUser presets live in $XDG_DATA_HOME/shadelab/presets (default ~/.local/share/shadelab/presets);\n"
        "a user preset shadows a shipped one of the same name. Examples:\n"
        "  shadelab preset list\n"
        "  shadelab preset show gold\n"
        "  shadelab preset validate my.json other.json\n"
        "  shadelab preset save my.json --name \"My gold\"\n");

    // Each subcommand runs with the -q/-v of `shadelab` and of `preset` added to its own.
    const auto on_run = [o, &exit_code](CLI::App* sub, int (*run)(const PresetOptions&)) {
        sub->callback([o, sub, run, &exit_code] {
            inherit_verbosity(*sub, o->verbosity);
            exit_code = run(*o);
        });
    };

    CLI::App* list = preset->add_subcommand("list", "List the shipped and the user presets");
    on_run(list, run_list);

    CLI::App* show = preset->add_subcommand("show", "Print a preset (a library name or a file) in canonical form");
    show->add_option("INPUT", o->name, "A library name (e.g. gold) or a .json file")->required();
    on_run(show, run_show);

    CLI::App* validate = preset->add_subcommand("validate", "Check preset files; exit 2 with one line per bad file");
    validate->add_option("INPUT", o->files, "Preset files or library names")->required();
    on_run(validate, run_validate);

    CLI::App* save = preset->add_subcommand("save", "Save a preset file into the user library");
    save->add_option("FILE", o->file, "The preset file (or a library name: a user copy of it)")->required();
    save->add_option("-n,--name", o->name, "The library name (default: the preset's own name)");
    save->add_flag("-f,--force", o->force, "Replace a user preset of the same name (keeping a .bak)");
    on_run(save, run_save);

    CLI::App* rename = preset->add_subcommand("rename", "Rename a user preset");
    rename->add_option("NAME", o->name, "The user preset")->required();
    rename->add_option("NEW_NAME", o->new_name, "Its new name")->required();
    on_run(rename, run_rename);

    CLI::App* duplicate = preset->add_subcommand("duplicate", "Copy a preset (user or shipped) to a new user preset");
    duplicate->add_option("NAME", o->name, "The preset to copy")->required();
    duplicate->add_option("NEW_NAME", o->new_name, "The new user preset")->required();
    on_run(duplicate, run_duplicate);

    CLI::App* remove = preset->add_subcommand("delete", "Delete a user preset (kept as <name>.json.bak)");
    remove->add_option("NAME", o->name, "The user preset")->required();
    on_run(remove, run_delete);

    CLI::App* format = preset->add_subcommand("format", "Rewrite preset files in canonical form, in place");
    format->add_option("FILE", o->files, "Preset files")->required();
    on_run(format, run_format);

    // -q/-v after any of them ("preset list -q") or before ("preset -q list").
    add_verbosity_flags(*preset, o->verbosity);
    for (CLI::App* sub : {list, show, validate, save, rename, duplicate, remove, format})
        add_verbosity_flags(*sub, o->verbosity);
}

}  // namespace shadelab::cli
