#include "core/formats/preset_import.h"

#include "core/formats/bounded_read.h"
#include "core/formats/file_kind.h"
#include "core/formats/gltf_io.h"
#include "core/formats/image_io.h"
#include "core/formats/mtl_io.h"

#include <algorithm>

namespace shadelab {

namespace {

std::vector<Preset> from_gltf(const std::filesystem::path& path, std::vector<std::string>* warnings) {
    std::vector<Preset> presets;
    std::vector<GltfMaterial> materials = read_gltf_materials(path);
    for (std::size_t i = 0; i < materials.size(); ++i) {
        GltfMaterial& m = materials[i];
        // The file's lights' warnings come with every material that takes its lights: once here.
        if (warnings)
            for (const std::string& w : m.warnings)
                if (std::find(warnings->begin(), warnings->end(), w) == warnings->end()) warnings->push_back(w);
        if (m.preset) presets.push_back(std::move(*m.preset));
        else if (warnings) warnings->push_back(path.string() + ": materials[" + std::to_string(i) + "]: cannot be imported: " + m.error);
    }
    if (presets.empty())
        throw PresetImportError(path.string() + (materials.empty() ? ": has no materials" : ": has no material that can be imported"));
    return presets;
}

std::vector<Preset> from_image(const std::filesystem::path& path, std::vector<std::string>* warnings) {
    check_bounded(path, kImageRead);  // before the image library opens it
    const std::optional<std::string> text = read_preset_metadata(path);
    if (!text)
        throw PresetImportError(path.string() +
                                ": carries no Shadelab preset (PNG and OpenEXR images written by shadelab render do)");
    return {parse_preset(*text, path.string() + " (metadata)", warnings)};
}

}  // namespace

std::vector<Preset> import_presets(const std::filesystem::path& path, std::vector<std::string>* warnings) {
    const std::string ext = lower_extension(path);
    if (ext == ".mtl") return load_mtl(path, warnings);
    if (ext == ".gltf" || ext == ".glb") return from_gltf(path, warnings);
    if (ext == ".png" || ext == ".exr") return from_image(path, warnings);
    std::string known;
    for (std::string_view e : kPresetImportExtensions) known += (known.empty() ? "" : ", ") + std::string(e);
    throw PresetImportError(path.string() + ": cannot import " +
                            (ext.empty() ? std::string("a file without an extension") : "\"" + ext + "\" files") +
                            " (known: " + known + ")");
}

}  // namespace shadelab
