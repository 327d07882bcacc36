// shadelab import FILE.mtl: one material preset per newmtl, named as in the file.
#include "editor/cli/commands.h"
#include "editor/cli/importers.h"

#include "core/formats/mtl_io.h"
#include "core/formats/preset_import.h"
#include "core/library/preset_library.h"

#include <iostream>
#include <set>

namespace shadelab::cli {

int import_mtl(const ImportRequest& request) {
    const char* prefix = "shadelab import: ";
    std::vector<std::string> warnings;
    std::vector<Preset> presets;
    try {
        presets = import_presets(request.input, &warnings);  // as Python's import_file reads it
    } catch (const MtlError& e) {
        std::cerr << prefix << e.what() << "\n";
        return kExitBadInput;
    }
    for (const std::string& w : warnings) status(request.verbosity, "import", "warning: " + w);

    // A folder given with -o is a library of its own: the same naming, refusal and backups.
    try {
        const PresetLibrary library = request.output_dir.empty()
                                          ? PresetLibrary::from_environment()
                                          : PresetLibrary(default_shipped_presets_dir(), request.output_dir);
        int code = kExitOk;
        std::set<std::string> used;
        for (const Preset& preset : presets) {
            // The file name comes from the newmtl name, made safe; the preset keeps the name as written.
            const std::string safe = sanitise_preset_name(preset.name);
            std::string name = safe;
            for (int n = 2; used.count(name); ++n) name = safe + "-" + std::to_string(n);
            used.insert(name);
            if (name != preset.name)
                status(request.verbosity, "import", "note: \"" + preset.name + "\" is saved as the file name \"" + name + ".json\"");
            const std::filesystem::path path = library.user_path(name);
            if (std::filesystem::exists(path) && !request.force) {
                std::cerr << prefix << path.string() << ": exists; not replaced (use --force, which keeps a .bak)\n";
                code = kExitBadInput;
                continue;
            }
            library.save(name, preset);
            status(request.verbosity, "import", "imported \"" + preset.name + "\" -> " + path.string());
        }
        return code;
    } catch (const LibraryError& e) {
        std::cerr << prefix << e.what() << "\n";
        return kExitFailure;
    }
}

}  // namespace shadelab::cli
