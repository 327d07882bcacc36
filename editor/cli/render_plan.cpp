#include "editor/cli/render_plan.h"

#include "core/model/enum_names.h"
#include "core/formats/image_io.h"
#include "editor/cli/output_template.h"
#include "editor/cli/render_aov.h"
#include "core/formats/preset_overrides.h"
#include "editor/cli/shard.h"

#include <algorithm>
#include <map>
#include <set>

namespace shadelab::cli {

namespace {

std::string padded(std::size_t value, std::size_t digits) {
    std::string text = std::to_string(value);
    if (text.size() < digits) text.insert(0, digits - text.size(), '0');
    return text;
}

// The overrides the named options and --set make, in the order they apply.
std::vector<PresetOverride> collect_overrides(const RenderRequest& r) {
    std::vector<PresetOverride> overrides;
    auto named = [&](const char* option, const char* path, const std::optional<std::string>& value) {
        if (value) overrides.push_back(make_override(path, *value, option));
    };
    auto number = [&](const char* option, const char* path, const std::optional<int>& value) {
        if (value) overrides.push_back(make_override(path, std::to_string(*value), option));
    };
    number("--size", "scene.render.width", r.size);
    number("--size", "scene.render.height", r.size);
    number("--width", "scene.render.width", r.width);
    number("--height", "scene.render.height", r.height);
    named("--shading", "scene.render.shading", r.shading);
    named("--specular-model", "scene.render.specular_model", r.specular_model);
    named("--viewer", "scene.render.viewer", r.viewer);
    named("--overflow", "scene.render.overflow", r.overflow);
    named("--mesh", "scene.mesh.shape", r.mesh);
    for (const std::string& set : r.sets) overrides.push_back(parse_override(set, "--set"));
    return overrides;
}

std::string preset_label(const Preset& preset, const std::string& stem) {
    return preset.name.empty() ? stem : preset.name;
}

}  // namespace

std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs) {
    std::vector<std::string> files;
    for (const std::string& input : inputs) {
        std::error_code ec;
        if (input != "-" && std::filesystem::is_directory(input, ec)) {
            std::vector<std::string> found;
            for (auto it = std::filesystem::recursive_directory_iterator(input, ec);
                 !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
                if (it->path().extension() == ".json" && it->is_regular_file(ec)) found.push_back(it->path().string());
            if (ec) throw UsageError(input + ": cannot list the folder: " + ec.message());
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        } else {
            files.push_back(input);
        }
    }
    return files;
}

RenderPlan plan_render(const RenderRequest& r, const std::string& stdin_text, const std::map<std::string, std::string>& not_found) {
    RenderPlan plan;
    try {
        // The command line first: every mistake in it is found before any work.
        PresetEdits edits;
        edits.overrides = collect_overrides(r);
        if (!r.scene.empty()) {
            const Preset rig = load_preset(r.scene);
            if (!rig.scene) throw PresetError(r.scene, "scene", "--scene needs a preset that holds a scene (a light rig)");
            edits.scene = rig.scene;
        }
        struct Variant {
            std::string label, value;
            PresetOverride edit;
        };
        std::vector<Variant> compare;
        if (!r.compare.empty()) {
            const std::size_t equals = r.compare.find('=');
            if (equals == std::string::npos || equals + 1 == r.compare.size())
                throw UsageError("--compare " + r.compare + ": expected FIELD=A,B,..., e.g. shading=flat,gouraud,phong");
            plan.compare_field = r.compare.substr(0, equals);
            for (const std::string& value : split_top_level(std::string_view(r.compare).substr(equals + 1)))
                compare.push_back({plan.compare_field + "=" + value, value, make_override(plan.compare_field, value, "--compare")});
            if (compare.size() < 2) throw UsageError("--compare " + r.compare + ": give at least two values");
        }

        const std::vector<std::string> all_inputs = expand_inputs(r.inputs);
        if (all_inputs.empty()) throw UsageError("no presets to render (the folders hold no *.json)");
        if (std::count(all_inputs.begin(), all_inputs.end(), "-") > 1)
            throw UsageError("standard input (-) can be read only once");
        std::size_t begin = 0, end = all_inputs.size();
        if (!r.shard.empty()) {
            try {
                std::tie(begin, end) = shard_range(all_inputs.size(), parse_shard(r.shard));
            } catch (const std::invalid_argument& e) {
                throw UsageError(e.what());
            }
        }
        plan.input_count = end - begin;

        // The outputs' names.
        const bool to_stdout = r.output == "-";
        if (r.output.empty() && r.out_dir.empty() && r.contact_sheet.empty() && !r.stats)
            throw UsageError("nothing to write: give -o FILE|TEMPLATE|-, --out-dir DIR or --contact-sheet FILE (or --stats alone)");
        if (to_stdout && !r.out_dir.empty()) throw UsageError("-o - writes to standard output; it takes no --out-dir");
        if (to_stdout && (r.json || r.stats))
            throw UsageError("-o - writes the image to standard output, where --json and --stats would write too");
        if (r.contact_sheet == "-" && (to_stdout || r.json || r.stats))
            throw UsageError("--contact-sheet - writes the sheet to standard output; nothing else can go there");
        std::optional<OutputTemplate> pattern;
        if (!to_stdout && (!r.output.empty() || !r.out_dir.empty())) {
            try {
                pattern.emplace(r.output.empty() ? std::string("{name}.png") : r.output);
                if (r.turntable > 0 && !pattern->uses("frame")) pattern = pattern->with_frame_suffix();
            } catch (const TemplateError& e) {
                throw UsageError(e.what());
            }
            // The extension decides the format; a plain path may also be a device (/dev/null).
            const std::filesystem::path probe = pattern->has_placeholders() ? std::filesystem::path(pattern->text()).filename()
                                                                            : std::filesystem::path(pattern->text());
            if (!can_write_format(probe))
                throw UsageError("-o " + pattern->text() + ": no image format for the extension '" +
                                 probe.extension().string() + "' (try .png, .exr, .tif, .jpg, .hdr)");
        }
        if (!r.aov.empty()) {
            plan.aov = parse_aov_list(r.aov);
            if (to_stdout) throw UsageError("--aov writes several images; -o - takes one (write -o FILE.exr)");
            if (!compare.empty()) throw UsageError("--aov and --compare cannot go together: render each variant with --set");
            if (!r.contact_sheet.empty()) throw UsageError("--aov and --contact-sheet cannot go together");
            if (!pattern) throw UsageError("--aov needs -o FILE.exr (one multi-channel file) or -o TEMPLATE with {aov}");
            plan.aov_files = pattern->uses("aov");
            const std::string text = pattern->text();
            const std::string ext = std::filesystem::path(text).extension().string();
            if (!plan.aov_files && ext != ".exr" && ext != ".EXR") {
                const std::size_t dot = text.rfind('.'), slash = text.rfind('/');
                const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
                const std::string example = has_ext ? text.substr(0, dot) + "_{aov}" + text.substr(dot) : text + "_{aov}";
                throw UsageError("-o " + text + ": --aov writes one " + (ext.empty() ? std::string("image") : ext) +
                                 " file per term, named by {aov}: write -o " + example +
                                 " (or -o FILE.exr for one multi-channel file)");
            }
        } else if (pattern && pattern->uses("aov")) {
            throw UsageError("-o " + pattern->text() + ": {aov} names the terms of --aov; give --aov TERMS or drop {aov}");
        }
        if (to_stdout && !can_write_format("x." + r.format))
            throw UsageError("--format " + r.format + ": no image format by that name (try png, exr, tif, jpg, hdr)");
        if (!r.contact_sheet.empty()) {
            plan.contact_sheet = r.contact_sheet;
            const std::filesystem::path probe = r.contact_sheet == "-" ? std::filesystem::path("x." + r.format) : plan.contact_sheet;
            if (!can_write_format(probe))
                throw UsageError("--contact-sheet " + r.contact_sheet + ": no image format for the extension '" +
                                 probe.extension().string() + "'");
        }

        // The presets: a bad one is reported and skipped, the others go on.
        const std::size_t digits = std::to_string(all_inputs.size()).size();
        const int frames = std::max(r.turntable, 0);
        const std::size_t frame_digits = std::max<std::size_t>(3, std::to_string(std::max(frames - 1, 0)).size());
        std::map<std::filesystem::path, std::string> claimed;  // output -> the input that writes it
        for (std::size_t i = begin; i < end; ++i) {
            const std::string& input = all_inputs[i];
            PlannedPreset planned;
            planned.index = i;
            planned.source = input == "-" ? std::string("<stdin>") : input;
            if (const auto missing = not_found.find(input); missing != not_found.end()) {
                plan.bad_inputs.push_back({planned.source, missing->second});
                continue;
            }
            try {
                const std::string text = input == "-" ? stdin_text : read_preset_text(input);
                planned.preset = parse_preset(text, planned.source, edits, &planned.warnings);
                for (const Variant& variant : compare) {
                    PresetEdits variant_edits = edits;
                    variant_edits.overrides.push_back(variant.edit);
                    planned.variants.push_back(parse_preset(text, planned.source, variant_edits));
                    planned.variant_labels.push_back(variant.label);
                    planned.variant_values.push_back(variant.value);
                }
            } catch (const PresetError& e) {
                plan.bad_inputs.push_back({planned.source, e.what()});
                continue;
            }
            if (const std::string lights = check_aov_lights(plan.aov, planned.preset.scene.value_or(Scene{})); !lights.empty()) {
                plan.bad_inputs.push_back({planned.source, planned.source + ": " + lights});
                continue;
            }
            planned.stem = input == "-" ? sanitize_component(planned.preset.name.empty() ? "stdin" : planned.preset.name)
                                        : std::filesystem::path(input).stem().string();
            const Scene scene = planned.preset.scene.value_or(Scene{});
            std::map<std::string, std::string> values{
                {"name", planned.stem},
                {"preset", preset_label(planned.preset, planned.stem)},
                {"index", padded(i + 1, digits)},
                {"shading", std::string(enum_name(scene.render.shading))},
                {"specular_model", std::string(enum_name(scene.render.specular_model))},
                {"viewer", std::string(enum_name(scene.render.viewer))},
                {"overflow", std::string(enum_name(scene.render.overflow))},
                {"mesh", std::string(enum_name(scene.mesh.shape))},
                {"width", std::to_string(scene.render.width)},
                {"height", std::to_string(scene.render.height)},
            };
            const std::size_t preset_index = plan.presets.size();
            for (int f = 0; f < std::max(frames, 1); ++f) {
                RenderJob job;
                job.preset = preset_index;
                job.label = preset_label(planned.preset, planned.stem);
                if (frames > 0) {
                    job.frame = f;
                    values["frame"] = padded(static_cast<std::size_t>(f), frame_digits);
                    job.label += " #" + std::to_string(f);
                }
                if (to_stdout) {
                    job.output = "-";
                } else if (pattern) {
                    if (plan.aov_files) values["aov"] = kCombinedAov;
                    try {
                        job.output = r.out_dir.empty() ? pattern->expand(values) : pattern->expand_in(values, r.out_dir);
                        job.root = r.out_dir.empty() ? pattern->literal_folder() : std::filesystem::path(r.out_dir);
                        job.create_root = !r.out_dir.empty() || pattern->has_placeholders();
                    } catch (const TemplateError& e) {
                        throw UsageError(e.what());
                    }
                    const std::filesystem::path key = std::filesystem::absolute(job.output).lexically_normal();
                    auto [it, fresh] = claimed.emplace(key, planned.source);
                    if (!fresh)
                        throw UsageError(job.output.string() + ": both " + it->second + " and " + planned.source +
                                         (frames > 0 ? " (frame " + std::to_string(f) + ")" : std::string()) +
                                         " would write this file; put {name} or {index} in the -o template");
                    if (plan.aov_files) {
                        job.aov_outputs.push_back({kCombinedAov, job.output});
                        for (const TermSpec& spec : plan.aov.terms) {
                            values["aov"] = term_name(spec);
                            std::filesystem::path path;
                            try {
                                path = r.out_dir.empty() ? pattern->expand(values) : pattern->expand_in(values, r.out_dir);
                            } catch (const TemplateError& e) {
                                throw UsageError(e.what());
                            }
                            if (!claimed.emplace(std::filesystem::absolute(path).lexically_normal(), planned.source).second)
                                throw UsageError(path.string() + ": two outputs would write this file");
                            job.aov_outputs.push_back({values["aov"], path});
                        }
                    }
                }
                plan.jobs.push_back(std::move(job));
            }
            plan.presets.push_back(std::move(planned));
        }
        if (to_stdout && plan.jobs.size() + plan.bad_inputs.size() > 1)
            throw UsageError("-o - writes one image to standard output, but there are " +
                             std::to_string(plan.jobs.size() + plan.bad_inputs.size()) +
                             " to write; use a template or --out-dir");
        if (!plan.contact_sheet.empty() && r.contact_sheet != "-" &&
            claimed.count(std::filesystem::absolute(plan.contact_sheet).lexically_normal()))
            throw UsageError(plan.contact_sheet.string() + ": the contact sheet would overwrite one of the outputs");
    } catch (const PresetError& e) {
        // A malformed --set or a bad --scene rig: the command line is wrong.
        throw UsageError(e.what());
    }
    return plan;
}

}  // namespace shadelab::cli
