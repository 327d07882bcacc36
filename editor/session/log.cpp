#include "editor/session/log.h"

#include <iostream>

namespace shadelab::editor {

void Log::add(Level level, std::string text) {
    std::cerr << "shadelab: " << (level == Level::error ? "error: " : "") << text << "\n";
    entries_.push_back({level, std::move(text), std::chrono::steady_clock::now()});
    if (entries_.size() > 500) entries_.erase(entries_.begin());
}

const Log::Entry* Log::recent(double seconds) const {
    if (entries_.empty()) return nullptr;
    const Entry& last = entries_.back();
    const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - last.time).count();
    return age <= seconds ? &last : nullptr;
}

}  // namespace shadelab::editor
