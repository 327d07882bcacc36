// shadelab import IMAGE.png|IMAGE.exr: the preset `shadelab render` stored in
// the image's metadata (core/formats/preset_import.h reads it, as for Python),
// checked like any preset file and written canonically.
#include "editor/cli/commands.h"
#include "editor/cli/importers.h"

#include "core/formats/atomic_file.h"
#include "core/formats/bounded_read.h"
#include "core/formats/image_io.h"
#include "core/formats/preset_import.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <utility>

namespace shadelab::cli {

int import_image(const ImportRequest& options) {
    Preset preset;
    std::vector<std::string> warnings;
    try {
        preset = std::move(import_presets(options.input, &warnings).front());  // an image carries one preset
    } catch (const PresetImportError& e) {
        std::cerr << "shadelab import: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const BoundedReadError& e) {
        std::cerr << "shadelab import: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const ImageIoError& e) {
        std::cerr << "shadelab import: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const PresetError& e) {
        std::cerr << "shadelab import: " << e.what() << "\n";
        return kExitBadInput;
    }
    for (const std::string& w : warnings) status(options.verbosity, "import", "warning: " + w);
    const std::string canonical = format_preset(preset);
    if (options.output_dir.empty() || options.output_dir == "-") {
        std::fwrite(canonical.data(), 1, canonical.size(), stdout);
        return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
    }
    std::filesystem::path target(options.output_dir);
    std::error_code ec;
    if (std::filesystem::is_directory(target, ec))
        target /= std::filesystem::path(options.input).stem().string() + ".json";
    try {
        write_file_atomically(target, canonical);  // replaced whole or not at all
    } catch (const AtomicFileError& e) {
        std::cerr << "shadelab import: " << e.what() << "\n";
        return kExitFailure;
    }
    status(options.verbosity, "import", "wrote " + target.string() + ": \"" + preset.name + "\"");
    return kExitOk;
}

}  // namespace shadelab::cli
