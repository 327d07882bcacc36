// The conventions every subcommand shares (docs/cli.md, "Conventions"):
// library names, stdout for results and stderr for the rest, -q/-v, "did you
// mean", prefixed errors, valid UTF-8 JSON lines, folders created for templates.
#include "cli/run.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace shadelab {
namespace {

const std::string kShippedGold = std::string(SHADELAB_SOURCE_DIR) + "/presets/materials/gold.json";
const std::string kMtl = std::string(SHADELAB_SOURCE_DIR) + "/tests/data/hand-written.mtl";

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

// A user library of its own, so that "gold" is the shipped preset.
class Conventions : public testing::Test {
protected:
    void SetUp() override { setenv("XDG_DATA_HOME", dir.path("data").c_str(), 1); }
    void TearDown() override { unsetenv("XDG_DATA_HOME"); }
    // One command line of each subcommand that takes an input (gold, or an MTL file),
    // writing into the scratch folder.
    std::vector<std::vector<std::string>> commands_with_an_input() const {
        return {
            {"render", "gold", "-o", dir.path("q.png"), "--size", "8"},
            {"export", "gold", "-o", dir.path("q.glb")},
            {"export-mtl", "gold", "-o", dir.path("q.mtl")},
            {"import", kMtl, "-o", dir.path("lib"), "--force"},
            {"preset", "show", "gold"},
            {"preset", "validate", "gold"},
        };
    }
    TempDir dir;
};

TEST_F(Conventions, ALibraryNameWorksInEveryCommand) {
    CommandResult r = run_shadelab({"render", "gold", "-o", dir.path("gold.png"), "--size", "8"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir.path("gold.png")));

    r = run_shadelab({"export", "gold", "-o", dir.path("gold.glb")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir.path("gold.glb")));

    r = run_shadelab({"export-mtl", "gold", "-o", "-"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("newmtl Gold\n"), std::string::npos) << r.out;

    // A library preset is a preset already: import says so, and how to print it.
    r = run_shadelab({"import", "gold"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab import: gold: is the library preset " + kShippedGold +
                         ", already a preset (shadelab preset show gold prints it)\n");

    for (const char* command : {"render", "export", "export-mtl", "import"}) {
        r = run_shadelab({command, "no-such-gold", "-o", dir.path("x.png")});
        EXPECT_EQ(r.exit_code, 2) << command;
        EXPECT_NE(r.err.find("no-such-gold"), std::string::npos) << command << ": " << r.err;
    }
}

TEST_F(Conventions, ANameThatIsNeitherAFileNorALibraryPresetGetsOneMessageEverywhere) {
    const std::string near = "glod: no such file, and no library preset by that name; did you mean 'gold'? "
                             "(shadelab preset list shows the presets)\n";
    const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
        {"render", {"render", "glod", "-o", dir.path("x.png")}},
        {"export", {"export", "glod", "-o", dir.path("x.glb")}},
        {"export-mtl", {"export-mtl", "glod", "-o", dir.path("x.mtl")}},
        {"import", {"import", "glod"}},
        {"preset", {"preset", "show", "glod"}},
        {"preset", {"preset", "save", "glod"}},
    };
    for (const auto& [prefix, command] : commands) {
        const CommandResult r = run_shadelab(command);
        EXPECT_EQ(r.exit_code, 2) << command[0];
        EXPECT_EQ(r.err, "shadelab " + prefix + ": " + near) << command[0];
        EXPECT_EQ(r.out, "") << command[0];
    }
    // validate reports it as one of its bad files; render renders the others.
    CommandResult r = run_shadelab({"preset", "validate", "glod", "gold"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab preset: " + near + "shadelab preset: 1 of 2 files are not valid presets\n");
    EXPECT_EQ(r.out, kShippedGold + ": ok\n");
    r = run_shadelab({"render", "glod", "gold", "-o", dir.path("{name}.png"), "-q"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab render: " + near);
    EXPECT_TRUE(std::filesystem::exists(dir.path("gold.png")));
    // --scene is bad usage: nothing is rendered.
    r = run_shadelab({"render", "gold", "--scene", "thre-point", "-o", dir.path("scene.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab render: --scene thre-point: no such file, and no library preset by that name; "
                     "did you mean 'three-point'? (shadelab preset list shows the presets)\n");
    EXPECT_FALSE(std::filesystem::exists(dir.path("scene.png")));
    // Far from every name: no guess.
    r = run_shadelab({"render", "zzzzzzzz", "-o", dir.path("z.png")});
    EXPECT_EQ(r.err, "shadelab render: zzzzzzzz: no such file, and no library preset by that name "
                     "(shadelab preset list shows the presets)\n");
}

TEST_F(Conventions, AnExistingFileWinsOverALibraryNameAndVerboseSaysWhich) {
    // A file named "gold" in the working folder.
    const std::string own = dir.write("gold", R"({"shadelab": 1, "name": "Mine", "material": {"shininess": 7}})");
    const std::filesystem::path before = std::filesystem::current_path();
    std::filesystem::current_path(dir.path(""));
    CommandResult r = run_shadelab({"export-mtl", "gold", "-o", "-", "-v"});
    const CommandResult shipped = run_shadelab({"export-mtl", kShippedGold, "-o", "-"});
    std::filesystem::current_path(before);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("newmtl Mine\n"), std::string::npos) << r.out;
    EXPECT_EQ(r.err, "shadelab export-mtl: gold: the file gold (a file wins over the library preset of the same name)\n");
    EXPECT_NE(shipped.out.find("newmtl Gold\n"), std::string::npos);

    r = run_shadelab({"render", "gold", "-o", dir.path("g.png"), "--size", "8", "-v"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(lines_of(r.err).front(), "shadelab render: gold: the shipped library preset " + kShippedGold);
}

TEST_F(Conventions, ResultsOnStdoutStatusOnStderr) {
    // render: the status line on stderr; --json on stdout, and nothing else there.
    CommandResult r = run_shadelab({"render", "gold", "-o", dir.path("a.png"), "--size", "8"});
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(starts_with(r.err, "shadelab render: wrote " + dir.path("a.png"))) << r.err;
    r = run_shadelab({"render", "gold", "-o", dir.path("a.png"), "--size", "8", "--json"});
    ASSERT_EQ(lines_of(r.out).size(), 1u) << r.out;
    EXPECT_EQ(nlohmann::json::parse(r.out)["path"], dir.path("a.png"));
    // export, export-mtl, import: the status line on stderr.
    r = run_shadelab({"export", "gold", "-o", dir.path("a.gltf")});
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(starts_with(r.err, "shadelab export: wrote " + dir.path("a.gltf"))) << r.err;
    r = run_shadelab({"export-mtl", "gold", "-o", dir.path("a.mtl")});
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "shadelab export-mtl: wrote " + dir.path("a.mtl") + " (newmtl Gold)\n");
    r = run_shadelab({"import", dir.path("a.gltf"), "-o", dir.path("back.json")});
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(starts_with(r.err, "shadelab import: wrote " + dir.path("back.json"))) << r.err;
    r = run_shadelab({"import", dir.path("a.png"), "-o", dir.path("from-png.json")});
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(starts_with(r.err, "shadelab import: wrote " + dir.path("from-png.json"))) << r.err;
    // ... and what import prints without -o is a result.
    r = run_shadelab({"import", dir.path("a.png")});
    EXPECT_EQ(r.out, read_file(dir.path("from-png.json")));
    EXPECT_EQ(r.err, "");
    // preset: show and list are results; save is a status.
    r = run_shadelab({"preset", "show", "gold"});
    EXPECT_EQ(r.out, read_file(kShippedGold));
    EXPECT_EQ(r.err, "");
    r = run_shadelab({"preset", "save", dir.path("back.json"), "--name", "mine"});
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(starts_with(r.err, "shadelab preset: saved \"mine\"")) << r.err;
}

TEST_F(Conventions, QuietAndVerboseOnEveryCommand) {
    std::vector<std::vector<std::string>> commands = commands_with_an_input();
    commands.push_back({"preset", "list"});
    for (const auto& command : commands) {
        std::vector<std::string> quiet = command, verbose = command;
        quiet.push_back("-q");
        verbose.push_back("--verbose");
        const CommandResult q = run_shadelab(quiet);
        EXPECT_EQ(q.exit_code, 0) << command[0] << ": " << q.err;
        EXPECT_EQ(q.err, "") << command[0];
        const CommandResult v = run_shadelab(verbose);
        EXPECT_EQ(v.exit_code, 0) << command[0] << ": " << v.err;
        const bool names_gold = command[1] == "gold" || (command.size() > 2 && command[2] == "gold");
        if (names_gold) {
            EXPECT_NE(v.err.find("gold: the shipped library preset " + kShippedGold), std::string::npos) << v.err;
        }
        if (command[0] == "import") {
            EXPECT_NE(v.err.find(kMtl + ": the file " + kMtl), std::string::npos) << v.err;
        }
    }
    // -q and -v say opposite things.
    const CommandResult both = run_shadelab({"export-mtl", "gold", "-o", "-", "-q", "-v"});
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_EQ(both.err, "shadelab export-mtl: --quiet excludes --verbose (shadelab export-mtl --help shows the usage)\n");
}

TEST_F(Conventions, QuietAndVerboseBeforeTheSubcommandReachIt) {
    const std::vector<std::vector<std::string>> commands = commands_with_an_input();
    for (const auto& command : commands) {
        // The plain run: -q and -v change no result, only what goes to standard error.
        const CommandResult plain = run_shadelab(command);
        ASSERT_EQ(plain.exit_code, 0) << command[0] << ": " << plain.err;
        std::vector<std::string> quiet{"-q"}, verbose{"--verbose"};
        quiet.insert(quiet.end(), command.begin(), command.end());
        verbose.insert(verbose.end(), command.begin(), command.end());
        const CommandResult q = run_shadelab(quiet);
        EXPECT_EQ(q.exit_code, 0) << command[0] << ": " << q.err;
        EXPECT_EQ(q.err, "") << command[0];
        EXPECT_EQ(q.out, plain.out) << command[0] << ": -q changes no result";
        const CommandResult v = run_shadelab(verbose);
        EXPECT_EQ(v.exit_code, 0) << command[0] << ": " << v.err;
        const std::string said = command[0] == "import" ? kMtl + ": the file " + kMtl
                                                        : "gold: the shipped library preset " + kShippedGold;
        EXPECT_NE(v.err.find(said), std::string::npos) << command[0] << ": " << v.err;
        EXPECT_EQ(plain.err.find(said), std::string::npos) << command[0] << ": only -v says it";
    }
    // Between preset and its subcommand too.
    CommandResult r = run_shadelab({"preset", "-v", "show", "gold"});
    EXPECT_NE(r.err.find("gold: the shipped library preset " + kShippedGold), std::string::npos) << r.err;
    // -q before and -v after (or the reverse) still say opposite things.
    r = run_shadelab({"-q", "render", "gold", "-o", dir.path("q.png"), "-v"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab render: --quiet excludes --verbose (shadelab render --help shows the usage)\n");
    r = run_shadelab({"-v", "preset", "-q", "list"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(starts_with(r.err, "shadelab preset: --quiet excludes --verbose")) << r.err;
}

TEST_F(Conventions, DidYouMeanForSubcommandsAndOptions) {
    CommandResult r = run_shadelab({"preset", "shwo", "gold"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab preset: 'shwo' is not a preset subcommand; did you mean 'show'?\n");
    r = run_shadelab({"rendr", "gold"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("did you mean 'render'?"), std::string::npos) << r.err;
    EXPECT_TRUE(starts_with(r.err, "shadelab: 'rendr' is not a subcommand")) << r.err;
    r = run_shadelab({"render", "gold", "-o", dir.path("x.png"), "--sise", "8"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab render: unknown option --sise; did you mean --size?\n");
    r = run_shadelab({"export", "gold", "-o", dir.path("x.glb"), "--lihgts"});
    EXPECT_EQ(r.err, "shadelab export: unknown option --lihgts; did you mean --lights?\n");
    r = run_shadelab({"preset", "list", "--frobnicate"});
    EXPECT_EQ(r.err, "shadelab preset: unknown option --frobnicate (shadelab preset list --help lists them)\n");
    EXPECT_FALSE(std::filesystem::exists(dir.path("x.png")));
}

TEST_F(Conventions, ErrorsNameTheCommandInTheUsersWords) {
    CommandResult r = run_shadelab({"render"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab render: INPUT is required (shadelab render --help shows the usage)\n");
    for (const char* command : {"export", "export-mtl", "import"}) {
        r = run_shadelab({command});
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_TRUE(starts_with(r.err, std::string("shadelab ") + command + ": ")) << r.err;
        EXPECT_EQ(r.err.find("inputs"), std::string::npos) << r.err;
    }
    r = run_shadelab({"export", "gold"});
    EXPECT_EQ(r.err, "shadelab export: --output is required (shadelab export --help shows the usage)\n");
    r = run_shadelab({"preset"});
    EXPECT_EQ(r.err, "shadelab preset: a subcommand is required: list, show, validate, save, rename, duplicate, delete, format\n");
    r = run_shadelab({"render", "gold", "--size", "0", "-o", dir.path("x.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(starts_with(r.err, "shadelab render: --size: ")) << r.err;
    r = run_shadelab({"--sise"});
    EXPECT_TRUE(starts_with(r.err, "shadelab: unknown option --sise")) << r.err;
}

TEST_F(Conventions, JsonLinesAreValidUtf8ForAnyFileName) {
    // "caf\xe9.json": a Latin-1 file name, not UTF-8.
    const std::string latin1 = dir.write("caf\xe9.json", R"({"shadelab": 1, "scene": {"render": {"width": 4, "height": 4}}})");
    const std::string utf8 = dir.write("caf\xc3\xa9.json", R"({"shadelab": 1, "scene": {"render": {"width": 4, "height": 4}}})");
    CommandResult r = run_shadelab({"render", latin1, utf8, "--out-dir", dir.path("out"), "--json", "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<std::string> lines = lines_of(r.out);
    ASSERT_EQ(lines.size(), 4u) << r.out;
    std::string hex;
    for (unsigned char c : latin1) {
        char byte[3];
        std::snprintf(byte, sizeof byte, "%02x", c);
        hex += byte;
    }
    const std::string replaced = dir.path("caf\xef\xbf\xbd.json");  // U+FFFD for the invalid byte
    int latin1_lines = 0, utf8_lines = 0;
    for (const std::string& line : lines) {
        nlohmann::json object;
        // parse() is strict: it throws on any byte sequence that is not UTF-8.
        ASSERT_NO_THROW(object = nlohmann::json::parse(line)) << line;
        if (object["input"] == replaced) {
            ++latin1_lines;
            EXPECT_EQ(object["input_bytes"], hex);
            EXPECT_EQ(object["path_bytes"].get<std::string>().size(), 2 * dir.path("out/caf\xe9.png").size());
        } else {
            ++utf8_lines;
            EXPECT_EQ(object["input"], utf8);  // valid UTF-8 is written as it is
            EXPECT_FALSE(object.contains("input_bytes"));
        }
        EXPECT_TRUE(object.contains("path"));
    }
    EXPECT_EQ(latin1_lines, 2);  // its --json line and its --stats line
    EXPECT_EQ(utf8_lines, 2);
}

TEST_F(Conventions, TemplateFoldersAreCreatedForTurntablesAndComparisons) {
    CommandResult r = run_shadelab(
        {"render", "gold", "-o", dir.path("spin/deep/{name}_{frame}.png"), "--turntable", "3", "--size", "8"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* frame : {"000", "001", "002"})
        EXPECT_TRUE(std::filesystem::exists(dir.path(std::string("spin/deep/gold_") + frame + ".png"))) << frame;
    r = run_shadelab({"render", "gold", "-o", dir.path("cmp/{name}.png"), "--compare", "shading=flat,phong", "--size", "8"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir.path("cmp/gold.png")));
    // A folder that cannot be made is a clear error, exit 1.
    dir.write("file", "not a folder");
    r = run_shadelab({"render", "gold", "-o", dir.path("file/{name}.png"), "--size", "8"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(starts_with(r.err, "shadelab render: " + dir.path("file/gold.png") + ": cannot create the folder: ")) << r.err;
}

// Whether this shadelab has the editor (the --preset option is the editor's).
bool has_editor() { return run_shadelab({"--help"}).out.find("--preset") != std::string::npos; }

TEST_F(Conventions, AFileOrALibraryNameOpensInTheEditor) {
    if (!has_editor()) GTEST_SKIP() << "built without the editor";
    const std::string mine = dir.write("mine.json", R"({"shadelab": 1})");
    // --dry-run-editor: a test hook that prints what the editor would open.
    CommandResult r = run_shadelab({mine, "--dry-run-editor"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "preset: " + mine + "\n");
    r = run_shadelab({"gold", "--dry-run-editor", "-v"});
    EXPECT_EQ(r.out, "preset: " + kShippedGold + "\n");
    EXPECT_EQ(r.err, "shadelab: gold: the shipped library preset " + kShippedGold + "\n");
    r = run_shadelab({"--preset", mine, "--dry-run-editor"});  // the option still works
    EXPECT_EQ(r.out, "preset: " + mine + "\n");
    r = run_shadelab({mine, "--preset", mine, "--dry-run-editor"});
    EXPECT_EQ(r.exit_code, 2);
    r = run_shadelab({"no-such-thing", "--dry-run-editor"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(starts_with(r.err, "shadelab: 'no-such-thing' is not a subcommand, a file or a library preset")) << r.err;
    // A glTF asset opens too (the session imports its materials: tests/session/gltf_open_test.cpp).
    ASSERT_EQ(run_shadelab({"export", "gold", "-o", dir.path("gold.glb")}).exit_code, 0);
    r = run_shadelab({dir.path("gold.glb"), "--dry-run-editor"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "preset: " + dir.path("gold.glb") + "\n");
}

}  // namespace
}  // namespace shadelab
