// --frame-log FILE: one line per drawn frame, so that "frames from an edit to
// its image on screen" can be read off a real session (tests/e2e,
// bench/editor_drag_latency.sh). docs/editor.md describes the columns.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace shadelab::editor {

struct FrameRecord {
    int frame = 0;               // frames drawn before this one
    double time_ms = 0.0;        // since the editor started
    std::uint64_t submitted = 0; // the newest render request's serial, after this frame's submit
    bool interactive = false;    // that request was made while a widget was held (a drag)
    std::uint64_t shown = 0;     // the serial of the image this frame shows (0: none yet)
    bool coarse = false;         // of the shown image
    int width = 0, height = 0;   // of the shown image
    double render_ms = 0.0;      // what the worker took to render the shown image
};

// The line of one frame: its fields in the order above, separated by spaces.
std::string format_frame(const FrameRecord& record);

class FrameLog {
public:
    // Creates (truncates) `path` and writes the header line; throws
    // std::runtime_error naming the file when it cannot.
    explicit FrameLog(const std::filesystem::path& path);
    // Each line is flushed: the log is whole even when the editor is killed.
    void write(const FrameRecord& record);

private:
    std::filesystem::path path_;
    std::ofstream out_;
};

}  // namespace shadelab::editor
