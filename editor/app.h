// The editor: a GLFW window with an OpenGL 3 context, Dear ImGui, the panels,
// and the loop that sleeps on events while nothing changes.
#pragma once

#include <filesystem>
#include <string>

namespace shadelab::editor {

struct AppOptions {
    std::filesystem::path preset;      // --preset FILE or FILE: a preset or a glTF asset to open (else the last preset)
    std::filesystem::path screenshot;  // --screenshot OUT.png: save the window and exit
    int frames = 0;                    // --frames N: frames to draw before the screenshot
    // Test hooks: the preview texture's pixels, and each widget's rectangle,
    // written at the screenshot (no effect without --screenshot).
    std::filesystem::path dump_preview;
    std::filesystem::path dump_layout;
    int window_width = 0, window_height = 0;  // --size WxH; 0: the saved size
    std::string view = "combined";  // --view NAME: what the preview shows at start (view_name, core/render/term_view.h)
    bool histogram = false;         // --histogram: show the histogram at start
    std::filesystem::path frame_log;  // --frame-log FILE: a line per drawn frame (editor/frame_log.h)
};

// Runs the editor until the user quits. Returns the process exit code
// (1 when no window can be opened, e.g. without a display).
int run_editor(const AppOptions& options);

}  // namespace shadelab::editor
