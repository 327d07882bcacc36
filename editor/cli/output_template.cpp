#include "editor/cli/output_template.h"

#include <algorithm>

namespace shadelab {

const std::vector<std::string_view>& template_placeholders() {
    static const std::vector<std::string_view> names{
        "name", "preset", "index", "frame", "shading", "specular_model", "viewer",
        "overflow", "mesh", "width", "height", "aov"};
    return names;
}

OutputTemplate::OutputTemplate(std::string text) : text_(std::move(text)) {
    std::string literal;
    for (std::size_t i = 0; i < text_.size(); ++i) {
        const char c = text_[i];
        if ((c == '{' || c == '}') && i + 1 < text_.size() && text_[i + 1] == c) {
            literal += c;
            ++i;
        } else if (c == '{') {
            const std::size_t close = text_.find('}', i);
            if (close == std::string::npos)
                throw TemplateError("output template \"" + text_ + "\": '{' without a closing '}' (write {{ for a brace)");
            const std::string name = text_.substr(i + 1, close - i - 1);
            const auto& known = template_placeholders();
            if (std::find(known.begin(), known.end(), name) == known.end()) {
                std::string list;
                for (std::string_view k : known) list += (list.empty() ? "{" : ", {") + std::string(k) + "}";
                throw TemplateError("output template \"" + text_ + "\": unknown placeholder {" + name + "} (known: " + list + ")");
            }
            if (!literal.empty()) pieces_.push_back({false, std::move(literal)});
            literal.clear();
            pieces_.push_back({true, name});
            i = close;
        } else if (c == '}') {
            throw TemplateError("output template \"" + text_ + "\": '}' without an opening '{' (write }} for a brace)");
        } else {
            literal += c;
        }
    }
    if (!literal.empty()) pieces_.push_back({false, std::move(literal)});
}

bool OutputTemplate::uses(std::string_view placeholder) const {
    return std::any_of(pieces_.begin(), pieces_.end(),
                       [&](const Piece& p) { return p.placeholder && p.text == placeholder; });
}

bool OutputTemplate::has_placeholders() const {
    return std::any_of(pieces_.begin(), pieces_.end(), [](const Piece& p) { return p.placeholder; });
}

std::filesystem::path OutputTemplate::literal_folder() const {
    std::string prefix;
    for (const Piece& p : pieces_) {
        if (p.placeholder) break;
        prefix += p.text;
    }
    if (!has_placeholders()) {
        // No placeholder: the folder is the file's own.
        return std::filesystem::path(prefix).parent_path();
    }
    const std::size_t slash = prefix.rfind('/');
    return slash == std::string::npos ? std::filesystem::path() : std::filesystem::path(prefix.substr(0, slash + 1));
}

std::filesystem::path OutputTemplate::expand(const std::map<std::string, std::string>& values) const {
    return expand_in(values, literal_folder(), false);
}

std::filesystem::path OutputTemplate::expand_in(const std::map<std::string, std::string>& values,
                                                const std::filesystem::path& folder) const {
    return expand_in(values, folder, true);
}

std::filesystem::path OutputTemplate::expand_in(const std::map<std::string, std::string>& values,
                                                const std::filesystem::path& folder, bool join) const {
    std::string text;
    for (const Piece& p : pieces_) {
        if (!p.placeholder) {
            text += p.text;
            continue;
        }
        auto it = values.find(p.text);
        if (it == values.end()) throw TemplateError("output template \"" + text_ + "\": {" + p.text + "} has no value here");
        text += sanitize_component(it->second);
    }
    if (text.empty()) throw TemplateError("output template \"" + text_ + "\": expands to an empty name");
    std::filesystem::path path(text);
    if (join && !folder.empty()) {
        if (path.is_absolute())
            throw TemplateError("output template \"" + text_ + "\": must be relative to the output folder " + folder.string());
        path = folder / path;
    }
    path = path.lexically_normal();
    if (!path_is_inside(path, folder))
        throw TemplateError("output template \"" + text_ + "\": " + path.string() + " lies outside the output folder " +
                            (folder.empty() ? std::string(".") : folder.string()));
    if (!path.has_filename()) throw TemplateError("output template \"" + text_ + "\": names a folder, not a file");
    return path;
}

OutputTemplate OutputTemplate::with_frame_suffix() const {
    const std::size_t slash = text_.rfind('/');
    const std::size_t dot = text_.rfind('.');
    const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
    std::string text = has_extension ? text_.substr(0, dot) + "_{frame}" + text_.substr(dot) : text_ + "_{frame}";
    return OutputTemplate(std::move(text));
}

std::string sanitize_component(std::string_view value) {
    std::string out;
    for (unsigned char c : value) out += (c == '/' || c == '\\' || c < 0x20 || c == 0x7f) ? '_' : static_cast<char>(c);
    if (out.size() > 200) {
        out.resize(200);
        // Do not leave half a UTF-8 sequence at the end.
        while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
        if (!out.empty() && (static_cast<unsigned char>(out.back()) & 0x80)) out.pop_back();
    }
    if (out.empty() || out == "." || out == "..") out.assign(1, '_');
    return out;
}

bool path_is_inside(const std::filesystem::path& path, const std::filesystem::path& folder) {
    const std::filesystem::path p = path.lexically_normal();
    const std::filesystem::path f = folder.empty() ? std::filesystem::path(".") : folder.lexically_normal();
    if (p.is_absolute() != f.is_absolute()) return false;
    const std::filesystem::path relative = p.lexically_relative(f);
    if (relative.empty() || relative == ".") return false;
    return *relative.begin() != "..";
}

}  // namespace shadelab
