// Command-line overrides: their paths and values as text, and their
// application to a preset's JSON document before the loader reads it.
#include "core/formats/preset_overrides.h"

#include "core/formats/json_depth.h"
#include "core/formats/preset_io_json.h"
#include "core/model/fields.h"

#include <array>
#include <cctype>
#include <utility>

namespace shadelab {

using preset_json::Json;
using preset_json::pointer_token;
using preset_json::shown;

std::string expand_field_alias(std::string_view path) {
    if (const Field* field = find_field_alias(path)) return std::string(field->path);
    return std::string(path);
}

std::vector<FieldStep> parse_field_path(std::string_view path, const std::string& origin) {
    auto fail = [&](const std::string& reason) -> void { throw PresetError(origin + " " + std::string(path), "", reason); };
    std::vector<FieldStep> steps;
    std::size_t i = 0;
    bool expect_key = true;
    if (path.empty()) fail("empty field path");
    while (i < path.size()) {
        if (path[i] == '[') {
            const std::size_t close = path.find(']', i);
            if (close == std::string_view::npos) fail("'[' without a closing ']'");
            const std::string_view digits = path.substr(i + 1, close - i - 1);
            if (digits.empty() || digits.size() > 6)
                fail("expected an index in brackets, got [" + std::string(digits) + "]");
            std::size_t index = 0;
            for (char c : digits) {
                if (!std::isdigit(static_cast<unsigned char>(c)))
                    fail("expected an index in brackets, got [" + std::string(digits) + "]");
                index = index * 10 + static_cast<std::size_t>(c - '0');
            }
            if (steps.empty()) fail("a path starts with a field name, not an index");
            steps.push_back({"", index});
            i = close + 1;
            expect_key = false;
            continue;
        }
        if (path[i] == '.') {
            if (expect_key) fail("empty field name");
            ++i;
            expect_key = true;
            if (i == path.size()) fail("empty field name at the end");
            continue;
        }
        if (!expect_key) fail("expected '.' or '[' after " + field_path_text(steps));
        std::size_t end = i;
        while (end < path.size() && path[end] != '.' && path[end] != '[') {
            const unsigned char c = static_cast<unsigned char>(path[end]);
            if (!(std::isalnum(c) || c == '_' || c == '-'))
                fail("field names are letters, digits, '_' and '-', got '" + std::string(1, path[end]) + "'");
            ++end;
        }
        steps.push_back({std::string(path.substr(i, end - i)), std::nullopt});
        i = end;
        expect_key = false;
    }
    return steps;
}

std::string field_path_text(const std::vector<FieldStep>& steps) {
    std::string text;
    for (const FieldStep& s : steps) {
        if (s.index) {
            text += '[';
            text += std::to_string(*s.index);
            text += ']';
        } else {
            if (!text.empty()) text += '.';
            text += s.key;
        }
    }
    return text;
}

std::vector<std::string> split_top_level(std::string_view text, char separator) {
    std::vector<std::string> parts;
    std::string current;
    int depth = 0;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            current += c;
            if (c == '\\' && i + 1 < text.size()) current += text[++i];
            else if (c == '"') quoted = false;
            continue;
        }
        if (c == '"') quoted = true;
        else if (c == '[' || c == '{') ++depth;
        else if ((c == ']' || c == '}') && depth > 0) --depth;
        else if (c == separator && depth == 0) {
            parts.push_back(std::move(current));
            current.clear();
            continue;
        }
        current += c;
    }
    parts.push_back(std::move(current));
    return parts;
}

namespace {

std::string describe(const Json& value) {
    if (value.is_object()) return "an object";
    if (value.is_array()) return "an array of " + std::to_string(value.size());
    if (value.is_string()) return "a string";
    if (value.is_boolean()) return "true or false";
    if (value.is_null()) return "null";
    return "a number";
}

// The override's JSON pointer: /scene/lights/0/position.
std::string override_pointer(const PresetOverride& o) {
    std::string pointer;
    for (const FieldStep& s : o.steps) {
        pointer += '/';  // appended apart: g++ 12 warns (-Wrestrict, a false positive) on "/" + string here
        pointer += s.index ? std::to_string(*s.index) : pointer_token(s.key);
    }
    return pointer;
}

// True when one of two paths is the other or lies inside it ("a.b" and "a.b[1]").
bool paths_overlap(const std::string& a, const std::string& b, std::string_view separators) {
    const std::string& shorter = a.size() <= b.size() ? a : b;
    const std::string& longer = a.size() <= b.size() ? b : a;
    if (longer.compare(0, shorter.size(), shorter) != 0) return false;
    return longer.size() == shorter.size() || separators.find(longer[shorter.size()]) != std::string_view::npos;
}

void apply_override(Json& root, const PresetOverride& o, const Json& defaults, const std::string& source) {
    auto fail = [&](const std::string& reason) { throw PresetError(source, o.origin + " " + o.path, reason); };
    const Json value = Json::parse(o.value);
    Json* node = &root;
    const Json* fallback = &defaults;  // the same place in a preset with every default written out
    std::vector<FieldStep> walked;
    for (std::size_t i = 0; i < o.steps.size(); ++i) {
        const FieldStep& step = o.steps[i];
        const bool last = i + 1 == o.steps.size();
        const std::string here = walked.empty() ? std::string("the preset") : field_path_text(walked);
        if (!step.index) {
            if (!node->is_object()) fail(here + " is " + describe(*node) + ", not an object");
            const Json* child_fallback = nullptr;
            if (fallback && fallback->is_object())
                if (auto it = fallback->find(step.key); it != fallback->end()) child_fallback = &*it;
            if (last) {
                (*node)[step.key] = value;
                return;
            }
            // A missing object is created empty (its fields default anyway); a
            // missing list starts as the default one, so lights[0] is the default key light.
            if (!node->contains(step.key))
                (*node)[step.key] = child_fallback && child_fallback->is_array() ? *child_fallback : Json::object();
            node = &(*node)[step.key];
            fallback = child_fallback;
        } else {
            if (!node->is_array()) fail(here + " is " + describe(*node) + ", not an array");
            const std::size_t index = *step.index, count = node->size();
            if (index > count) {
                if (here == "scene.lights")
                    fail("no light " + std::to_string(index) + " (the preset has " + std::to_string(count) + ")");
                fail("no element " + std::to_string(index) + " (" + here + " has " + std::to_string(count) + ")");
            }
            fallback = fallback && fallback->is_array() && index < fallback->size() ? &(*fallback)[index] : nullptr;
            if (index == count) node->push_back(last ? value : Json::object());  // [count] appends
            else if (last) (*node)[index] = value;
            if (last) return;
            node = &(*node)[index];
        }
        walked.push_back(step);
    }
}

}  // namespace

PresetOverride make_override(std::string_view path, std::string_view value, const std::string& origin) {
    PresetOverride o;
    o.origin = origin;
    o.path = expand_field_alias(path);
    o.steps = parse_field_path(o.path, origin);
    o.path = field_path_text(o.steps);
    // A message quotes at most 80 characters of the value (docs/reliability.md).
    const std::string quoted_value = value.size() > 80 ? std::string(value.substr(0, 77)) + "..." : std::string(value);
    const std::string shown_text = origin + " " + std::string(path) + "=" + quoted_value;
    if (value.empty()) throw PresetError(shown_text, "", "no value after '='");
    if (json_too_deep(value))
        throw PresetError(shown_text, "", "the value is nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    try {
        o.value = Json::parse(value.begin(), value.end()).dump();
    } catch (const Json::exception& e) {
        // A bare word (flat, blinn-phong) is a string; text that looks like
        // JSON but is not (a number, a list, an object, a quoted string) is an error.
        const char first = value.front();
        if (std::string_view("[{\"-+.0123456789").find(first) != std::string_view::npos) {
            std::string reason = e.what();
            if (auto dash = reason.find(" - "); dash != std::string::npos) reason = reason.substr(dash + 3);
            throw PresetError(shown_text, "", "the value is not valid JSON: " + reason);
        }
        try {
            o.value = Json(std::string(value)).dump();
        } catch (const Json::type_error&) {  // a JSON string must be UTF-8 (a Latin-1 terminal, a stray byte)
            throw PresetError(shown_text, "", "the value is not valid UTF-8 text");
        }
    }
    return o;
}

PresetOverride parse_override(std::string_view text, const std::string& origin) {
    const std::size_t equals = text.find('=');
    if (equals == std::string_view::npos)
        throw PresetError(origin + " " + std::string(text), "", "expected PATH=VALUE, e.g. material.shininess=100");
    return make_override(text.substr(0, equals), text.substr(equals + 1), origin);
}

Preset parse_preset(std::string_view text, const std::string& source, const PresetEdits& edits,
                    std::vector<std::string>* warnings) {
    Json root = preset_json::parse_document(text, source);
    if (edits.scene || !edits.overrides.empty()) {
        if (!root.is_object()) throw PresetError(source, "", "expected an object, got " + shown(root));
        if (edits.scene) {
            Preset rig;
            rig.scene = *edits.scene;
            root["scene"] = Json::parse(format_preset(rig))["scene"];
        }
        Preset all_defaults;
        all_defaults.material = Material{};
        all_defaults.scene = Scene{};
        const Json defaults = Json::parse(format_preset(all_defaults));
        for (const PresetOverride& o : edits.overrides) apply_override(root, o, defaults, source);
    }
    std::vector<std::string> local_warnings;
    Preset preset;
    try {
        preset = preset_json::read_document(root, source, &local_warnings);
    } catch (const PresetError& e) {
        // An error in an overridden field is the override's: say so.
        for (auto o = edits.overrides.rbegin(); o != edits.overrides.rend(); ++o)
            if (!e.field().empty() && paths_overlap(e.field(), o->path, ".["))
                throw PresetError(e.source(), o->origin + " " + e.field(), e.reason());
        throw;
    }
    for (const PresetOverride& o : edits.overrides) {
        const std::string pointer = override_pointer(o);
        for (const auto& unknown : preset.unknown_fields)
            if (paths_overlap(unknown.first, pointer, "/"))
                throw PresetError(source, o.origin + " " + o.path, "no such field in the preset format");
    }
    if (warnings) warnings->insert(warnings->end(), local_warnings.begin(), local_warnings.end());
    return preset;
}

Preset load_preset(const std::filesystem::path& path, const PresetEdits& edits, std::vector<std::string>* warnings) {
    return parse_preset(read_preset_text(path), path.string(), edits, warnings);
}

}  // namespace shadelab
