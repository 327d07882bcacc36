// What every subcommand does the same way (docs/cli.md, "Conventions"):
// -q/-v, status lines on standard error, and inputs that are files or
// library names.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <string_view>

namespace shadelab {
class PresetLibrary;
}

namespace shadelab::cli {

struct Verbosity {
    bool quiet = false;    // -q: no status lines, progress or warnings; errors still print
    bool verbose = false;  // -v: also say which file each input was read from
};

// Adds -q/--quiet and -v/--verbose (which exclude each other) to `command`.
void add_verbosity_flags(CLI::App& command, bool& quiet, bool& verbose);
inline void add_verbosity_flags(CLI::App& command, Verbosity& v) { add_verbosity_flags(command, v.quiet, v.verbose); }

// Adds the -q/-v given before the subcommand (`shadelab -q render ...`,
// `shadelab preset -v show gold`) to the subcommand's own; each subcommand's
// callback calls it first. Throws CLI::ExcludesError when the two together ask
// for both -q and -v.
void inherit_verbosity(const CLI::App& command, bool& quiet, bool& verbose);
inline void inherit_verbosity(const CLI::App& command, Verbosity& v) { inherit_verbosity(command, v.quiet, v.verbose); }

// A status line or a warning, "shadelab COMMAND: text" on standard error, unless -q.
void status(const Verbosity& v, std::string_view command, std::string_view text);
// A line only -v prints.
void detail(const Verbosity& v, std::string_view command, std::string_view text);

// An input as the user typed it, and the file it stands for.
struct ResolvedInput {
    std::string path;      // what to open: the file, the library preset's file, or the text as typed
    bool library = false;  // true when `path` is the library preset the text names
    bool found = true;     // false when the text is neither an existing file nor a library preset
    std::string how;       // for -v: "gold: the library preset /.../gold.json"
};

// An existing file (or folder, or "-") wins; otherwise a library name of an
// existing preset gives that preset's file; otherwise the text is kept, so
// that opening it reports the missing file.
ResolvedInput resolve_input(const std::string& input, const PresetLibrary& library);

// The error for an input that is neither a file nor a library preset, the
// same in every subcommand: "gold2: no such file, and no library preset by
// that name; did you mean 'gold'? (shadelab preset list shows the presets)",
// the guess being the library name nearest to the text, if one is near.
std::string not_found_message(const std::string& input, const PresetLibrary& library);
// The library name nearest to `input` (editor/cli/parse_errors.h, nearest), or empty.
std::string nearest_library_name(const std::string& input, const PresetLibrary& library);

}  // namespace shadelab::cli
