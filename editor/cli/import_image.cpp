// shadelab import IMAGE.png|IMAGE.exr: the preset `shadelab render` stored in
// the image's metadata (core/formats/preset_import.h reads it, as for Python),
// checked like any preset file and written canonically.
#include "editor/cli/commands.h"
#include "editor/cli/importers.h"

#include "core/formats/atomic_file.h"
#include "core/formats/bounded_read.h"
#include "core/formats/image_io.h"
#include "core/formats/preset_import.h"
#include "core/formats/preset_io.h"
#include "core/model/enum_names.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <utility>

namespace shadelab::cli {

namespace {

// The file's colour tag as the status line says it ("colour tag sRGB; the preset's
// color_space is classic"); warns when it disagrees with the colour space of the
// preset the file carries (docs/model.md, "What the numbers are").
std::string check_color_tag(const ImportRequest& options, const Preset& preset) {
    const ColorSpace space = preset.scene.value_or(Scene{}).render.color_space;
    ColorTag tag;
    try {
        tag = read_color_tag(options.input);
    } catch (const ImageIoError& e) {
        status(options.verbosity, "import", std::string("warning: ") + e.what());
        return "colour tag unreadable";
    }
    const std::string expected = color_tag_for(options.input, space);
    const std::string shown = tag.name.empty() ? "none" : tag.name;
    const std::string said = "colour tag " + shown + "; the preset's color_space is " + std::string(enum_name(space));
    if (tag.name != expected)
        status(options.verbosity, "import",
               "warning: " + options.input + ": the colour tag (" + shown + ") disagrees with the preset's " +
                   "scene.render.color_space \"" + std::string(enum_name(space)) + "\", which Shadelab tags " + expected +
                   " (docs/model.md, \"What the numbers are\")");
    return said;
}

}  // namespace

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
    const std::string tag = check_color_tag(options, preset);
    const std::string canonical = format_preset(preset);
    if (options.output_dir.empty() || options.output_dir == "-") {
        detail(options.verbosity, "import", options.input + ": " + tag);  // the preset on stdout is the result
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
    status(options.verbosity, "import", "wrote " + target.string() + ": \"" + preset.name + "\" (" + tag + ")");
    return kExitOk;
}

}  // namespace shadelab::cli
