// Command-line mistakes in the user's words: each error names the command
// ("shadelab render: ..."), and a mistyped subcommand or option gets the
// nearest real name ("did you mean --size?"). CLI11 reports neither.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace shadelab::cli {

// Levenshtein distance with adjacent transpositions ("shwo" -> "show" is 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is near enough to be a typo (at most
// one edit per three characters, and at least one); empty otherwise.
std::string nearest(std::string_view word, const std::vector<std::string>& candidates);

// The prefix of an error: "shadelab" and the subcommand `args` (argv without
// argv[0]) choose, "shadelab preset" for every `preset ...` command.
std::string command_path(const CLI::App& app, const std::vector<std::string>& args);

// The subcommand names of `args` that match none of `app`'s subcommands at the level
// where they stand: "shwo" in `preset shwo`. Empty if there is none.
std::string unknown_subcommand(const CLI::App& app, const std::vector<std::string>& args);

// The one-line message for `e`, raised while parsing `args`, without the prefix.
std::string parse_error_message(const CLI::App& app, const CLI::ParseError& e, const std::vector<std::string>& args);

// Prints `e` (help and --version as CLI11 does, on standard output; an error as
// "shadelab COMMAND: message" on standard error) and returns the exit code.
int report_parse_error(CLI::App& app, const CLI::ParseError& e, const std::vector<std::string>& args);

}  // namespace shadelab::cli
