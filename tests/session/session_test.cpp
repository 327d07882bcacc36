// The session's file operations, asserted against the files they leave in a
// scratch folder (read back with nlohmann, not with the code that wrote them)
// and against the document's state: open, save (and its .bak), save to a
// file, save as (refusing to replace), rename, duplicate, remove, apply a
// preset or a part of it, the last preset remembered, the dirty flag.
#include "editor/session/session.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace shadelab::editor {
namespace {

namespace fs = std::filesystem;

// A material-only preset, a scene-only rig and one with both, as a user would write them.
constexpr const char* kBrass = R"({"shadelab": 1, "name": "Brass", "description": "yellow metal",
  "material": {"ka": [0.3, 0.2, 0.1], "kd": [0.7, 0.6, 0.2], "ks": [0.9, 0.8, 0.4], "shininess": 27}})";
constexpr const char* kRig = R"({"shadelab": 1, "name": "Dim rig",
  "scene": {"ambient": [0.05, 0.05, 0.05], "lights": [{"type": "directional", "direction": [0, 0, -1]}]}})";
constexpr const char* kBoth = R"({"shadelab": 1, "name": "Both",
  "material": {"ka": [0, 0, 0], "kd": [0.5, 0.5, 0.5], "ks": [0, 0, 0], "shininess": 4},
  "scene": {"ambient": [0.5, 0.5, 0.5], "lights": []}})";

class SessionFiles : public testing::Test {
protected:
    void SetUp() override {
        root = fs::temp_directory_path() / ("shadelab-session-" + std::to_string(getpid()) + "-" +
                                            testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root);
        fs::create_directories(root / "shipped" / "materials");
        fs::create_directories(root / "shipped" / "rigs");
        fs::create_directories(root / "user");
        fs::create_directories(root / "files");
        write(root / "shipped" / "materials" / "brass.json", kBrass);
        write(root / "shipped" / "rigs" / "dim.json", kRig);
        write(root / "user" / "both.json", kBoth);
        session.emplace(PresetLibrary(root / "shipped", root / "user"), Settings{});
        session->refresh_library();
    }
    void TearDown() override { fs::remove_all(root); }

    static void write(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }
    static std::string read(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    static nlohmann::json json(const fs::path& path) { return nlohmann::json::parse(read(path)); }
    const Log::Entry& last_log() const { return session->log().entries().back(); }

    fs::path root;
    std::optional<Session> session;
};

TEST_F(SessionFiles, OpenReadsTheFileAndRemembersIt) {
    const fs::path file = root / "files" / "brass.json";
    write(file, kBrass);
    ASSERT_TRUE(session->open(file));
    const Document& d = session->document();
    EXPECT_EQ(d.model().material.kd, Color(0.7, 0.6, 0.2));
    EXPECT_EQ(d.model().material.shininess, 27.0);
    EXPECT_EQ(d.model().scene, Scene{});  // a material-only preset: the default scene
    EXPECT_EQ(d.name(), "Brass");
    EXPECT_EQ(d.path(), file);
    EXPECT_FALSE(d.dirty());
    EXPECT_EQ(session->library_name(), "");  // a plain file, not a library entry
    EXPECT_EQ(session->settings().last_preset, file.string());
    EXPECT_EQ(last_log().text, "Opened " + file.string());
}

TEST_F(SessionFiles, OpeningALibraryFileMakesItTheEntry) {
    ASSERT_TRUE(session->open(root / "user" / "both.json"));
    EXPECT_EQ(session->library_name(), "both");
}

TEST_F(SessionFiles, AFileThatDoesNotLoadLeavesTheDocument) {
    const fs::path file = root / "files" / "broken.json";
    write(file, "{ not json");
    session->document().model().material.shininess = 3;
    EXPECT_FALSE(session->open(file));
    EXPECT_EQ(session->document().model().material.shininess, 3.0);
    EXPECT_EQ(last_log().level, Log::Level::error);
    EXPECT_EQ(session->settings().last_preset, "");
}

TEST_F(SessionFiles, SaveToWritesTheFileAndTakesItsName) {
    session->document().model().material.shininess = 12;
    EXPECT_TRUE(session->document().dirty());
    const fs::path file = root / "files" / "mine.json";
    ASSERT_TRUE(session->save_to(file));
    const nlohmann::json j = json(file);
    EXPECT_EQ(j["name"], "mine");
    EXPECT_EQ(j["material"]["shininess"], 12.0);
    EXPECT_TRUE(j.contains("scene"));
    EXPECT_FALSE(session->document().dirty());
    EXPECT_EQ(session->document().name(), "mine");
    EXPECT_EQ(session->document().path(), file);
    EXPECT_EQ(session->settings().last_preset, file.string());
    EXPECT_EQ(last_log().text, "Saved " + file.string());
}

TEST_F(SessionFiles, SavingAFileAgainKeepsItsName) {
    const fs::path file = root / "files" / "brass.json";
    write(file, kBrass);
    ASSERT_TRUE(session->open(file));
    session->document().model().material.shininess = 40;
    EXPECT_EQ(session->save(), Session::SaveOutcome::saved);
    const nlohmann::json j = json(file);
    EXPECT_EQ(j["name"], "Brass");  // the file it came from: its own name stays
    EXPECT_EQ(j["description"], "yellow metal");
    EXPECT_EQ(j["material"]["shininess"], 40.0);
    EXPECT_FALSE(session->document().dirty());
}

TEST_F(SessionFiles, AnUntitledDocumentNeedsANameAndWritesNothing) {
    session->document().model().material.shininess = 5;
    EXPECT_EQ(session->save(), Session::SaveOutcome::needs_name);
    EXPECT_TRUE(session->document().dirty());
    EXPECT_TRUE(fs::is_empty(root / "files"));
    EXPECT_EQ(fs::directory_iterator(root / "user")->path().filename(), "both.json");
}

TEST_F(SessionFiles, SavingAUserPresetKeepsTheOldOneAsBak) {
    const fs::path file = root / "user" / "both.json";
    ASSERT_TRUE(session->open(file));
    session->document().model().material.shininess = 64;
    EXPECT_EQ(session->save(), Session::SaveOutcome::saved);
    EXPECT_EQ(json(file)["material"]["shininess"], 64.0);
    EXPECT_EQ(read(root / "user" / "both.json.bak"), kBoth);
    EXPECT_FALSE(session->document().dirty());
    EXPECT_EQ(session->settings().last_preset, file.string());
    EXPECT_EQ(last_log().text, "Saved both to " + file.string());
}

TEST_F(SessionFiles, SavingAShippedPresetMakesAUserCopy) {
    const fs::path shipped = root / "shipped" / "materials" / "brass.json";
    ASSERT_TRUE(session->open(shipped));
    ASSERT_EQ(session->library_name(), "brass");
    session->document().model().material.shininess = 99;
    EXPECT_EQ(session->save(), Session::SaveOutcome::saved);
    EXPECT_EQ(read(shipped), kBrass);  // never written
    const fs::path copy = root / "user" / "brass.json";
    EXPECT_EQ(json(copy)["material"]["shininess"], 99.0);
    EXPECT_EQ(session->document().path(), copy);
    EXPECT_EQ(session->settings().last_preset, copy.string());
}

TEST_F(SessionFiles, SaveAsRefusesToReplaceAUserPreset) {
    session->document().model().material.shininess = 7;
    EXPECT_FALSE(session->save_as("both"));
    EXPECT_EQ(read(root / "user" / "both.json"), kBoth);
    EXPECT_TRUE(session->document().dirty());
    EXPECT_EQ(session->library_name(), "");
    EXPECT_EQ(last_log().level, Log::Level::error);

    EXPECT_TRUE(session->save_as("fresh"));
    const fs::path file = root / "user" / "fresh.json";
    EXPECT_EQ(json(file)["name"], "fresh");
    EXPECT_EQ(json(file)["material"]["shininess"], 7.0);
    EXPECT_FALSE(session->document().dirty());
    EXPECT_EQ(session->library_name(), "fresh");
    EXPECT_EQ(session->document().name(), "fresh");
    EXPECT_EQ(session->settings().last_preset, file.string());
    EXPECT_EQ(last_log().text, "Saved as fresh (" + file.string() + ")");
    // The list knows the new entry.
    bool listed = false;
    for (const LibraryEntry& e : session->entries()) listed |= e.name == "fresh";
    EXPECT_TRUE(listed);
}

TEST_F(SessionFiles, RenameMovesTheFileAndTheDocumentFollows) {
    ASSERT_TRUE(session->open(root / "user" / "both.json"));
    session->document().model().material.shininess = 8;  // unsaved: stays unsaved
    ASSERT_TRUE(session->rename("both", "renamed"));
    EXPECT_FALSE(fs::exists(root / "user" / "both.json"));
    EXPECT_EQ(json(root / "user" / "renamed.json")["name"], "renamed");
    EXPECT_EQ(session->library_name(), "renamed");
    EXPECT_EQ(session->document().path(), root / "user" / "renamed.json");
    EXPECT_EQ(session->document().name(), "renamed");
    EXPECT_TRUE(session->document().dirty());
    EXPECT_EQ(last_log().text, "Renamed both to renamed");
}

TEST_F(SessionFiles, RenamingAShippedPresetIsRefused) {
    EXPECT_FALSE(session->rename("brass", "other"));
    EXPECT_TRUE(fs::exists(root / "shipped" / "materials" / "brass.json"));
    EXPECT_FALSE(fs::exists(root / "user" / "other.json"));
    EXPECT_EQ(last_log().level, Log::Level::error);
}

TEST_F(SessionFiles, DuplicateCopiesIntoTheUserLibrary) {
    ASSERT_TRUE(session->duplicate("brass", "brass copy"));
    const nlohmann::json j = json(root / "user" / "brass copy.json");
    EXPECT_EQ(j["material"]["shininess"], 27.0);
    EXPECT_EQ(last_log().text, "Duplicated brass as brass copy");
}

TEST_F(SessionFiles, RemoveKeepsABakAndTheDocumentLosesItsFile) {
    ASSERT_TRUE(session->open(root / "user" / "both.json"));
    ASSERT_TRUE(session->remove("both"));
    EXPECT_FALSE(fs::exists(root / "user" / "both.json"));
    EXPECT_EQ(read(root / "user" / "both.json.bak"), kBoth);
    EXPECT_EQ(session->library_name(), "");
    EXPECT_TRUE(session->document().path().empty());
    EXPECT_EQ(session->document().name(), "Both");
    EXPECT_TRUE(session->document().dirty());  // no file holds this work any more
    EXPECT_EQ(last_log().text, "Deleted both (kept as a .bak file)");
}

TEST_F(SessionFiles, ApplyMaterialKeepsTheScene) {
    const Scene scene = session->document().model().scene;
    const std::optional<std::string> label = session->apply("both", PresetPart::material);
    ASSERT_TRUE(label);
    EXPECT_EQ(*label, "apply both (material)");
    const Model& m = session->document().model();
    EXPECT_EQ(m.material.kd, Color(0.5, 0.5, 0.5));
    EXPECT_EQ(m.material.shininess, 4.0);
    EXPECT_EQ(m.scene, scene);
    EXPECT_TRUE(session->document().dirty());
}

TEST_F(SessionFiles, ApplySceneKeepsTheMaterial) {
    const std::optional<std::string> label = session->apply("both", PresetPart::scene);
    ASSERT_TRUE(label);
    EXPECT_EQ(*label, "apply both (scene)");
    const Model& m = session->document().model();
    EXPECT_EQ(m.material, Material{});
    EXPECT_EQ(m.scene.ambient, Color(0.5, 0.5, 0.5));
    EXPECT_TRUE(m.scene.lights.empty());
}

TEST_F(SessionFiles, ApplyBothAndARigThatHasNoMaterial) {
    ASSERT_EQ(session->apply("both", PresetPart::both), "apply both");
    EXPECT_EQ(session->document().model().material.shininess, 4.0);
    EXPECT_EQ(session->document().model().scene.ambient, Color(0.5, 0.5, 0.5));
    // A rig replaces the scene only, whatever part is asked for.
    ASSERT_EQ(session->apply("dim", PresetPart::both), "apply dim");
    EXPECT_EQ(session->document().model().material.shininess, 4.0);
    EXPECT_EQ(session->document().model().scene.ambient, Color(0.05, 0.05, 0.05));
    ASSERT_EQ(session->document().model().scene.lights.size(), 1u);
    EXPECT_EQ(session->document().model().scene.lights[0].type, LightType::directional);
}

TEST_F(SessionFiles, ApplyingAMissingPresetChangesNothing) {
    EXPECT_FALSE(session->apply("nowhere", PresetPart::both));
    EXPECT_EQ(session->document().model(), Model{});
    EXPECT_FALSE(session->document().dirty());
    EXPECT_EQ(last_log().level, Log::Level::error);
}

TEST_F(SessionFiles, CompareMaterialReadsTheLibrary) {
    const std::optional<Material> brass = session->compare_material("brass");
    ASSERT_TRUE(brass);
    EXPECT_EQ(brass->shininess, 27.0);
    EXPECT_EQ(session->compare_material("dim"), Material{});  // a rig: the default material
    EXPECT_FALSE(session->compare_material("nowhere"));
    EXPECT_EQ(last_log().level, Log::Level::error);
}

TEST_F(SessionFiles, MaterialPresetsNameOnlyLoadableMaterials) {
    write(root / "user" / "broken.json", "{");
    session->refresh_library();
    const std::vector<std::string> names = session->material_presets();
    EXPECT_EQ(names, (std::vector<std::string>{"both", "brass"}));
}

}  // namespace
}  // namespace shadelab::editor
