#include "editor/cli/render_batch.h"

#include "editor/cli/contact_sheet.h"
#include "core/formats/gltf_io.h"
#include "core/formats/image_io.h"
#include "core/formats/mesh_source.h"
#include "core/model/orbit.h"
#include "core/model/enum_names.h"
#include "core/render/display.h"
#include "core/render/renderer.h"
#include "core/render/terms.h"
#include "editor/cli/render_aov.h"
#include "core/render/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

namespace shadelab::cli {

namespace {

double since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The folders an output goes into, below its root (docs/cli.md: --out-dir and
// a template's folders are created, the folder of a plain -o FILE must exist).
void create_folders(const RenderJob& job) {
    const std::filesystem::path parent = job.output.parent_path();
    if (parent.empty()) return;
    std::error_code ec;
    const bool root_exists = job.root.empty() || std::filesystem::is_directory(job.root, ec);
    if (root_exists || job.create_root) std::filesystem::create_directories(parent);
}

struct RenderedVariant {
    Preset preset;   // exactly what was rendered (turntable camera included)
    Image radiance;
};

// The colour space every variant is in, or none when they differ (--compare of color_space).
std::optional<ColorSpace> shared_color_space(const std::vector<RenderedVariant>& variants) {
    const ColorSpace first = variants.front().preset.scene->render.color_space;
    for (const RenderedVariant& v : variants)
        if (v.preset.scene->render.color_space != first) return std::nullopt;
    return first;
}

// The image a job writes: one render, or its --compare variants side by side. With
// `consume`, the variants' images are moved and treated in place, not copied (a 2048^2
// image is 48 MB); they are then gone. With `encode`, an integer image's linear variants
// are sRGB-encoded here, so that the whole image is display values (classic).
Image output_image(std::vector<RenderedVariant>& variants, const PlannedPreset& planned, bool floating, bool consume,
                   bool encode) {
    std::vector<Image> images;
    for (RenderedVariant& v : variants) {
        const Overflow overflow = v.preset.scene->render.overflow;
        if (!consume) {
            images.push_back(floating ? v.radiance : apply_overflow(v.radiance, overflow));
        } else {
            images.push_back(std::move(v.radiance));
            if (!floating) apply_overflow_in_place(images.back(), overflow);
        }
        if (encode && !floating && v.preset.scene->render.color_space == ColorSpace::linear)
            encode_srgb_in_place(images.back());
    }
    if (images.size() == 1) return std::move(images.front());
    std::vector<LabelledImage> cells;
    for (std::size_t i = 0; i < images.size(); ++i)
        cells.push_back({&images[i], planned.variant_labels[i], planned.variant_values[i]});
    GridStyle style;
    style.columns = static_cast<int>(cells.size());
    return compose_grid(cells, style);
}

// A render over the --max-memory budget, refused before anything is allocated.
struct OverBudget : std::runtime_error {
    using std::runtime_error::runtime_error;
};

void check_memory(const PlannedPreset& planned, const Scene& scene, ThreadPool* pool, std::uint64_t budget,
                  const TermRequest& terms) {
    std::uint64_t file_bytes = 0;
    if (scene.mesh.shape == MeshShape::file) {
        std::error_code ec;
        const std::filesystem::path path(scene.mesh.path);
        const std::filesystem::path found = path.is_absolute() ? path : std::filesystem::path(planned.source).parent_path() / path;
        file_bytes = std::filesystem::file_size(found, ec);
        if (ec) file_bytes = 0;  // a missing mesh is the loader's message
    }
    const std::size_t workers = pool ? pool->size() : 1;
    const RenderMemory need = terms.terms.empty() ? estimate_render_memory(scene, workers, file_bytes)
                                                  : estimate_term_render_memory(scene, terms, workers, file_bytes);
    if (need.total() > budget)
        throw OverBudget(planned.source + ": the render needs about " + byte_size_text(need.total()) + " (" +
                         std::to_string(scene.render.width) + "x" + std::to_string(scene.render.height) + ", " +
                         std::to_string(mesh_counts(scene.mesh, file_bytes).triangles) +
                         " triangles), more than the --max-memory budget of " + byte_size_text(budget) +
                         " (docs/reliability.md)");
}

// --aov: one term render, written as one multi-channel EXR or one file per term
// (docs/cli.md). The EXR holds radiance, as a plain .exr render does, so the
// terms add up to its R, G, B; 8-bit files hold term_display_image's values.
void run_aov_job(const RenderPlan& plan, const RenderJob& job, const BatchSettings& settings, ThreadPool* pool,
                 JobResult& result) {
    const PlannedPreset& planned = plan.presets[job.preset];
    Preset preset = planned.preset;
    Scene& scene = preset.scene ? *preset.scene : preset.scene.emplace();
    if (job.frame) scene.camera = turntable_camera(scene.camera, *job.frame, settings.turntable_frames);
    const Material material = preset.material.value_or(Material{});
    check_memory(planned, scene, pool, settings.max_memory, plan.aov);
    const Mesh mesh = build_mesh(scene.mesh, std::filesystem::path(planned.source).parent_path(), &result.warnings);
    std::vector<double> repeat_ms(static_cast<std::size_t>(settings.repeat), 0.0);
    TermRender render;
    {
        Renderer renderer(pool);  // gone, with its depth buffer, before the files are written
        for (double& ms : repeat_ms) {
            const auto render_start = std::chrono::steady_clock::now();
            render = render_terms(renderer, material, scene, mesh, plan.aov);
            ms += since(render_start);
        }
    }
    std::nth_element(repeat_ms.begin(), repeat_ms.begin() + repeat_ms.size() / 2, repeat_ms.end());
    result.median_render_ms = repeat_ms[repeat_ms.size() / 2];
    result.triangles = mesh.triangle_count();
    result.rendered_pixels = static_cast<long long>(render.width) * render.height;
    result.width = render.width;
    result.height = render.height;
    if (job.output.empty()) return;

    ImageWriteOptions options;
    options.bits = settings.bits;
    options.preset_json = format_preset(preset);
    create_folders(job);
    if (!plan.aov_files) {
        write_channels(job.output, render.width, render.height, exr_channels(render), options);
        result.files.push_back(job.output.string());
        return;
    }
    for (const auto& [name, path] : job.aov_outputs) {
        RenderJob folders = job;
        folders.output = path;
        create_folders(folders);
        const bool floating = is_float_format(path);
        if (settings.bits == 16 && !floating && !supports_16_bits(path) && result.files.empty())
            result.warnings.push_back(path.extension().string() + " stores 8 bits per channel; --bits 16 ignored");
        if (name == kCombinedAov) {
            write_image(path, floating ? render.combined : apply_overflow(render.combined, scene.render.overflow), options);
        } else {
            const TermImage& term = *std::find_if(render.terms.begin(), render.terms.end(),
                                                  [&, n = name](const TermImage& t) { return t.name == n; });
            write_image(path, floating ? term_radiance_image(render, term) : term_display_image(render, term, scene.render.overflow),
                        options);
        }
        result.files.push_back(path.string());
    }
}

JobResult run_job(const RenderPlan& plan, const RenderJob& job, const BatchSettings& settings, ThreadPool* pool) {
    const auto start = std::chrono::steady_clock::now();
    const PlannedPreset& planned = plan.presets[job.preset];
    JobResult result;
    result.warnings = planned.warnings;
    try {
        if (!plan.aov.terms.empty()) {
            run_aov_job(plan, job, settings, pool, result);
            result.ok = true;
            result.milliseconds = since(start);
            return result;
        }
        std::vector<const Preset*> sources;
        if (planned.variants.empty()) sources.push_back(&planned.preset);
        for (const Preset& v : planned.variants) sources.push_back(&v);

        std::vector<double> repeat_ms(static_cast<std::size_t>(settings.repeat), 0.0);
        std::vector<RenderedVariant> variants;
        // The renderer (and its depth buffer) is gone before the image is written.
        std::optional<Renderer> renderer(std::in_place, pool);
        for (const Preset* source : sources) {
            RenderedVariant v{*source, {}};
            Scene& scene = v.preset.scene ? *v.preset.scene : v.preset.scene.emplace();
            if (job.frame) scene.camera = turntable_camera(scene.camera, *job.frame, settings.turntable_frames);
            const Material material = v.preset.material.value_or(Material{});
            check_memory(planned, scene, pool, settings.max_memory, plan.aov);
            // A glTF mesh ("shape": "file") is relative to the preset's folder (docs/gltf.md).
            const Mesh mesh = build_mesh(scene.mesh, std::filesystem::path(planned.source).parent_path(), &result.warnings);
            for (double& ms : repeat_ms) {
                const auto render_start = std::chrono::steady_clock::now();
                renderer->render(material, scene, mesh);
                ms += since(render_start);
            }
            renderer->render(material, scene, mesh);
            v.radiance = renderer->take_image();
            result.triangles += mesh.triangle_count();
            result.rendered_pixels += static_cast<long long>(scene.render.width) * scene.render.height;
            variants.push_back(std::move(v));
        }
        renderer.reset();
        std::nth_element(repeat_ms.begin(), repeat_ms.begin() + repeat_ms.size() / 2, repeat_ms.end());
        result.median_render_ms = repeat_ms[repeat_ms.size() / 2];

        // What the file remembers: the preset as rendered, or for a comparison the preset compared.
        Preset remembered = planned.variants.empty() ? variants.front().preset : planned.preset;
        if (!planned.variants.empty() && job.frame && remembered.scene)
            remembered.scene->camera = variants.front().preset.scene->camera;

        std::optional<bool> written_kind;
        Image written;
        bool written_encoded = true;  // an integer image already display values
        if (!job.output.empty()) {
            const std::filesystem::path name = job.output == "-" ? std::filesystem::path("image." + settings.stdout_format) : job.output;
            const bool floating = is_float_format(name);
            // A contact sheet of the other kind of values needs the radiance again.
            const bool needed_again = settings.keep_for_sheet && settings.sheet_is_float != floating;
            // One colour space: write_image encodes (exactly) and tags. Several: integer
            // images are encoded variant by variant here, float ones keep the values and
            // the tag of the preset remembered.
            const std::optional<ColorSpace> shared = shared_color_space(variants);
            written = output_image(variants, planned, floating, !needed_again, !shared);
            written_kind = floating;
            result.width = written.width;
            result.height = written.height;
            ImageWriteOptions options;
            options.bits = settings.bits;
            options.preset_json = format_preset(remembered);
            const ColorSpace remembered_space = remembered.scene.value_or(Scene{}).render.color_space;
            options.color_space = shared ? *shared : floating ? remembered_space : ColorSpace::classic;
            written_encoded = !floating && options.color_space == ColorSpace::classic;
            if (!shared && floating)
                result.warnings.push_back(name.string() + ": the variants differ in scene.render.color_space; the file is tagged " +
                                          std::string(enum_name(remembered_space)) + ", as the preset it keeps");
            if (settings.bits == 16 && !floating && !supports_16_bits(name))
                result.warnings.push_back(name.extension().string() + " stores 8 bits per channel; --bits 16 ignored");
            if (job.output == "-") {
                result.stdout_bytes = encode_image(name, written, options);
            } else {
                create_folders(job);
                write_image(job.output, written, options);
            }
        }
        if (settings.keep_for_sheet) {
            // A contact sheet's cells come from different presets: integer cells are display values.
            if (written_kind == settings.sheet_is_float) {
                result.sheet_cell = std::move(written);
                if (!settings.sheet_is_float && !written_encoded) encode_srgb_in_place(result.sheet_cell);
            } else {
                result.sheet_cell = output_image(variants, planned, settings.sheet_is_float, true, true);
            }
            const std::optional<ColorSpace> shared = shared_color_space(variants);
            result.sheet_color_space = shared.value_or(ColorSpace::classic);
            if (job.output.empty()) {
                result.width = result.sheet_cell.width;
                result.height = result.sheet_cell.height;
            }
        }
        result.ok = true;
    } catch (const GltfError& e) {
        result.error = e.what();
        result.bad_input = true;
    } catch (const OverBudget& e) {
        result.error = e.what();
        result.bad_input = true;
    } catch (const std::filesystem::filesystem_error& e) {
        result.error = job.output.string() + ": cannot create the folder: " + e.code().message();
    } catch (const std::exception& e) {
        result.error = e.what();
    }
    result.milliseconds = since(start);
    return result;
}

}  // namespace

std::vector<JobResult> run_batch(const RenderPlan& plan, const BatchSettings& settings, const JobDone& done) {
    std::vector<JobResult> results(plan.jobs.size());
    ThreadPool pool(settings.threads);
    if (plan.jobs.size() == 1) {
        // One image: its rows in parallel.
        results[0] = run_job(plan, plan.jobs[0], settings, &pool);
        done(0, results[0]);
    } else {
        // Many images: one per thread at a time, each rendered on its thread alone.
        pool.parallel_for(plan.jobs.size(), [&](std::size_t i) {
            results[i] = run_job(plan, plan.jobs[i], settings, nullptr);
            done(i, results[i]);
        });
    }
    return results;
}

}  // namespace shadelab::cli
