#include "editor/cli/conventions.h"

#include "core/library/preset_library.h"
#include "editor/cli/parse_errors.h"

#include <filesystem>
#include <iostream>

namespace shadelab::cli {

void add_verbosity_flags(CLI::App& command, bool& quiet, bool& verbose) {
    CLI::Option* q = command.add_flag("-q,--quiet", quiet, "No status lines, progress or warnings (errors are still printed)");
    CLI::Option* v = command.add_flag("-v,--verbose", verbose, "Also say which file each input was read from");
    q->excludes(v);
}

void inherit_verbosity(const CLI::App& command, bool& quiet, bool& verbose) {
    const auto given = [](const CLI::App& app, const char* name) {
        const CLI::Option* option = app.get_option_no_throw(name);
        return option && option->count() > 0;
    };
    for (const CLI::App* app = command.get_parent(); app; app = app->get_parent()) {
        quiet = quiet || given(*app, "--quiet");
        verbose = verbose || given(*app, "--verbose");
    }
    if (quiet && verbose) throw CLI::ExcludesError("--quiet", "--verbose");
}

namespace {

void line(std::string_view command, std::string_view text) {
    std::cerr << "shadelab" << (command.empty() ? "" : " ") << command << ": " << text << "\n";
}

}  // namespace

void status(const Verbosity& v, std::string_view command, std::string_view text) {
    if (!v.quiet) line(command, text);
}

void detail(const Verbosity& v, std::string_view command, std::string_view text) {
    if (v.verbose) line(command, text);
}

ResolvedInput resolve_input(const std::string& input, const PresetLibrary& library) {
    ResolvedInput resolved;
    resolved.path = input;
    std::error_code ec;
    if (input == "-") {
        resolved.how = "-: standard input";
    } else if (std::filesystem::exists(input, ec)) {
        const bool shadows = library.find(input).has_value();
        resolved.how = input + ": the file " + input +
                       (shadows ? " (a file wins over the library preset of the same name)" : "");
    } else if (auto entry = library.find(input)) {
        resolved.path = entry->path.string();
        resolved.library = true;
        resolved.how = input + ": the " + (entry->origin == PresetOrigin::user ? "user" : "shipped") +
                       " library preset " + resolved.path;
    } else {
        resolved.how = input + ": neither a file nor a library preset";
        resolved.found = false;
    }
    return resolved;
}

std::string nearest_library_name(const std::string& input, const PresetLibrary& library) {
    std::vector<std::string> names;
    try {
        for (const LibraryEntry& entry : library.list()) names.push_back(entry.name);
    } catch (const std::exception&) {
        return "";  // an unreadable library offers no guess; the message still says what is missing
    }
    return nearest(input, names);
}

std::string not_found_message(const std::string& input, const PresetLibrary& library) {
    const std::string guess = nearest_library_name(input, library);
    return input + ": no such file, and no library preset by that name" +
           (guess.empty() ? std::string() : "; did you mean '" + guess + "'?") + " (shadelab preset list shows the presets)";
}

}  // namespace shadelab::cli
