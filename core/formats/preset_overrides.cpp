// The text side of command-line overrides: paths and lists. Applying them to
// the JSON document lives in preset_io.cpp, the one file that knows JSON.
#include "core/formats/preset_overrides.h"

#include <array>
#include <cctype>
#include <utility>

namespace shadelab {

std::string expand_field_alias(std::string_view path) {
    static constexpr std::array<std::pair<std::string_view, std::string_view>, 16> aliases{{
        {"shading", "scene.render.shading"},
        {"specular_model", "scene.render.specular_model"},
        {"viewer", "scene.render.viewer"},
        {"overflow", "scene.render.overflow"},
        {"perspective_correct", "scene.render.perspective_correct"},
        {"width", "scene.render.width"},
        {"height", "scene.render.height"},
        {"background", "scene.render.background"},
        {"mesh", "scene.mesh.shape"},
        {"shape", "scene.mesh.shape"},
        {"ambient", "scene.ambient"},
        {"fov_y", "scene.camera.fov_y"},
        {"ka", "material.ka"},
        {"kd", "material.kd"},
        {"ks", "material.ks"},
        {"shininess", "material.shininess"},
    }};
    for (const auto& [alias, full] : aliases)
        if (alias == path) return std::string(full);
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

}  // namespace shadelab
