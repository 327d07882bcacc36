// The editor's log: every error and notice, shown in the window and printed
// to standard error, so nothing that goes wrong is silent.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace shadelab::editor {

class Log {
public:
    enum class Level { info, error };
    struct Entry {
        Level level;
        std::string text;
        std::chrono::steady_clock::time_point time;
    };

    void info(std::string text) { add(Level::info, std::move(text)); }
    void error(std::string text) { add(Level::error, std::move(text)); }

    const std::vector<Entry>& entries() const { return entries_; }
    // The newest entry, if it is younger than `seconds` (the status bar shows it).
    const Entry* recent(double seconds) const;

private:
    void add(Level level, std::string text);
    std::vector<Entry> entries_;
};

}  // namespace shadelab::editor
