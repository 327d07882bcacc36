// shadelab import FILE.gltf|FILE.glb [--material NAME|INDEX] -o PRESET.json
#include "editor/cli/commands.h"
#include "editor/cli/importers.h"

#include "core/formats/atomic_file.h"
#include "core/formats/gltf_io.h"
#include "core/formats/preset_io.h"

#include <algorithm>
#include <cctype>
#include <iostream>

namespace shadelab::cli {

namespace {

// "  0  Gold  (Shadelab preset, exact)" for each material.
std::string material_list(const std::vector<GltfMaterial>& materials) {
    std::string list;
    for (std::size_t i = 0; i < materials.size(); ++i) {
        const GltfMaterial& m = materials[i];
        list += "  " + std::to_string(i) + "  " + (m.name.empty() ? "(unnamed)" : "\"" + m.name + "\"") + "  " +
                (m.from_shadelab ? "(Shadelab preset, exact)" : "(glTF material, inverse mapping)") +
                (m.error.empty() ? "" : "  cannot be imported: " + m.error) + "\n";
    }
    return list;
}

bool all_digits(const std::string& s) {
    return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

}  // namespace

int import_gltf(const ImportRequest& request) {
    struct {
        const std::string& input; const std::string& output; const std::string& material;
    } options{request.input, request.output_dir, request.material};
    if (options.output.empty()) {
        std::cerr << "shadelab import: " << options.input << ": -o PRESET.json is required for a glTF import\n";
        return kExitBadInput;
    }
    std::vector<GltfMaterial> materials;
    try {
        materials = read_gltf_materials(options.input);
    } catch (const GltfError& e) {
        std::cerr << "shadelab import: " << e.what() << "\n";
        return kExitBadInput;
    }
    if (materials.empty()) {
        std::cerr << "shadelab import: " << options.input << ": has no materials\n";
        return kExitBadInput;
    }

    std::size_t chosen = 0;
    if (options.material.empty()) {
        if (materials.size() > 1) {
            std::cerr << "shadelab import: " << options.input << ": " << materials.size()
                      << " materials; choose one with --material NAME|INDEX:\n"
                      << material_list(materials);
            return kExitBadInput;
        }
    } else if (all_digits(options.material)) {
        chosen = std::stoul(options.material);
        if (chosen >= materials.size()) {
            std::cerr << "shadelab import: " << options.input << ": no material " << options.material << "; there are "
                      << materials.size() << ":\n"
                      << material_list(materials);
            return kExitBadInput;
        }
    } else {
        std::vector<std::size_t> named;
        for (std::size_t i = 0; i < materials.size(); ++i)
            if (materials[i].name == options.material) named.push_back(i);
        if (named.size() != 1) {
            std::cerr << "shadelab import: " << options.input << ": "
                      << (named.empty() ? "no material is named \"" : "several materials are named \"") << options.material
                      << "\"; choose by index:\n"
                      << material_list(materials);
            return kExitBadInput;
        }
        chosen = named[0];
    }

    const GltfMaterial& material = materials[chosen];
    if (!material.preset) {
        std::cerr << "shadelab import: " << material.error << "\n";
        return kExitBadInput;
    }
    for (const std::string& w : material.warnings) status(request.verbosity, "import", "warning: " + w);
    try {
        write_file_atomically(options.output, format_preset(*material.preset));
    } catch (const AtomicFileError& e) {
        std::cerr << "shadelab import: " << e.what() << "\n";
        return kExitFailure;
    }
    status(request.verbosity, "import",
           "wrote " + options.output + ": \"" + material.preset->name + "\" from materials[" + std::to_string(chosen) + "] (" +
               (material.from_shadelab ? "the Shadelab preset in its extras, exact" : "the inverse mapping of docs/gltf.md") + ")");
    return kExitOk;
}

}  // namespace shadelab::cli
