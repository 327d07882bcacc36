// The preset library: the presets Shadelab ships (read-only) and the user's own.
//
// A preset's library name is its file name without ".json". Shipped presets
// live in <shipped>/<category>/<name>.json (category: materials, rigs,
// artifacts); user presets in <user>/<name>.json, where <user> is
// $XDG_DATA_HOME/shadelab/presets (default ~/.local/share/shadelab/presets).
// A user preset shadows a shipped preset of the same name. Every write is
// atomic and keeps the previous version as "<name>.json.bak" (docs/presets.md).
#pragma once

#include "core/formats/preset_io.h"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

inline constexpr std::size_t kMaxPresetNameBytes = 200;

// Why `name` cannot be a library name, or nullopt when it can. A name is a
// file name of its own: not empty, at most 200 bytes of valid UTF-8, no "/",
// "\", control characters or NUL, not starting with "." (which also rules out
// "." and ".."), and not ending in ".json", ".bak" or spaces.
std::optional<std::string> preset_name_problem(std::string_view name);

// A library name made from any text (an MTL newmtl name, a file name): path
// separators, control characters and other problems are replaced by "-",
// leading dots and spaces dropped, the result cut to 200 bytes on a character
// boundary; "untitled" if nothing is left. preset_name_problem() of the result
// is always nullopt.
std::string sanitise_preset_name(std::string_view text);

enum class PresetOrigin { shipped, user };

struct LibraryEntry {
    std::string name;         // the library name (file name without .json)
    std::string category;     // "materials", "rigs", "artifacts" (shipped) or "user"
    PresetOrigin origin = PresetOrigin::user;
    std::filesystem::path path;
    bool shadows_shipped = false;  // a user preset hiding a shipped one of the same name
    // From the file itself (empty when it does not load):
    std::string title;        // the preset's "name" field
    std::string description;
    bool has_material = false;
    bool has_scene = false;
    std::string problem;      // why the file does not load, empty when it does
};

// A library operation that cannot be done. what() says what and why.
class LibraryError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// $XDG_DATA_HOME/shadelab/presets, or ~/.local/share/shadelab/presets when
// XDG_DATA_HOME is unset, empty or relative (as the XDG spec says). Arguments
// are the variables' values (nullptr when unset), so that tests need no environment.
std::filesystem::path user_library_dir(const char* xdg_data_home, const char* home);
// The same, from this process's environment.
std::filesystem::path default_user_library_dir();

// The editor's settings and autosave folder: $XDG_CONFIG_HOME/shadelab, else
// ~/.config/shadelab, else a folder in the temporary directory. Only names it:
// the editor creates it, `--paths` only looks.
std::filesystem::path settings_dir();

// One place the shipped presets are looked for (docs/install.md).
struct ShippedPresetsCandidate {
    std::string origin;  // "SHADELAB_PRESETS_DIR", "installed" or "source tree"
    std::filesystem::path path;
    bool exists = false;
};

// Where the shipped presets are looked for, in order. `presets_dir_env` is
// $SHADELAB_PRESETS_DIR (nullptr when unset): set and not empty, it is the only
// place, an explicit choice that wins even when it does not exist. Otherwise
// <exe dir>/../share/shadelab/presets (an installed, possibly moved, binary),
// then the source tree's presets/, offered only to a binary inside the build
// tree it was built in. `exe` is this program's file, empty when unknown.
std::vector<ShippedPresetsCandidate> shipped_presets_search(const char* presets_dir_env,
                                                            const std::filesystem::path& exe);
// The folder that search settles on: the first candidate that exists, or the
// first one when none does (so that messages name where they looked).
std::filesystem::path choose_shipped_presets_dir(const std::vector<ShippedPresetsCandidate>& search);
// This process's executable (/proc/self/exe), empty when it cannot be read.
std::filesystem::path current_executable();
// The shipped presets of this process: choose_shipped_presets_dir() over the
// search from its environment and executable.
std::filesystem::path default_shipped_presets_dir();

class PresetLibrary {
public:
    PresetLibrary(std::filesystem::path shipped_dir, std::filesystem::path user_dir);
    // The shipped folder and the user folder of this process (the defaults above).
    static PresetLibrary from_environment();

    const std::filesystem::path& shipped_dir() const { return shipped_; }
    const std::filesystem::path& user_dir() const { return user_; }

    // Every preset, user presets first, then shipped ones by category; each
    // group sorted by name. A shipped preset shadowed by a user one is left out.
    std::vector<LibraryEntry> list() const;
    // The entry `name` resolves to (the user's if there is one), or nullopt.
    std::optional<LibraryEntry> find(std::string_view name) const;

    // The file `name` is read from (user first, then shipped). Throws
    // LibraryError if there is no such preset.
    std::filesystem::path resolve(std::string_view name) const;
    // Loads `name` from resolve(name). Throws LibraryError if there is no such
    // preset, PresetError if its file is malformed.
    Preset load(std::string_view name, std::vector<std::string>* warnings = nullptr) const;

    // Writes `preset` as the user preset `name`, replacing one that exists
    // (keeping it as a backup). Saving under a shipped name makes a user copy
    // that shadows it; the shipped file is never written. Returns the path.
    std::filesystem::path save(std::string_view name, const Preset& preset) const;
    // Like save(), but refuses to replace an existing user preset.
    std::filesystem::path save_as(std::string_view name, const Preset& preset) const;
    // Renames a user preset (its "name" field follows). Refuses shipped presets
    // and a new name that a user preset already has.
    std::filesystem::path rename(std::string_view from, std::string_view to) const;
    // Copies any preset (user or shipped) to a new user preset named `to`.
    std::filesystem::path duplicate(std::string_view from, std::string_view to) const;
    // Deletes a user preset; its file is kept as "<name>.json.bak". A shipped
    // preset it shadowed becomes visible again. Shipped presets are refused.
    void remove(std::string_view name) const;

    // Where the user preset `name` lives (whether or not it exists). Throws
    // LibraryError for a name preset_name_problem() refuses.
    std::filesystem::path user_path(std::string_view name) const;

private:
    std::optional<std::filesystem::path> shipped_path(std::string_view name) const;
    std::filesystem::path write(std::string_view name, Preset preset, bool replace) const;

    std::filesystem::path shipped_, user_;
};

}  // namespace shadelab
