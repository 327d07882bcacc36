// The headless subcommands of `shadelab`. Each add_*_command adds its
// subcommand to `app`; when the user chooses it, parsing runs it and stores
// its exit code in `exit_code`.
#pragma once

#include <CLI/CLI.hpp>

namespace shadelab::cli {

// Exit codes of every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // something other than the input went wrong
inline constexpr int kExitBadInput = 2;  // bad usage or bad input

void add_render_command(CLI::App& app, int& exit_code);
void add_preset_command(CLI::App& app, int& exit_code);
void add_import_command(CLI::App& app, int& exit_code);
void add_export_command(CLI::App& app, int& exit_code);
void add_export_mtl_command(CLI::App& app, int& exit_code);

}  // namespace shadelab::cli
