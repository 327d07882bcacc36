// What `shadelab render` tells the user while it works: a progress bar on
// standard error when that is a terminal, a line per file otherwise; one JSON
// object per output (--json) and the timing line (--stats) on standard output.
// Safe to call from the batch's worker threads.
#pragma once

#include "editor/cli/render_batch.h"
#include "editor/cli/render_plan.h"

#include <chrono>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>

namespace shadelab::cli {

struct ReportOptions {
    bool json = false;   // one object per output on stdout
    bool stats = false;  // {"input", "path", "median_ms", "triangles", "pixels"} per image on stdout
    bool quiet = false;  // no progress or warnings (errors still go to stderr)
    bool verbose = false;  // also say which file each input was read from
    bool bar = false;    // a redrawn bar instead of a line per file
};

class RenderReport {
public:
    RenderReport(std::size_t total, ReportOptions options);

    void bad_input(const BadInput& bad);
    void job_done(const RenderPlan& plan, std::size_t job, const JobResult& result);
    void sheet_done(const std::string& path, const JobResult& result);
    // Clears the bar and prints the summary of a batch of more than one image.
    void finish(std::size_t written, std::size_t bad_inputs, std::size_t failed);

private:
    void error_line(const std::string& text);
    void draw_bar(const std::string& last);
    // What a --json line says beyond the result itself.
    struct Extra {
        std::optional<std::string> preset;
        std::optional<int> frame;
        bool contact_sheet = false;
    };
    void json_line(const std::string& input, const std::string& path, const JobResult& result, const Extra& extra);

    std::mutex mutex_;
    ReportOptions options_;
    std::size_t total_, finished_ = 0;
    bool bar_drawn_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace shadelab::cli
