// Issue 8, "Files": output templates and preset names can never write outside
// the chosen folder. Every case runs the real `shadelab render` inside a fresh
// folder tree, then compares the whole tree before and after: every new file
// must lie inside the output folder, whatever the template or the preset's name.
#include "cli/run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

// Every file under `root`, as paths relative to it.
std::set<std::string> files_under(const fs::path& root) {
    std::set<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root))
        if (!entry.is_directory()) files.insert(entry.path().lexically_relative(root).string());
    return files;
}

std::string preset_named(const std::string& name) {
    std::string quoted;
    for (char c : name) {
        if (c == '"' || c == '\\') quoted += '\\';
        if (c == '\n') quoted += "\\n";
        else quoted += c;
    }
    return R"({"shadelab": 1, "name": ")" + quoted + R"(", "scene": {"render": {"width": 2, "height": 2}}})";
}

struct Case {
    std::string what;
    std::vector<std::string> args;  // after "render"; {root} is replaced by the tree's root
    std::string input;              // standard input, for an input of "-"
    bool writes;                    // true: exit 0 with one file inside the output folder; false: refused with exit 2
};

TEST(OutputEscape, TemplatesAndPresetNamesNeverWriteOutsideTheChosenFolder) {
    TempDir dir;
    const fs::path root = dir.path("tree");
    const fs::path out = root / "a" / "b" / "out";  // "../../x" from out lands in the tree: the snapshot sees it
    const std::string r = root.string();
    const std::vector<std::string> hostile_names{"../../x", "../../../../../../../../tmp/x", r + "/a/abs",
                                                 "..", ".", "a/../../b", "..\\..\\w", "x\n../../y", ""};
    std::vector<Case> cases{
        {"a template climbing out of --out-dir", {"{root}/in/plain.json", "--out-dir", out.string(), "-o", "../{name}.png"}, "", false},
        {"a template climbing out twice", {"{root}/in/plain.json", "--out-dir", out.string(), "-o", "x/../../../{name}.png"}, "", false},
        {"an absolute template with --out-dir", {"{root}/in/plain.json", "--out-dir", out.string(), "-o", r + "/a/{name}.png"}, "", false},
        {"literal .. after a placeholder", {"{root}/in/plain.json", "-o", out.string() + "/{name}/../../{name}.png"}, "", false},
        {"a template into a sibling folder", {"{root}/in/plain.json", "--out-dir", out.string(), "-o", "./../out2/{name}.png"}, "", false},
    };
    for (const std::string& name : hostile_names) {
        cases.push_back({"preset named \"" + name + "\" in {preset}, --out-dir",
                         {"-", "--out-dir", out.string(), "-o", "{preset}.png"}, preset_named(name), true});
        cases.push_back({"preset named \"" + name + "\" in {preset}, no --out-dir",
                         {"-", "-o", out.string() + "/{preset}.png"}, preset_named(name), true});
        cases.push_back({"preset named \"" + name + "\" from standard input in {name}",
                         {"-", "-o", out.string() + "/{name}_{preset}.png"}, preset_named(name), true});
    }

    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        fs::remove_all(root);
        fs::create_directories(out);
        fs::create_directories(root / "in");
        std::ofstream(root / "in" / "plain.json") << preset_named("plain");
        const std::set<std::string> before = files_under(root);

        std::vector<std::string> args{"render", "-q"};
        for (std::string a : c.args) {
            if (const auto at = a.find("{root}"); at != std::string::npos) a.replace(at, 6, r);
            args.push_back(a);
        }
        const CommandResult result = run_shadelab(args, c.input);

        std::vector<std::string> added;
        for (const std::string& f : files_under(root))
            if (!before.count(f)) added.push_back(f);
        const std::string inside = out.lexically_relative(root).string() + "/";
        for (const std::string& f : added) {
            EXPECT_EQ(f.rfind(inside, 0), 0u) << "written outside " << out << ": " << f;
            EXPECT_EQ(std::count(f.begin(), f.end(), '/'), std::count(inside.begin(), inside.end(), '/'))
                << "not straight inside the output folder: " << f;
        }
        if (c.writes) {
            EXPECT_EQ(result.exit_code, 0) << result.err;
            EXPECT_EQ(added.size(), 1u) << result.err;
        } else {
            EXPECT_EQ(result.exit_code, 2) << result.err;
            EXPECT_NE(result.err.find("output folder"), std::string::npos) << result.err;
            EXPECT_TRUE(added.empty());
        }
    }
}

TEST(OutputEscape, AnOverrideThatIsNotUtf8IsAUsageError) {
    // Found by fuzz_override: a bare word with a Latin-1 byte used to end in std::terminate.
    TempDir dir;
    const std::string in = dir.write("p.json", preset_named("p"));
    const CommandResult r = run_shadelab({"render", in, "-o", dir.path("p.png"), "--set", "name=caf\xe9"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--set name=caf\xe9: the value is not valid UTF-8 text"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path("p.png")));
}

}  // namespace
}  // namespace shadelab
