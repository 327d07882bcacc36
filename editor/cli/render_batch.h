// Runs the jobs of a RenderPlan: renders, composes --compare strips, writes
// the files, in parallel across jobs (or, for a single job, across the rows
// of its image).
#pragma once

#include "core/render/image.h"
#include "editor/cli/render_plan.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace shadelab::cli {

struct BatchSettings {
    unsigned threads = 0;             // 0: one per core
    int repeat = 1;                   // renders per image, for timing
    int turntable_frames = 0;
    int bits = 8;
    std::string stdout_format = "png";
    bool keep_for_sheet = false;      // keep each output's image for the contact sheet
    bool sheet_is_float = false;      // ... as radiance (an .exr/.hdr sheet) rather than display values
    std::uint64_t max_memory = std::uint64_t{8} << 30;  // --max-memory: a render estimated above it is refused
};

struct JobResult {
    bool ok = false;
    std::string error;                 // when !ok: the message, naming the file
    bool bad_input = false;            // when !ok: an input was at fault (a mesh file missing or broken), exit 2
    double milliseconds = 0;           // the whole job: render, compose, encode, write
    double median_render_ms = 0;       // the median over --repeat of the frame's render time
    std::size_t triangles = 0;         // of the meshes rendered (summed over --compare variants)
    long long rendered_pixels = 0;     // pixels rendered for one repeat (summed over variants)
    int width = 0, height = 0;         // of the written image
    std::vector<std::string> warnings;
    Image sheet_cell;                  // when BatchSettings::keep_for_sheet
    ColorSpace sheet_color_space = ColorSpace::classic;  // a float cell's values
    std::vector<char> stdout_bytes;    // the encoded image of a "-" output
    std::vector<std::string> files;    // --aov: every file written (the .exr, or each term's)
};

// Called once per job as soon as it finishes, from whichever thread ran it.
using JobDone = std::function<void(std::size_t job, const JobResult& result)>;

std::vector<JobResult> run_batch(const RenderPlan& plan, const BatchSettings& settings, const JobDone& done);

}  // namespace shadelab::cli
