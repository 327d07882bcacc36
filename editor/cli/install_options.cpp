#include "editor/cli/install_options.h"

#include <iostream>

namespace shadelab::cli {

void add_install_options(CLI::App& app) {
    app.add_flag_callback(
           "--paths",
           [] {
               print_paths(std::cout);
               throw CLI::Success();
           },
           "Print where Shadelab looks for its presets and settings, in order, and which exist")
        ->trigger_on_parse();
    // For the bash completion only (packaging/shadelab.bash-completion): the
    // commands, options and choices as the parser knows them, so the two cannot drift.
    app.add_option_function<std::string>(
           "--completion-listing",
           [&app](const std::string& what) {
               if (what == "presets") print_preset_names(std::cout);
               else print_completion_listing(std::cout, app);
               throw CLI::Success();
           })
        ->check(CLI::IsMember({"commands", "presets"}))
        ->group("");
}

}  // namespace shadelab::cli
