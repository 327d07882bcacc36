// Options of the top-level command about the installation itself
// (docs/install.md): --paths, and the hidden listing the bash completion reads.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iosfwd>

namespace shadelab::cli {

// Adds --paths and the hidden --completion-listing to `app`. Each prints and
// ends parsing with success (CLI::Success), so that main() opens no editor.
// Call it after every subcommand is added: the listing walks them at parse time.
void add_install_options(CLI::App& app);

// What --paths prints: where Shadelab looks for its files, in order, and
// which of those places exist.
void print_paths(std::ostream& out);

// What --completion-listing prints, one tab-separated record a line:
//   command <TAB> PATH <TAB> DESCRIPTION
//   option <TAB> PATH <TAB> NAMES <TAB> TAKES-VALUE (0|1) <TAB> CHOICES
//   positional <TAB> PATH <TAB> NAME
// PATH is the subcommand chain ("" for shadelab itself, "preset list");
// NAMES and CHOICES are separated by spaces (CHOICES from a {a,b,c} check).
void print_completion_listing(std::ostream& out, const CLI::App& app);
// The library presets' names, one a line (--completion-listing=presets).
void print_preset_names(std::ostream& out);

}  // namespace shadelab::cli
