// shadelab render: presets to images, headless, one or thousands at a time.
// The pieces: render_options (the command line), render_plan (inputs,
// overrides, output names), render_batch (rendering and writing in parallel),
// render_progress (what the user sees), render_aov (--aov), core/contact_sheet (the grids).
#include "editor/cli/commands.h"

#include "core/formats/bounded_read.h"
#include "core/formats/image_io.h"
#include "core/library/preset_library.h"
#include "core/render/memory_budget.h"
#include "editor/cli/contact_sheet.h"
#include "editor/cli/conventions.h"
#include "editor/cli/render_batch.h"
#include "editor/cli/render_options.h"
#include "editor/cli/render_plan.h"
#include "editor/cli/render_progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>

namespace shadelab::cli {

namespace {

bool write_stdout(const std::vector<char>& bytes) {
    return std::fwrite(bytes.data(), 1, bytes.size(), stdout) == bytes.size() && std::fflush(stdout) == 0;
}

// Lays the batch's outputs out in one labelled grid and writes it.
JobResult write_contact_sheet(const RenderPlan& plan, const std::vector<JobResult>& results, const RenderRequest& r) {
    const auto start = std::chrono::steady_clock::now();
    JobResult sheet;
    std::vector<LabelledImage> cells;
    for (std::size_t i = 0; i < results.size(); ++i)
        if (results[i].ok) cells.push_back({&results[i].sheet_cell, plan.jobs[i].label, ""});
    const std::string name = plan.contact_sheet.string();
    if (cells.empty()) {
        sheet.error = name + ": no image to put on the contact sheet";
        return sheet;
    }
    try {
        GridStyle style;
        style.columns = r.columns;
        const Image image = compose_grid(cells, style);
        sheet.width = image.width;
        sheet.height = image.height;
        // Integer cells are display values already; float cells are tagged linear only when every one is.
        ImageWriteOptions options;
        const bool all_linear = std::all_of(results.begin(), results.end(), [](const JobResult& j) {
            return !j.ok || j.sheet_color_space == ColorSpace::linear;
        });
        const std::filesystem::path format_name = name == "-" ? std::filesystem::path("sheet." + r.format) : plan.contact_sheet;
        if (is_float_format(format_name) && all_linear) options.color_space = ColorSpace::linear;
        if (name == "-") {
            if (!write_stdout(encode_image("sheet." + r.format, image, options))) throw ImageIoError("standard output: write failed");
        } else {
            write_image(plan.contact_sheet, image, options);
        }
        sheet.ok = true;
    } catch (const std::filesystem::filesystem_error& e) {
        sheet.error = name + ": cannot create the folder: " + e.code().message();
    } catch (const std::exception& e) {
        sheet.error = name + ": " + e.what();
    }
    sheet.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return sheet;
}

int run_render(RenderRequest r) {
    const Verbosity verbosity{r.quiet, r.verbose};
    const PresetLibrary library = PresetLibrary::from_environment();
    std::map<std::string, std::string> not_found;  // input -> the message every subcommand gives
    for (std::string& input : r.inputs) {
        const ResolvedInput resolved = resolve_input(input, library);
        detail(verbosity, "render", resolved.how);
        if (!resolved.found) not_found.emplace(input, not_found_message(input, library));
        input = resolved.path;
    }
    if (!r.scene.empty()) {  // --scene takes a file or a library name too
        const ResolvedInput resolved = resolve_input(r.scene, library);
        detail(verbosity, "render", resolved.how);
        if (!resolved.found) {
            std::cerr << "shadelab render: --scene " << not_found_message(r.scene, library) << "\n";
            return kExitBadInput;
        }
        r.scene = resolved.path;
    }
    std::string stdin_text;
    RenderPlan plan;
    try {
        if (std::find(r.inputs.begin(), r.inputs.end(), "-") != r.inputs.end())
            stdin_text = read_bounded_fd(STDIN_FILENO, "standard input", kPresetRead);
        plan = plan_render(r, stdin_text, not_found);
    } catch (const BoundedReadError& e) {
        std::cerr << "shadelab render: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const UsageError& e) {
        std::cerr << "shadelab render: " << e.what() << "\n";
        return kExitBadInput;
    }

    ReportOptions report_options;
    report_options.json = r.json;
    report_options.stats = r.stats;
    report_options.quiet = r.quiet;
    report_options.verbose = r.verbose;
    report_options.bar = isatty(STDERR_FILENO) != 0;
    RenderReport report(plan.jobs.size(), report_options);
    for (const BadInput& bad : plan.bad_inputs) report.bad_input(bad);

    BatchSettings settings;
    settings.threads = r.jobs;
    settings.max_memory = parse_byte_size(r.max_memory).value_or(kDefaultMaxRenderBytes);
    settings.repeat = r.repeat;
    settings.turntable_frames = r.turntable;
    settings.bits = r.bits;
    settings.stdout_format = r.format;
    settings.keep_for_sheet = !plan.contact_sheet.empty();
    settings.sheet_is_float = is_float_format(r.contact_sheet == "-" ? "sheet." + r.format : r.contact_sheet);
    std::vector<JobResult> results =
        run_batch(plan, settings, [&](std::size_t job, const JobResult& result) { report.job_done(plan, job, result); });

    std::size_t written = 0, failed = 0;
    bool bad_mesh = false;
    for (JobResult& result : results) {
        bad_mesh |= result.bad_input;
        if (result.ok && !result.stdout_bytes.empty() && !write_stdout(result.stdout_bytes)) {
            result.ok = false;
            std::cerr << "shadelab render: standard output: write failed\n";
        }
        (result.ok ? written : failed)++;
    }
    if (!plan.contact_sheet.empty() && !plan.jobs.empty()) {
        const JobResult sheet = write_contact_sheet(plan, results, r);
        report.sheet_done(plan.contact_sheet.string(), sheet);
        if (!sheet.ok) ++failed;
    }
    report.finish(written, plan.bad_inputs.size(), failed);
    if (!plan.bad_inputs.empty() || bad_mesh) return kExitBadInput;
    return failed ? kExitFailure : kExitOk;
}

}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
    auto request = std::make_shared<RenderRequest>();
    CLI::App* render = app.add_subcommand("render", "Render presets to images, headless: one, a batch, sheets, comparisons");
    add_render_options(*render, *request);
    render->callback([request, render, &exit_code] {
        inherit_verbosity(*render, request->quiet, request->verbose);
        exit_code = run_render(*request);
    });
}

}  // namespace shadelab::cli
