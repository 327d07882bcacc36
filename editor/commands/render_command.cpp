// shadelab render PRESET.json -o OUT.png: the preset's scene, rendered headless.
#include "editor/commands/commands.h"

#include "core/enum_names.h"
#include "core/image_io.h"
#include "core/mesh.h"
#include "core/preset.h"
#include "core/renderer.h"
#include "core/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

namespace shadelab::cli {

namespace {

struct RenderOptions {
    std::string preset;
    std::string output;
    std::optional<int> width, height;
    std::optional<Shading> shading;
    std::optional<SpecularModel> specular_model;
    std::optional<Viewer> viewer;
    std::optional<Overflow> overflow;
    int repeat = 1;
    bool stats = false;
};

// The CLI11 transform that maps an enumeration's names to values.
template <class E>
CLI::Transformer enum_choices() {
    std::map<std::string, E> names;
    for (const auto& [value, name] : EnumNames<E>::table) names.emplace(std::string(name), value);
    return CLI::Transformer(names, CLI::ignore_case);
}

template <class E>
std::string enum_list() {
    std::string list;
    for (const auto& [value, name] : EnumNames<E>::table) list += (list.empty() ? "" : "|") + std::string(name);
    return list;
}

int run_render(const RenderOptions& options) {
    Preset preset;
    std::vector<std::string> warnings;
    try {
        preset = load_preset(options.preset, &warnings);
    } catch (const PresetError& e) {
        std::cerr << "shadelab render: " << e.what() << "\n";
        return kExitBadInput;
    }
    for (const std::string& w : warnings) std::cerr << "shadelab render: warning: " << w << "\n";

    const Material material = preset.material.value_or(Material{});
    Scene scene = preset.scene.value_or(Scene{});
    RenderSettings& settings = scene.render;
    if (options.width) settings.width = *options.width;
    if (options.height) settings.height = *options.height;
    if (options.shading) settings.shading = *options.shading;
    if (options.specular_model) settings.specular_model = *options.specular_model;
    if (options.viewer) settings.viewer = *options.viewer;
    if (options.overflow) settings.overflow = *options.overflow;

    const Mesh mesh = build_mesh(scene.mesh);
    ThreadPool pool;
    Renderer renderer(&pool);
    std::vector<double> milliseconds;
    for (int i = 0; i < options.repeat; ++i) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(material, scene, mesh);
        milliseconds.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    const Image& radiance = renderer.render(material, scene, mesh);

    try {
        ImageWriteOptions write;
        write.preset_json = format_preset(preset);
        write_image(options.output, is_float_format(options.output) ? radiance : apply_overflow(radiance, settings.overflow), write);
    } catch (const ImageIoError& e) {
        std::cerr << "shadelab render: " << e.what() << "\n";
        return kExitFailure;
    }

    if (options.stats) {
        std::nth_element(milliseconds.begin(), milliseconds.begin() + milliseconds.size() / 2, milliseconds.end());
        std::printf("{\"median_ms\": %.3f, \"triangles\": %zu, \"pixels\": %lld}\n", milliseconds[milliseconds.size() / 2],
                    mesh.triangle_count(), static_cast<long long>(settings.width) * settings.height);
    }
    return kExitOk;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<RenderOptions>();
    CLI::App* render = app.add_subcommand("render", "Render a preset to an image, headless");
    render->footer(
        "\nExamples:\n"
        "  shadelab render presets/materials/gold.json -o gold.png\n"
        "  shadelab render gold.json -o gold_gouraud.png --shading gouraud --width 256 --height 256\n"
        "  shadelab render gold.json -o /dev/null --repeat 50 --stats\n");
    render->add_option("preset", options->preset, "The preset file (JSON)")->required()->check(CLI::ExistingFile);
    render->add_option("-o,--output", options->output, "The image to write; the format follows the extension")->required();
    render->add_option("--width", options->width, "Image width in pixels")->check(CLI::Range(1, kMaxImageSide));
    render->add_option("--height", options->height, "Image height in pixels")->check(CLI::Range(1, kMaxImageSide));
    render->add_option("--shading", options->shading, enum_list<Shading>())->transform(enum_choices<Shading>());
    render->add_option("--specular-model", options->specular_model, enum_list<SpecularModel>())
        ->transform(enum_choices<SpecularModel>());
    render->add_option("--viewer", options->viewer, enum_list<Viewer>())->transform(enum_choices<Viewer>());
    render->add_option("--overflow", options->overflow, enum_list<Overflow>())->transform(enum_choices<Overflow>());
    render->add_option("--repeat", options->repeat, "Render N times (for timing)")->check(CLI::Range(1, 100000));
    render->add_flag("--stats", options->stats, "Print {\"median_ms\", \"triangles\", \"pixels\"} as one JSON line");
    render->callback([options, &exit_code] { exit_code = run_render(*options); });
}

}  // namespace shadelab::cli
