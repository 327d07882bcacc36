// Helpers of the e2e tests: the real editor in its own X server (xvfb-run),
// driven by xdotool, widgets found with --dump-layout.
#pragma once

#include "cli/run.h"

#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

namespace shadelab::e2e {

inline bool have(const char* tool) {
    const std::string command = std::string("command -v ") + tool + " > /dev/null 2>&1";
    return std::system(command.c_str()) == 0;
}

// Runs `script` with sh inside a fresh X server (xvfb-run, 1280x800x24),
// with a private XDG_CONFIG_HOME. Returns the exit code.
inline int run_in_xvfb(const TempDir& dir, const std::string& script) {
    // Under ASan, Mesa's llvmpipe driver (dlopen'ed, unloaded at exit) leaves
    // allocations LeakSanitizer cannot attribute to any module; the editor's own
    // code runs under the leak checker in ui_tests and session_tests.
    const std::string path = dir.write("script.sh", "set -e\nexport XDG_CONFIG_HOME='" + dir.path("config") +
                                                        "'\nexport ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\"\n"
                                                        "SHADELAB='" SHADELAB_EXE "'\n" + script);
    const std::string command = "xvfb-run -a -s '-screen 0 1280x800x24' sh '" + path + "' > '" + dir.path("log") + "' 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

struct Rect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// --dump-layout: "label<TAB>x0 y0 x1 y1" per widget, "preview_image x0 y0 x1 y1".
inline std::map<std::string, Rect> read_layout(const std::string& file) {
    std::map<std::string, Rect> rects;
    std::istringstream in(read_file(file));
    std::string line;
    while (std::getline(in, line)) {
        const auto split = line.find_first_of("\t ");
        if (split == std::string::npos) continue;
        Rect r;
        std::istringstream(line.substr(split + 1)) >> r.x0 >> r.y0 >> r.x1 >> r.y1;
        rects.emplace(line.substr(0, split), r);
    }
    return rects;
}

// Script lines: start the editor on `preset` (and `options`, shell words) in
// the background ($pid), wait for its window, park the mouse off the preview
// so nothing is hovered.
inline std::string start_editor(const std::string& preset, const std::string& options = "") {
    return "\"$SHADELAB\" --preset '" + preset + "' --size 1280x800 " + options + " &\n"
           "pid=$!\n"
           "xdotool search --sync --name Shadelab > /dev/null\n"
           "sleep 1.5\n"
           "xdotool mousemove 5 790\n"
           "sleep 0.5\n";
}

// Script lines: press `keys` (e.g. "ctrl+q") and hold them for a tenth of a
// second, as a hand does: ImGui 1.86 sees a key only if it is down at a frame.
inline std::string press(const std::string& keys) {
    std::string down, up;
    for (std::size_t start = 0;;) {
        const std::size_t plus = keys.find('+', start);
        const std::string key = keys.substr(start, plus - start);
        down += " keydown " + key;
        up = " keyup " + key + up;
        if (plus == std::string::npos) break;
        start = plus + 1;
    }
    return "xdotool" + down + " sleep 0.15" + up + "\n";
}

// Script lines: press at (x, y), drag 150 pixels right in 10 steps, release.
inline std::string drag_right(int x, int y) {
    std::ostringstream script;
    script << "xdotool mousemove " << x << " " << y << " mousedown 1\nsleep 0.2\n";
    for (int step = 1; step <= 10; ++step) script << "xdotool mousemove " << x + 15 * step << " " << y << "\nsleep 0.05\n";
    script << "xdotool mouseup 1\nxdotool mousemove 5 790\n";
    return script.str();
}

}  // namespace shadelab::e2e
