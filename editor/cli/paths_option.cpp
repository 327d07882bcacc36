// shadelab --paths: the search order of docs/install.md, with what exists.
#include "editor/cli/install_options.h"

#include "core/library/preset_library.h"

#include <cstdlib>
#include <iomanip>
#include <ostream>
#include <system_error>

namespace shadelab::cli {

namespace fs = std::filesystem;

namespace {

const char* state(const fs::path& path) {
    std::error_code ec;
    return fs::is_directory(path, ec) ? "exists" : "missing";
}

}  // namespace

void print_paths(std::ostream& out) {
    const fs::path exe = current_executable();
    const char* env = std::getenv("SHADELAB_PRESETS_DIR");
    const std::vector<ShippedPresetsCandidate> search = shipped_presets_search(env, exe);
    const fs::path chosen = choose_shipped_presets_dir(search);
    const auto row = [&out](const std::string& label, const std::string& value, const std::string& note) {
        out << "  " << std::left << std::setw(22) << label << value << (note.empty() ? "" : "  (" + note + ")") << "\n";
    };
    out << "executable: " << (exe.empty() ? std::string("unknown") : exe.string()) << "\n"
        << "shipped presets, searched in this order (the first that exists is used):\n";
    if (!env || !*env) row("SHADELAB_PRESETS_DIR", "unset", "");
    bool used = false;
    for (const ShippedPresetsCandidate& c : search) {
        std::string note = c.exists ? "exists" : "missing";
        if (!used && c.path == chosen) {
            note += ", used";
            used = true;
        }
        row(c.origin, c.path.string(), note);
    }
    out << "user presets (shadow shipped ones of the same name):\n";
    try {
        const fs::path user = default_user_library_dir();
        row("user library", user.string(), state(user));
    } catch (const LibraryError& e) {
        row("user library", "none", e.what());
    }
    out << "editor settings and autosave:\n";
    const fs::path settings = settings_dir();
    row("settings", settings.string(), state(settings));
}

}  // namespace shadelab::cli
