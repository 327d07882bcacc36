// Autosave and crash restore. While the editor runs, session.lock holds its
// process id and autosave.json the current work (written a moment after each
// change). A clean exit removes both; finding them at start, with the process
// gone, means the last session crashed, and the editor offers the work back.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace shadelab::editor {

class Autosave {
public:
    explicit Autosave(std::filesystem::path directory);

    // The work a crashed session left behind, as preset text, if any. Call
    // before begin_session(). The files are read with a bound (the lock as a
    // settings file, the work as a preset file); one refused (too large, a
    // device, a FIFO) is no work, with the reason in `problem`.
    std::optional<std::string> crashed_work(std::string* problem = nullptr) const;
    // Marks this process as the running session.
    void begin_session();
    // Stores the current work (atomically). Throws std::runtime_error.
    void save(const std::string& preset_text);
    // A clean exit: nothing left to restore.
    void end_session();

    const std::filesystem::path& file() const { return autosave_; }

    static constexpr double kDelaySeconds = 2.0;  // after the last change

private:
    std::filesystem::path lock_, autosave_;
};

}  // namespace shadelab::editor
