// shadelab preset ...: the library and preset files from the command line.
#include "cli/run.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

namespace shadelab {
namespace {

// The line of `text` that starts with `prefix`, or "".
std::string line_starting(const std::string& text, const std::string& prefix) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(prefix, 0) == 0) return line;
    return "";
}

std::vector<std::string> columns(const std::string& line) {
    std::istringstream words(line);
    std::vector<std::string> out;
    for (std::string w; words >> w;) out.push_back(w);
    return out;
}

// A user library of its own for each test ($XDG_DATA_HOME is inherited by shadelab).
class PresetCli : public testing::Test {
protected:
    void SetUp() override { setenv("XDG_DATA_HOME", dir.path("data").c_str(), 1); }
    void TearDown() override { unsetenv("XDG_DATA_HOME"); }
    std::string user_file(const std::string& name) const { return dir.path("data/shadelab/presets/" + name); }
    TempDir dir;
};

TEST_F(PresetCli, ListShowsShippedPresetsAndTheUserFolder) {
    const CommandResult r = run_shadelab({"preset", "list"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("user library: " + dir.path("data/shadelab/presets")), std::string::npos) << r.out;
    EXPECT_EQ(columns(line_starting(r.out, "black-plastic ")),
              (std::vector<std::string>{"black-plastic", "materials", "material", "Black", "plastic"}));
    EXPECT_NE(r.out.find("teapots"), std::string::npos);
    EXPECT_EQ(r.err, "");
}

TEST_F(PresetCli, SaveShowRenameDuplicateDelete) {
    const auto file = dir.write("in.json", R"({"shadelab": 1, "material": {"shininess": 12}})");
    CommandResult r = run_shadelab({"preset", "save", file, "--name", "gold"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "shadelab preset: saved \"gold\" to " + user_file("gold.json") + "\n");
    r = run_shadelab({"preset", "list"});
    EXPECT_EQ(columns(line_starting(r.out, "gold ")),
              (std::vector<std::string>{"gold", "user", "material", "gold", "(shadows", "the", "shipped", "preset)"}));
    r = run_shadelab({"preset", "show", "gold"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"shininess\": 12\n"), std::string::npos) << r.out;
    // Saving again is refused without --force, and keeps a backup with it.
    EXPECT_EQ(run_shadelab({"preset", "save", file, "--name", "gold"}).exit_code, 2);
    r = run_shadelab({"preset", "save", file, "--name", "gold", "--force"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(user_file("gold.json.bak")));
    EXPECT_EQ(run_shadelab({"preset", "rename", "gold", "my gold"}).exit_code, 0);
    EXPECT_TRUE(std::filesystem::exists(user_file("my gold.json")));
    EXPECT_EQ(run_shadelab({"preset", "duplicate", "jade", "my jade"}).exit_code, 0);
    EXPECT_NE(read_file(user_file("my jade.json")).find("\"name\": \"my jade\""), std::string::npos);
    r = run_shadelab({"preset", "delete", "my jade"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(std::filesystem::exists(user_file("my jade.json")));
    r = run_shadelab({"preset", "delete", "jade"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab preset: preset \"jade\" is shipped with Shadelab and read-only\n");
}

TEST_F(PresetCli, HostileNamesAreRefusedAndNothingIsWrittenOutside) {
    const auto file = dir.write("in.json", R"({"shadelab": 1, "material": {}})");
    for (const std::string& name : std::vector<std::string>{"../outside", "a/b", "..", std::string(201, 'x')}) {
        const CommandResult r = run_shadelab({"preset", "save", file, "--name", name});
        EXPECT_EQ(r.exit_code, 2) << name;
        EXPECT_NE(r.err.find("preset name \"" + name + "\": a name must"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path("data/shadelab/outside.json")));
    EXPECT_FALSE(std::filesystem::exists(dir.path("data/shadelab/presets")));
    // Without --name, the preset's own name is sanitised into a safe file name.
    const auto hostile = dir.write("h.json", R"({"shadelab": 1, "name": "../../evil", "material": {}})");
    const CommandResult r = run_shadelab({"preset", "save", hostile});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(user_file("evil.json")));
}

TEST_F(PresetCli, ValidatePrintsOneLinePerBadFileAndExitsTwo) {
    const auto good = dir.write("good.json", R"({"shadelab": 1, "material": {"shininess": 3}})");
    const auto bad = dir.write("bad.json", R"({"shadelab": 1, "material": {"kd": [0.5, "x", 0.5]}})");
    const auto newer = dir.write("newer.json", R"({"shadelab": 2})");
    const auto odd = dir.write("odd.json", R"({"shadelab": 1, "future": true})");
    CommandResult r = run_shadelab({"preset", "validate", good, odd});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out, good + ": ok\n" + odd + ": ok\n");
    EXPECT_EQ(r.err, "shadelab preset: warning: " + odd + ": future: unknown field, kept as it is\n");
    r = run_shadelab({"preset", "validate", good, bad, newer, dir.path("missing.json")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, good + ": ok\n");
    const std::string p = "shadelab preset: ";
    EXPECT_EQ(r.err, p + bad + ": material.kd[1]: expected a number in [0,1], got \"x\"\n" +
                         p + newer + ": shadelab: format version 2 is newer than this Shadelab reads (1); update Shadelab to open it\n" +
                         p + dir.path("missing.json") + ": no such file, and no library preset by that name (shadelab preset list shows the presets)\n" +
                         p + "3 of 4 files are not valid presets\n");
}

TEST_F(PresetCli, ValidatePrintsALinePerProblemNotOnlyTheFirst) {
    const auto bad = dir.write("many.json", R"({"shadelab": 1,
        "material": {"ka": [2, 0, 0], "shininess": -1},
        "scene": {"lights": [{"type": "area"}, {"type": "point", "diffuse": [1, 1, -1]}],
                  "render": {"width": 0, "shading": "toon"}}})");
    const CommandResult r = run_shadelab({"preset", "validate", bad});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    const std::string p = "shadelab preset: " + bad;
    EXPECT_EQ(r.err, p + ": material.ka[0]: expected a number in [0,1], got 2\n" +
                         p + ": material.shininess: expected a number in (0, 1000000], got -1\n" +
                         p + ": scene.lights[0].type: expected one of \"point\", \"directional\", \"spot\", got \"area\"\n" +
                         p + ": scene.lights[1].diffuse[2]: expected a number >= 0, got -1\n" +
                         p + ": scene.render.width: expected an integer in [1, 8192], got 0\n" +
                         p + ": scene.render.shading: expected one of \"flat\", \"gouraud\", \"phong\", got \"toon\"\n" +
                         "shadelab preset: 1 of 1 files are not valid presets\n");
}

TEST_F(PresetCli, UnknownFieldsSurviveSaveAndShow) {
    const auto file = dir.write("u.json", R"({"shadelab": 1, "material": {"shininess": 3, "sheen": [1, 2]}, "x-tool": {"v": 1}})");
    CommandResult r = run_shadelab({"preset", "save", file, "--name", "u"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "shadelab preset: warning: " + file + ": x-tool: unknown field, kept as it is\n" +
                         "shadelab preset: warning: " + file + ": material.sheen: unknown field, kept as it is\n" +
                         "shadelab preset: saved \"u\" to " + user_file("u.json") + "\n");
    const std::string saved = read_file(user_file("u.json"));
    EXPECT_NE(saved.find("    \"sheen\": [1, 2]\n"), std::string::npos) << saved;
    EXPECT_NE(saved.find("  \"x-tool\": {\n    \"v\": 1\n  }\n"), std::string::npos) << saved;
    r = run_shadelab({"preset", "show", "u"});
    EXPECT_EQ(r.out, saved);
}

TEST_F(PresetCli, FormatRewritesInCanonicalForm) {
    const auto file = dir.write("f.json", R"({"material": {"shininess": 3.0, "ka": [0, 0.5, 1]}, "shadelab": 1})");
    const CommandResult r = run_shadelab({"preset", "format", file});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_file(file),
              "{\n  \"shadelab\": 1,\n  \"material\": {\n    \"ka\": [0, 0.5, 1],\n    \"kd\": [0.75164, 0.60648, 0.22648],\n"
              "    \"ks\": [0.628281, 0.555802, 0.366065],\n    \"shininess\": 3\n  }\n}\n");
}

TEST_F(PresetCli, UsageErrorsExitTwo) {
    EXPECT_EQ(run_shadelab({"preset"}).exit_code, 2);
    EXPECT_EQ(run_shadelab({"preset", "show"}).exit_code, 2);
    EXPECT_EQ(run_shadelab({"preset", "validate"}).exit_code, 2);
    const CommandResult r = run_shadelab({"preset", "show", "no-such-preset"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab preset: no-such-preset: no such file, and no library preset by that name "
                     "(shadelab preset list shows the presets)\n");
}

}  // namespace
}  // namespace shadelab
