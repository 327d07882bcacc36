// Everything `shadelab render` is asked to do, as given on the command line,
// and the CLI11 declarations that fill it in.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace shadelab::cli {

struct RenderRequest {
    std::vector<std::string> inputs;  // preset files, folders of presets, library names, or "-" (standard input)
    std::string output;               // -o: a file, a name template, or "-" (standard output)
    std::string out_dir;              // --out-dir: the folder every output goes into
    std::string scene;                // --scene RIG.json: its scene replaces each preset's
    std::optional<std::string> mesh;  // --mesh SHAPE
    std::optional<int> size, width, height;
    std::optional<std::string> shading, specular_model, viewer, overflow;
    std::vector<std::string> sets;    // --set PATH=VALUE, in order
    int bits = 8;                     // 8 or 16 for PNG and TIFF
    std::string format = "png";       // the format of "-" outputs
    unsigned jobs = 0;                // 0: one per core
    bool json = false;
    bool quiet = false;
    bool verbose = false;
    std::string shard;                // "K/N"
    int repeat = 1;
    bool stats = false;
    std::string contact_sheet;
    int columns = 0;                  // 0: about square
    std::string compare;              // "FIELD=A,B,C"
    int turntable = 0;                // frames; 0: none
    std::string aov;                  // --aov TERMS: comma-separated term names (render_aov.h)
    std::string max_memory = "8G";    // --max-memory: the budget of one render (docs/reliability.md)
};

// Declares the options of `render` on `command`, storing into `request`.
void add_render_options(CLI::App& command, RenderRequest& request);

}  // namespace shadelab::cli
