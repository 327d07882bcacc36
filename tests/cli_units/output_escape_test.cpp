// Issue 8, "Files": whatever the template and whatever the values, an expanded
// output name either is refused (TemplateError) or lies inside the folder.
// The check here is independent of path_is_inside: the expanded path's own
// components, read one by one, must start with the folder's and go on with
// plain names only (no "..", no ".", no root).
#include "editor/cli/output_template.h"

#include <gtest/gtest.h>

#include <random>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> components(const fs::path& path) {
    std::vector<std::string> parts;
    for (const fs::path& p : path) {
        const std::string part = p.string();
        if (part.empty()) continue;
        // "//" is the root too (POSIX leaves a leading "//" to the system; Linux reads it as "/").
        parts.push_back(part.find_first_not_of('/') == std::string::npos ? std::string("/") : part);
    }
    return parts;
}

// True when `path` is `folder` followed by one or more plain names.
bool plainly_inside(const fs::path& path, const fs::path& folder) {
    const std::vector<std::string> p = components(path);
    std::vector<std::string> f = components(folder);
    if (f == std::vector<std::string>{"."}) f.clear();  // the current folder: names straight in it
    if (p.size() <= f.size()) return false;
    for (std::size_t i = 0; i < f.size(); ++i)
        if (p[i] != f[i]) return false;
    for (std::size_t i = f.size(); i < p.size(); ++i)
        if (p[i] == ".." || p[i] == "." || p[i] == "/" || p[i].find('/') != std::string::npos) return false;
    return true;
}

TEST(OutputEscape, RandomTemplatesAndHostileValuesStayInside) {
    const std::vector<std::string> pieces{"{name}", "{preset}", "{index}", "{shading}", "../", "..", "/", "./", ".", "a",
                                          "b/", "x.png", ".png", "{{", "}}", "\\", "..\\", "//", "/etc/"};
    const std::vector<std::string> values{"../../x", "..", ".", "", "/etc/passwd", "a/../../b", "..\\..", "\n..", "/",
                                          "x/", "ok", std::string(250, '.'), "\xc3\xa9/..", "//..//.."};
    const std::vector<fs::path> folders{"out", "out/sub/", "/tmp/shadelab-out", "."};
    std::mt19937 random(8);
    int refused = 0, expanded = 0;
    for (int round = 0; round < 20000; ++round) {
        std::string text;
        const int count = 1 + static_cast<int>(random() % 6);
        for (int i = 0; i < count; ++i) text += pieces[random() % pieces.size()];
        std::map<std::string, std::string> v;
        for (const char* key : {"name", "preset", "index", "shading"}) v[key] = values[random() % values.size()];
        const fs::path& folder = folders[random() % folders.size()];
        std::optional<OutputTemplate> pattern;
        try {
            pattern.emplace(text);
        } catch (const TemplateError&) {
            continue;  // an unbalanced brace
        }
        try {
            const fs::path in_folder = pattern->expand_in(v, folder);
            EXPECT_TRUE(plainly_inside(in_folder, folder.lexically_normal())) << text << " in " << folder << " -> " << in_folder;
            ++expanded;
        } catch (const TemplateError&) {
            ++refused;
        }
        try {
            // Without --out-dir the template's own literal folder is the limit.
            const fs::path own = pattern->expand(v);
            const fs::path limit = pattern->literal_folder().lexically_normal();
            EXPECT_TRUE(plainly_inside(own, limit.empty() ? fs::path() : limit)) << text << " -> " << own;
            ++expanded;
        } catch (const TemplateError&) {
            ++refused;
        }
    }
    // Both outcomes happen often: the test really exercises both.
    EXPECT_GT(refused, 1000);
    EXPECT_GT(expanded, 1000);
}

TEST(OutputEscape, PlaceholderValuesBecomeOneComponent) {
    const OutputTemplate pattern("{preset}.png");
    for (const std::string name : {"../../x", "/etc/passwd", "a/b/c", "..", "\\..\\..\\x", "x\0y"}) {
        const fs::path p = pattern.expand_in({{"preset", name}}, "out");
        EXPECT_EQ(components(p).size(), 2u) << name << " -> " << p;
        EXPECT_EQ(p.parent_path(), "out") << name << " -> " << p;
    }
}

}  // namespace
}  // namespace shadelab
