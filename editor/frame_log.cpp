#include "editor/frame_log.h"

#include <cstdio>
#include <stdexcept>

namespace shadelab::editor {

std::string format_frame(const FrameRecord& r) {
    char line[160];
    std::snprintf(line, sizeof line, "%d %.3f %llu %d %llu %d %d %d %.3f", r.frame, r.time_ms,
                  static_cast<unsigned long long>(r.submitted), r.interactive ? 1 : 0, static_cast<unsigned long long>(r.shown),
                  r.coarse ? 1 : 0, r.width, r.height, r.render_ms);
    return line;
}

FrameLog::FrameLog(const std::filesystem::path& path) : path_(path), out_(path, std::ios::trunc) {
    out_ << "# frame time_ms submitted interactive shown coarse width height render_ms\n" << std::flush;
    if (!out_) throw std::runtime_error(path_.string() + ": cannot write the frame log");
}

void FrameLog::write(const FrameRecord& record) {
    out_ << format_frame(record) << '\n' << std::flush;
    if (!out_) throw std::runtime_error(path_.string() + ": cannot write the frame log");
}

}  // namespace shadelab::editor
