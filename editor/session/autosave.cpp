#include "editor/session/autosave.h"

#include "core/formats/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>

namespace shadelab::editor {

namespace {

std::optional<std::string> read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace

Autosave::Autosave(std::filesystem::path directory)
    : lock_(directory / "session.lock"), autosave_(directory / "autosave.json") {}

std::optional<std::string> Autosave::crashed_work() const {
    const std::optional<std::string> lock = read_text(lock_);
    if (!lock) return std::nullopt;  // the last session exited cleanly
    long pid = 0;
    try {
        pid = std::stol(*lock);
    } catch (const std::exception&) {
        pid = 0;
    }
    // Another editor that is still running owns the autosave: not a crash.
    if (pid > 0 && pid != getpid() && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM)) return std::nullopt;
    return read_text(autosave_);
}

void Autosave::begin_session() {
    std::error_code ec;
    std::filesystem::remove(autosave_, ec);
    write_file_atomically(lock_, std::to_string(getpid()) + "\n");
}

void Autosave::save(const std::string& preset_text) { write_file_atomically(autosave_, preset_text); }

void Autosave::end_session() {
    std::error_code ec;
    std::filesystem::remove(autosave_, ec);
    std::filesystem::remove(lock_, ec);
}

}  // namespace shadelab::editor
