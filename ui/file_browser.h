// A small file browser (ImGui has none): a folder's entries filtered by
// extension, a path field, folders to walk into, a file name to type.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shadelab::ui {

struct FileBrowser {
    std::filesystem::path directory;       // the folder listed
    std::string file_name;                 // the chosen or typed name
    std::vector<std::string> extensions;   // e.g. {".json"}; empty lists every file
    bool must_exist = true;                // open: true; save/export: false
    std::string error;                     // a folder that cannot be listed

    std::filesystem::path chosen() const { return directory / file_name; }
};

struct PanelContext;

// Draws the browser in the current window, `height` pixels tall. Returns a
// path when the user double-clicks a file or presses Enter in the name field.
// With a context, each entry's rectangle is placed as "entry NAME".
std::optional<std::filesystem::path> file_browser(FileBrowser& browser, float height, PanelContext* ctx = nullptr);

}  // namespace shadelab::ui
