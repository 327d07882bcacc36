#include "editor/cli/editor_input.h"

#include "core/formats/file_kind.h"
#include "editor/cli/conventions.h"
#include "editor/cli/parse_errors.h"

#include <filesystem>

namespace shadelab::cli {

EditorInput editor_input(const std::string& input, const PresetLibrary& library,
                         const std::vector<std::string>& subcommands) {
    EditorInput result;
    const ResolvedInput resolved = resolve_input(input, library);
    result.how = resolved.how;
    std::error_code ec;
    if (!resolved.library && !std::filesystem::is_regular_file(input, ec)) {
        if (std::filesystem::exists(input, ec)) {
            result.error = input + ": is a folder; the editor opens one preset file";
            return result;
        }
        std::string names;
        for (const std::string& name : subcommands) names += (names.empty() ? "" : ", ") + name;
        const std::string guess = nearest(input, subcommands);
        const std::string preset = guess.empty() ? nearest_library_name(input, library) : "";
        result.error = "'" + input + "' is not a subcommand, a file or a library preset; " +
                       (!guess.empty()    ? "did you mean '" + guess + "'?"
                        : !preset.empty() ? "did you mean the library preset '" + preset + "'?"
                                          : "the subcommands are " + names);
        return result;
    }
    const std::string ext = lower_extension(resolved.path);
    // A glTF asset opens as its materials, imported as presets (editor/session/session.h, open_gltf).
    if (ext != ".json" && ext != ".gltf" && ext != ".glb") {
        result.error = input + ": the editor opens a preset (.json), a glTF asset (.gltf, .glb) or a library name";
        return result;
    }
    result.preset = resolved.path;
    return result;
}

}  // namespace shadelab::cli
