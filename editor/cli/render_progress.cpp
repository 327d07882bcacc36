#include "editor/cli/render_progress.h"

#include "core/formats/json_text.h"

namespace shadelab::cli {

namespace {

std::string fixed(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

}  // namespace

RenderReport::RenderReport(std::size_t total, ReportOptions options) : options_(options), total_(total) {}

void RenderReport::error_line(const std::string& text) {
    if (bar_drawn_) std::fputs("\r\033[K", stderr);
    std::fprintf(stderr, "shadelab render: %s\n", text.c_str());
    bar_drawn_ = false;
}

void RenderReport::draw_bar(const std::string& last) {
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * finished_ / total_) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::string name = last.size() > 40 ? "..." + last.substr(last.size() - 37) : last;
    std::fprintf(stderr, "\r\033[K[%s] %zu/%zu %ss %s", bar.c_str(), finished_, total_,
                 fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(), 1).c_str(),
                 name.c_str());
    std::fflush(stderr);
    bar_drawn_ = true;
}

void RenderReport::json_line(const std::string& input, const std::string& path, const JobResult& result,
                             const Extra& extra) {
    JsonLine line;
    line.text("input", input).text_or_null("path", path).boolean("ok", result.ok);
    if (result.ok)
        line.number("milliseconds", result.milliseconds, 3)
            .integer("pixels", static_cast<long long>(result.width) * result.height)
            .integer("width", result.width)
            .integer("height", result.height);
    else
        line.text("error", result.error);
    if (extra.preset) line.text("preset", *extra.preset);
    if (extra.frame) line.integer("frame", *extra.frame);
    if (extra.contact_sheet) line.boolean("contact_sheet", true);
    if (!result.files.empty()) line.texts("files", result.files);
    line.texts("warnings", result.warnings);
    std::fputs(line.str().c_str(), stdout);
    std::fflush(stdout);
}

void RenderReport::bad_input(const BadInput& bad) {
    std::lock_guard lock(mutex_);
    error_line(bad.message);
    if (options_.json) {
        JobResult failed;
        failed.error = bad.message;
        json_line(bad.source, "", failed, {});
    }
}

void RenderReport::job_done(const RenderPlan& plan, std::size_t index, const JobResult& result) {
    std::lock_guard lock(mutex_);
    const RenderJob& job = plan.jobs[index];
    const PlannedPreset& preset = plan.presets[job.preset];
    ++finished_;
    const std::string path = job.output.string();
    if (!result.ok) error_line(result.error);
    for (const std::string& w : result.warnings)
        if (!options_.quiet) error_line("warning: " + w);
    if (result.ok && options_.stats) {
        JsonLine line;
        line.text("input", preset.source).text_or_null("path", path);
        if (job.frame) line.integer("frame", *job.frame);
        line.number("median_ms", result.median_render_ms, 3)
            .integer("triangles", static_cast<long long>(result.triangles))
            .integer("pixels", result.rendered_pixels);
        std::fputs(line.str().c_str(), stdout);
    }
    if (options_.json && !job.output.empty()) {
        Extra extra;
        extra.preset = preset.preset.name;
        extra.frame = job.frame;
        json_line(preset.source, path, result, extra);
    }
    std::fflush(stdout);
    if (options_.quiet || !result.ok) {
        if (options_.bar && !options_.quiet) draw_bar(path);
        return;
    }
    if (options_.bar) {
        draw_bar(path.empty() ? job.label : path);
    } else {
        const std::string what = path.empty() ? "rendered " + job.label : path == "-" ? "wrote standard output" : "wrote " + path;
        std::fprintf(stderr, "shadelab render: %s (%s ms)\n", what.c_str(), fixed(result.milliseconds, 1).c_str());
    }
}

void RenderReport::sheet_done(const std::string& path, const JobResult& result) {
    std::lock_guard lock(mutex_);
    if (!result.ok) error_line(result.error);
    if (options_.json) {
        Extra extra;
        extra.contact_sheet = true;
        json_line("", path, result, extra);
    }
    if (result.ok && !options_.quiet) {
        if (bar_drawn_) std::fputs("\r\033[K", stderr);
        bar_drawn_ = false;
        std::fprintf(stderr, "shadelab render: wrote contact sheet %s (%d x %d)\n", path.c_str(), result.width,
                     result.height);
    }
}

void RenderReport::finish(std::size_t written, std::size_t bad_inputs, std::size_t failed) {
    std::lock_guard lock(mutex_);
    if (bar_drawn_) std::fputs("\r\033[K", stderr);
    bar_drawn_ = false;
    if (options_.quiet || written + bad_inputs + failed <= 1) return;
    std::fprintf(stderr, "shadelab render: %zu written, %zu bad input%s, %zu failed in %s s\n", written, bad_inputs,
                 bad_inputs == 1 ? "" : "s", failed,
                 fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(), 2).c_str());
}

}  // namespace shadelab::cli
