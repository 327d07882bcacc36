// From a RenderRequest to the list of images to make: inputs found and
// sharded, presets loaded with their overrides, output names expanded and
// checked. Nothing is rendered here.
#pragma once

#include "core/formats/preset_io.h"
#include "core/render/terms.h"
#include "editor/cli/render_options.h"

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab::cli {

// A mistake in the command line itself: exit code 2, nothing rendered.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One preset to render, with its --compare variants.
struct PlannedPreset {
    std::string source;                 // the file, or "<stdin>"
    std::string stem;                   // {name}
    std::size_t index = 0;              // position in the whole input list, from 0
    Preset preset;                      // with --scene and every override applied
    std::vector<Preset> variants;       // --compare: one preset per value
    std::vector<std::string> variant_labels;  // "shading=flat"
    std::vector<std::string> variant_values;  // "flat", when the whole label does not fit
    std::vector<std::string> warnings;  // from loading
};

// One image to produce.
struct RenderJob {
    std::size_t preset = 0;             // into RenderPlan::presets
    std::optional<int> frame;           // --turntable frame
    std::filesystem::path output;       // empty: for the contact sheet only; "-": standard output
    std::string label;                  // its title on the contact sheet
    // Folders below `root` are created as needed; `root` itself (and its
    // parents) only when `create_root` (it is --out-dir or a template's
    // folder), otherwise (a plain -o FILE) it must exist.
    std::filesystem::path root;
    bool create_root = false;
    // --aov with {aov} in -o: each term's file, by term name ("combined" is `output`).
    std::vector<std::pair<std::string, std::filesystem::path>> aov_outputs;
};

// An input that could not be loaded: reported, skipped, exit code 2.
struct BadInput {
    std::string source;
    std::string message;
};

struct RenderPlan {
    std::vector<PlannedPreset> presets;
    std::vector<RenderJob> jobs;
    std::vector<BadInput> bad_inputs;
    std::size_t input_count = 0;        // inputs in this shard
    std::filesystem::path contact_sheet;  // empty: none
    std::string compare_field;          // the --compare path as typed, for labels
    TermRequest aov;                    // --aov: the terms, none without it
    bool aov_files = false;             // --aov with {aov} in -o: one file per term, else one .exr
};

// Builds the plan. Throws UsageError for a mistake in the command line
// (bad --set syntax, a template that leaves its folder, two outputs with the
// same name, a bad --scene rig...). A bad preset file is a BadInput, not a throw.
// `stdin_text` supplies the text of a "-" input (read by the caller);
// `not_found` maps each input that is neither a file nor a library preset to
// its message (conventions.h, not_found_message): a BadInput in its place.
RenderPlan plan_render(const RenderRequest& request, const std::string& stdin_text,
                       const std::map<std::string, std::string>& not_found = {});

// The inputs the request names, folders expanded (every *.json below them,
// sorted), in order, before sharding.
std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs);

}  // namespace shadelab::cli
