// The preset format's entry points: text to document, files to text, and the
// problems of a preset. Reading the document is preset_io_read.cpp, writing
// it preset_io_write.cpp, command-line edits preset_overrides.cpp.
#include "core/formats/preset_io.h"

#include "core/formats/preset_io_json.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace shadelab {

PresetError::PresetError(std::string source, std::string field, std::string reason)
    : std::runtime_error(source + ": " + (field.empty() ? "" : field + ": ") + reason),
      source_(std::move(source)), field_(std::move(field)), reason_(std::move(reason)) {}

namespace preset_json {

std::string shown(const Json& value) {
    std::string text = value.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return text;
}

std::string pointer_token(const std::string& key) {
    std::string token;
    for (char c : key) {
        if (c == '~') token += "~0";
        else if (c == '/') token += "~1";
        else token += c;
    }
    return token;
}

namespace {


// "line L, column C" of a byte offset, for JSON syntax errors.
std::string text_position(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

Json parse_document(std::string_view text, const std::string& source) {
    Json root;
    try {
        root = Json::parse(text.begin(), text.end());
    } catch (const Json::parse_error& e) {
        // nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, column 2:
        // syntax error while parsing value - <reason>": keep only the reason.
        std::string reason = e.what();
        if (auto colon = reason.find(": "); colon != std::string::npos) reason = reason.substr(colon + 2);
        if (auto dash = reason.find(" - "); dash != std::string::npos) reason = reason.substr(dash + 3);
        throw PresetError(source, "", text_position(text, e.byte == 0 ? 0 : e.byte - 1) + ": invalid JSON: " + reason);
    } catch (const Json::exception& e) {  // e.g. a number too large for a double
        std::string reason = e.what();
        if (auto bracket = reason.find("] "); bracket != std::string::npos) reason = reason.substr(bracket + 2);
        throw PresetError(source, "", "invalid JSON: " + reason);
    }
    return root;
}

}  // namespace preset_json

using preset_json::parse_document;
using preset_json::read_document;

Preset parse_preset(std::string_view text, const std::string& source, std::vector<std::string>* warnings) {
    return read_document(parse_document(text, source), source, warnings);
}

std::vector<PresetError> preset_problems(std::string_view text, const std::string& source,
                                         std::vector<std::string>* warnings) {
    std::vector<PresetError> problems;
    try {
        read_document(parse_document(text, source), source, warnings, &problems);
    } catch (const PresetError& e) {  // the text is no JSON, or no preset of this format at all
        problems.push_back(e);
    }
    return problems;
}

std::string read_preset_text(const std::filesystem::path& path) {
    const std::string source = path.string();
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw PresetError(source, "", "is a directory, not a preset file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw PresetError(source, "", "cannot open the file (missing or unreadable)");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw PresetError(source, "", "read error");
    return text.str();
}

Preset load_preset(const std::filesystem::path& path, std::vector<std::string>* warnings) {
    return parse_preset(read_preset_text(path), path.string(), warnings);
}

}  // namespace shadelab
