// What the editor remembers between runs, in $XDG_CONFIG_HOME/shadelab
// (default ~/.config/shadelab): settings.ini (this struct), imgui.ini (the
// panel layout, written by ImGui), and the autosave of the current work.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::editor {

struct Settings {
    int window_width = 1280;       // the window's size at the last exit
    int window_height = 800;
    std::string last_preset;       // the preset file open at the last exit
    bool wireframe = false;        // the preview's wireframe overlay
    std::string browse_directory;  // where the file browser opened last
    bool operator==(const Settings&) const = default;
};

// $XDG_CONFIG_HOME/shadelab, or ~/.config/shadelab; created when missing.
std::filesystem::path config_directory();

// Reads `key = value` lines; unknown keys and bad values are reported in
// `problems` and skipped, a missing file gives the defaults.
Settings load_settings(const std::filesystem::path& file, std::vector<std::string>* problems = nullptr);
// Writes atomically (core/formats/atomic_file.h). Throws AtomicFileError.
void save_settings(const std::filesystem::path& file, const Settings& settings);

}  // namespace shadelab::editor
