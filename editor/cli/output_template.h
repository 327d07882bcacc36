// Output file names from a template such as "thumbs/{name}_{shading}.png".
//
// Placeholders are replaced by values that are each made a single, harmless
// path component (no '/', no "..", no control characters), and the expanded
// path must stay inside the folder the template writes to, so a preset's name
// can never direct a file elsewhere. docs/cli.md lists the placeholders.
#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

class TemplateError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The placeholders a template may use, in the order docs/cli.md lists them.
const std::vector<std::string_view>& template_placeholders();

class OutputTemplate {
public:
    // Parses `text`; `{{` and `}}` are literal braces. Throws TemplateError for
    // an unknown placeholder or an unbalanced brace.
    explicit OutputTemplate(std::string text);

    const std::string& text() const { return text_; }
    bool uses(std::string_view placeholder) const;
    bool has_placeholders() const;

    // The folder a template without --out-dir writes into: its literal text up
    // to the last '/' before the first placeholder ("thumbs" for
    // "thumbs/{name}.png", "" for "{name}.png").
    std::filesystem::path literal_folder() const;

    // `folder` / the template with every placeholder replaced, lexically
    // normalised. Throws TemplateError when the result would lie outside
    // `folder` or a placeholder has no value.
    std::filesystem::path expand_in(const std::map<std::string, std::string>& values,
                                    const std::filesystem::path& folder) const;
    // The template with every placeholder replaced, which must stay inside literal_folder().
    std::filesystem::path expand(const std::map<std::string, std::string>& values) const;

    // The same template with `_{frame}` inserted before the extension (for
    // numbered frames when the template has no {frame}).
    OutputTemplate with_frame_suffix() const;

private:
    std::filesystem::path expand_in(const std::map<std::string, std::string>& values,
                                    const std::filesystem::path& folder, bool join) const;
    struct Piece {
        bool placeholder = false;
        std::string text;  // literal text, or the placeholder's name
    };
    std::string text_;
    std::vector<Piece> pieces_;
};

// A value made safe as one path component: '/', '\\' and control characters
// become '_', "." and ".." and the empty string become "_", at most 200 bytes.
std::string sanitize_component(std::string_view value);

// True when `path`, lexically normalised, lies inside `folder` (also normalised).
bool path_is_inside(const std::filesystem::path& path, const std::filesystem::path& folder);

}  // namespace shadelab
