// The preset format's entry points: text to document, files to text, and the
// problems of a preset. Reading the document is preset_io_read.cpp, writing
// it preset_io_write.cpp, command-line edits preset_overrides.cpp.
#include "core/formats/preset_io.h"

#include "core/formats/bounded_read.h"
#include "core/formats/json_depth.h"
#include "core/formats/preset_io_json.h"

#include <algorithm>

namespace shadelab {

PresetError::PresetError(std::string source, std::string field, std::string reason)
    : std::runtime_error(source + ": " + (field.empty() ? "" : field + ": ") + reason),
      source_(std::move(source)), field_(std::move(field)), reason_(std::move(reason)) {}

namespace preset_json {

namespace {

// The compact dump of `value`, stopped once `out` holds more than `budget`
// bytes: a message never serialises a whole large value.
// The first bytes of `s`, cut at a UTF-8 character boundary so that it dumps.
std::string head(const std::string& s, std::size_t budget) {
    if (s.size() <= budget) return s;
    std::size_t cut = budget;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    return s.substr(0, cut);
}

void dump_limited(const Json& value, std::string& out, std::size_t budget) {
    if (out.size() > budget) return;
    if (value.is_string()) {
        out += Json(head(value.get_ref<const std::string&>(), budget)).dump();
    } else if (value.is_array()) {
        out += '[';
        bool first = true;
        for (const Json& item : value) {
            if (out.size() > budget) return;
            if (!first) out += ',';
            first = false;
            dump_limited(item, out, budget);
        }
        out += ']';
    } else if (value.is_object()) {
        out += '{';
        bool first = true;
        for (const auto& [key, item] : value.items()) {
            if (out.size() > budget) return;
            if (!first) out += ',';
            first = false;
            out += Json(head(key, budget)).dump() + ':';
            dump_limited(item, out, budget);
        }
        out += '}';
    } else {
        out += value.dump();
    }
}

}  // namespace

std::string shown(const Json& value) {
    constexpr std::size_t kShown = 40;
    std::string text;
    dump_limited(value, text, kShown);
    if (text.size() > kShown) text = text.substr(0, kShown - 3) + "...";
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

// nlohmann's reasons quote the offending token ("last read: '1000...'"),
// however long: at most about 80 characters of it (docs/reliability.md).
std::string cut(std::string reason) {
    constexpr std::size_t kReason = 120;
    if (reason.size() > kReason) reason = reason.substr(0, kReason - 3) + "...";
    return reason;
}

}  // namespace

Json parse_document(std::string_view text, const std::string& source) {
    // Before the parser: nlohmann's dump and comparisons recurse per level.
    if (const auto deep = json_too_deep(text))
        throw PresetError(source, "", text_position(text, *deep) + ": invalid JSON: nested deeper than " +
                                          std::to_string(kMaxJsonDepth) + " levels (docs/reliability.md)");
    Json root;
    try {
        root = Json::parse(text.begin(), text.end());
    } catch (const Json::parse_error& e) {
        // nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, column 2:
        // syntax error while parsing value - <reason>": keep only the reason.
        std::string reason = e.what();
        if (auto colon = reason.find(": "); colon != std::string::npos) reason = reason.substr(colon + 2);
        if (auto dash = reason.find(" - "); dash != std::string::npos) reason = reason.substr(dash + 3);
        throw PresetError(source, "", text_position(text, e.byte == 0 ? 0 : e.byte - 1) + ": invalid JSON: " + cut(reason));
    } catch (const Json::exception& e) {  // e.g. a number too large for a double
        std::string reason = e.what();
        if (auto bracket = reason.find("] "); bracket != std::string::npos) reason = reason.substr(bracket + 2);
        throw PresetError(source, "", "invalid JSON: " + cut(reason));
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
    try {
        return read_bounded(path, kPresetRead);
    } catch (const BoundedReadError& e) {
        throw PresetError(e.source(), "", e.reason());
    }
}

Preset load_preset(const std::filesystem::path& path, std::vector<std::string>* warnings) {
    return parse_preset(read_preset_text(path), path.string(), warnings);
}

}  // namespace shadelab
