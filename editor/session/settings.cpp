#include "editor/session/settings.h"

#include "core/formats/atomic_file.h"
#include "core/formats/bounded_read.h"
#include "core/library/preset_library.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace shadelab::editor {

namespace {

std::string trim(const std::string& s) {
    const auto begin = s.find_first_not_of(" \t\r");
    if (begin == std::string::npos) return {};
    return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

bool parse_int(const std::string& text, int min, int max, int& out) {
    try {
        std::size_t used = 0;
        const int v = std::stoi(text, &used);
        if (used != text.size() || v < min || v > max) return false;
        out = v;
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace

std::filesystem::path config_directory() {
    const std::filesystem::path dir = settings_dir();
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return dir;
}

Settings load_settings(const std::filesystem::path& file, std::vector<std::string>* problems) {
    Settings settings;
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(file, ec))) return settings;
    // Bounded, and never a device or a FIFO (docs/reliability.md): a bad settings
    // file leaves the defaults and says why, and never holds the editor up.
    std::string text;
    try {
        text = read_bounded(file, kSettingsRead);
    } catch (const BoundedReadError& e) {
        if (problems) problems->push_back(std::string(e.what()) + "; the editor starts with the default settings");
        return settings;
    }
    std::istringstream in(text);
    std::string line;
    int number = 0;
    const auto problem = [&](const std::string& what) {
        if (problems) problems->push_back(file.filename().string() + ":" + std::to_string(number) + ": " + what);
    };
    while (std::getline(in, line)) {
        ++number;
        line = trim(line);
        if (line.empty() || line[0] == '#') continue;
        const auto equals = line.find('=');
        if (equals == std::string::npos) {
            problem("expected key = value");
            continue;
        }
        const std::string key = trim(line.substr(0, equals)), value = trim(line.substr(equals + 1));
        if (key == "window_width") {
            if (!parse_int(value, 320, 16384, settings.window_width)) problem("window_width: expected 320..16384");
        } else if (key == "window_height") {
            if (!parse_int(value, 240, 16384, settings.window_height)) problem("window_height: expected 240..16384");
        } else if (key == "last_preset") {
            settings.last_preset = value;
        } else if (key == "wireframe") {
            if (value != "true" && value != "false") problem("wireframe: expected true or false");
            settings.wireframe = value == "true";
        } else if (key == "browse_directory") {
            settings.browse_directory = value;
        } else {
            problem("unknown key " + key);
        }
    }
    return settings;
}

void save_settings(const std::filesystem::path& file, const Settings& s) {
    // A device or a FIFO where the settings belong (read as the defaults, above) is
    // left alone: written in place, a FIFO would hold the editor's exit until a reader came.
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(file, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
        throw AtomicFileError(file, "is not a regular file: the settings are not saved");
    std::ostringstream out;
    out << "# Shadelab editor settings (written on exit)\n"
        << "window_width = " << s.window_width << "\n"
        << "window_height = " << s.window_height << "\n"
        << "last_preset = " << s.last_preset << "\n"
        << "wireframe = " << (s.wireframe ? "true" : "false") << "\n"
        << "browse_directory = " << s.browse_directory << "\n";
    write_file_atomically(file, out.str());
}

}  // namespace shadelab::editor
