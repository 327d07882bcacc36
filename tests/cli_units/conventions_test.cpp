// The pieces of the CLI's conventions that need no process: edit distance and
// suggestions, JSON lines, what `shadelab FILE` opens, and the not-found message.
#include "core/formats/json_text.h"
#include "core/library/preset_library.h"
#include "editor/cli/conventions.h"
#include "editor/cli/editor_input.h"
#include "editor/cli/parse_errors.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace shadelab::cli {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
    EXPECT_EQ(edit_distance("", ""), 0u);
    EXPECT_EQ(edit_distance("render", "render"), 0u);
    EXPECT_EQ(edit_distance("rendr", "render"), 1u);      // one insertion
    EXPECT_EQ(edit_distance("shwo", "show"), 1u);         // one swap of neighbours
    EXPECT_EQ(edit_distance("--sise", "--size"), 1u);     // one substitution
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);    // the textbook example
    EXPECT_EQ(edit_distance("abc", ""), 3u);
}

TEST(Nearest, SuggestsOnlyATypo) {
    const std::vector<std::string> names{"render", "preset", "import", "export", "export-mtl"};
    EXPECT_EQ(nearest("rendr", names), "render");
    EXPECT_EQ(nearest("exprot", names), "export");
    EXPECT_EQ(nearest("export-mt", names), "export-mtl");
    EXPECT_EQ(nearest("zzz", names), "");          // nothing near
    EXPECT_EQ(nearest("gold.json", names), "");    // a file name is no typo
}

TEST(JsonLine, IsValidJsonInTheOrderGiven) {
    JsonLine line;
    line.text("input", "a \"b\"\n").text_or_null("path", "").integer("pixels", 64).number("ms", 1.23456, 3).boolean("ok", true);
    line.texts("warnings", {"w"});
    const std::string text = line.str();
    EXPECT_EQ(text, "{\"input\":\"a \\\"b\\\"\\n\",\"path\":null,\"pixels\":64,\"ms\":1.235,\"ok\":true,\"warnings\":[\"w\"]}\n");
}

TEST(JsonLine, InvalidUtf8BecomesReplacementCharactersAndHexBytes) {
    const std::string name = "caf\xe9\xff.json";
    JsonLine line;
    line.text("input", name).texts("warnings", {"bad \xe9"});
    const nlohmann::json object = nlohmann::json::parse(line.str());  // strict UTF-8
    EXPECT_EQ(object["input"], "caf\xef\xbf\xbd\xef\xbf\xbd.json");
    EXPECT_EQ(object["input_bytes"], "636166e9ff2e6a736f6e");
    EXPECT_EQ(object["warnings"][0], "bad \xef\xbf\xbd");
    EXPECT_TRUE(is_valid_utf8("caf\xc3\xa9"));
    EXPECT_FALSE(is_valid_utf8("caf\xe9"));
    EXPECT_FALSE(is_valid_utf8("\xc0\xaf"));  // an overlong "/"
}

class EditorInputTest : public testing::Test {
protected:
    void SetUp() override {
        root = std::filesystem::temp_directory_path() / ("shadelab-editor-input-" + std::to_string(::getpid()));
        std::filesystem::create_directories(root / "shipped/materials");
        std::ofstream(root / "shipped/materials/gold.json") << R"({"shadelab": 1})";
        std::ofstream(root / "mine.json") << R"({"shadelab": 1})";
        std::ofstream(root / "scene.glb") << "glTF";
    }
    void TearDown() override { std::filesystem::remove_all(root); }
    PresetLibrary library() const { return PresetLibrary(root / "shipped", root / "user"); }
    std::filesystem::path root;
    const std::vector<std::string> subcommands{"render", "preset", "import", "export", "export-mtl"};
};

TEST_F(EditorInputTest, APresetFileALibraryNameOrAGltfAsset) {
    EXPECT_EQ(editor_input((root / "mine.json").string(), library(), subcommands).preset, (root / "mine.json").string());
    const EditorInput gold = editor_input("gold", library(), subcommands);
    EXPECT_EQ(gold.preset, (root / "shipped/materials/gold.json").string());
    EXPECT_EQ(gold.error, "");
    // A glTF asset is opened as its materials (the session imports them).
    const EditorInput glb = editor_input((root / "scene.glb").string(), library(), subcommands);
    EXPECT_EQ(glb.preset, (root / "scene.glb").string());
    EXPECT_EQ(glb.error, "");
}

TEST_F(EditorInputTest, MistakesSayWhatToDo) {
    EXPECT_EQ(editor_input("rendr", library(), subcommands).error,
              "'rendr' is not a subcommand, a file or a library preset; did you mean 'render'?");
    EXPECT_EQ(editor_input("glod", library(), subcommands).error,
              "'glod' is not a subcommand, a file or a library preset; did you mean the library preset 'gold'?");
    const std::string txt = (root / "notes.txt").string();
    std::ofstream(txt) << "not a preset";
    EXPECT_EQ(editor_input(txt, library(), subcommands).error,
              txt + ": the editor opens a preset (.json), a glTF asset (.gltf, .glb) or a library name");
    EXPECT_EQ(editor_input(root.string(), library(), subcommands).error,
              root.string() + ": is a folder; the editor opens one preset file");
}

TEST_F(EditorInputTest, NotFoundOffersTheNearestLibraryName) {
    EXPECT_EQ(not_found_message("glod", library()),
              "glod: no such file, and no library preset by that name; did you mean 'gold'? "
              "(shadelab preset list shows the presets)");
    EXPECT_EQ(not_found_message("chrome", library()),
              "chrome: no such file, and no library preset by that name (shadelab preset list shows the presets)");
    // A library that cannot be listed offers no guess, and still says what is missing.
    EXPECT_EQ(not_found_message("glod", PresetLibrary(root / "none", root / "none-either")),
              "glod: no such file, and no library preset by that name (shadelab preset list shows the presets)");
}

}  // namespace
}  // namespace shadelab::cli
