#include "editor/session/autosave.h"

#include "core/formats/atomic_file.h"
#include "core/formats/bounded_read.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

namespace shadelab::editor {

namespace {

// A missing file is none; one that read_bounded refuses (too large, a device, a
// FIFO) is none too, with the reason in `problem`: the editor then offers nothing
// back rather than hang or run out of memory (docs/reliability.md).
std::optional<std::string> read_text(const std::filesystem::path& file, ReadBound bound, std::string* problem) {
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(file, ec))) return std::nullopt;
    try {
        return read_bounded(file, bound);
    } catch (const BoundedReadError& e) {
        if (problem && problem->empty()) *problem = e.what();
        return std::nullopt;
    }
}

// Writes `text` to `file` unless it is a device or a FIFO, which would be written
// in place and, for a FIFO without a reader, hold the editor up.
void write_regular(const std::filesystem::path& file, const std::string& text) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(file, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
        throw AtomicFileError(file, "is not a regular file: autosave is off");
    write_file_atomically(file, text);
}

}  // namespace

Autosave::Autosave(std::filesystem::path directory)
    : lock_(directory / "session.lock"), autosave_(directory / "autosave.json") {}

std::optional<std::string> Autosave::crashed_work(std::string* problem) const {
    const std::optional<std::string> lock = read_text(lock_, kSettingsRead, problem);
    if (!lock) return std::nullopt;  // the last session exited cleanly
    long pid = 0;
    try {
        pid = std::stol(*lock);
    } catch (const std::exception&) {
        pid = 0;
    }
    // Another editor that is still running owns the autosave: not a crash.
    if (pid > 0 && pid != getpid() && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM)) return std::nullopt;
    return read_text(autosave_, kPresetRead, problem);
}

void Autosave::begin_session() {
    std::error_code ec;
    std::filesystem::remove(autosave_, ec);
    write_regular(lock_, std::to_string(getpid()) + "\n");
}

void Autosave::save(const std::string& preset_text) { write_regular(autosave_, preset_text); }

void Autosave::end_session() {
    std::error_code ec;
    std::filesystem::remove(autosave_, ec);
    std::filesystem::remove(lock_, ec);
}

}  // namespace shadelab::editor
