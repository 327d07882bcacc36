#include "core/library/preset_library.h"

#include "core/formats/atomic_file.h"
#include "test_files.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using test::file_names;
using test::slurp;
using test::spit;
using test::TempFolder;

const char* kGold = R"({"shadelab": 1, "name": "Gold", "material": {"shininess": 51.2}})";
const char* kRig = R"({"shadelab": 1, "name": "Rig", "scene": {"ambient": [0.5, 0.5, 0.5]}})";

// A shipped folder with two materials and a rig, and an empty user folder.
struct Fixture {
    TempFolder dir;
    PresetLibrary library{dir / "shipped", dir / "user"};
    Fixture() {
        spit(dir / "shipped" / "materials" / "gold.json", kGold);
        spit(dir / "shipped" / "materials" / "jade.json", R"({"shadelab": 1, "name": "Jade", "material": {}})");
        spit(dir / "shipped" / "rigs" / "studio.json", kRig);
    }
    Preset material(double shininess) const {
        Preset p;
        p.material = Material{};
        p.material->shininess = shininess;
        return p;
    }
};

std::vector<std::string> names(const std::vector<LibraryEntry>& entries) {
    std::vector<std::string> n;
    for (const auto& e : entries) n.push_back(e.category + "/" + e.name);
    return n;
}

TEST(PresetLibrary, ListsShippedPresetsByCategory) {
    Fixture f;
    const auto entries = f.library.list();
    EXPECT_EQ(names(entries), (std::vector<std::string>{"materials/gold", "materials/jade", "rigs/studio"}));
    EXPECT_EQ(entries[0].title, "Gold");
    EXPECT_TRUE(entries[0].has_material);
    EXPECT_FALSE(entries[0].has_scene);
    EXPECT_EQ(entries[0].origin, PresetOrigin::shipped);
    EXPECT_TRUE(entries[2].has_scene);
}

TEST(PresetLibrary, AUserPresetShadowsTheShippedOne) {
    Fixture f;
    f.library.save("gold", f.material(7));
    EXPECT_EQ(names(f.library.list()), (std::vector<std::string>{"user/gold", "materials/jade", "rigs/studio"}));
    const auto gold = f.library.find("gold");
    ASSERT_TRUE(gold);
    EXPECT_TRUE(gold->shadows_shipped);
    EXPECT_EQ(gold->path, f.dir / "user" / "gold.json");
    EXPECT_EQ(f.library.load("gold").material->shininess, 7);
    // The shipped file is untouched, and comes back when the user preset goes.
    EXPECT_EQ(slurp(f.dir / "shipped" / "materials" / "gold.json"), kGold);
    f.library.remove("gold");
    EXPECT_EQ(f.library.load("gold").material->shininess, 51.2);
    EXPECT_EQ(f.library.find("gold")->origin, PresetOrigin::shipped);
}

TEST(PresetLibrary, SaveReplacesAndKeepsABackup) {
    Fixture f;
    f.library.save("mine", f.material(1));
    const std::string first = slurp(f.dir / "user" / "mine.json");
    f.library.save("mine", f.material(2));
    EXPECT_EQ(f.library.load("mine").material->shininess, 2);
    EXPECT_EQ(slurp(f.dir / "user" / "mine.json.bak"), first);
    EXPECT_EQ(file_names(f.dir / "user"), (std::vector<std::string>{"mine.json", "mine.json.bak"}));
}

TEST(PresetLibrary, SaveNamesAnUnnamedPresetAndKeepsAName) {
    Fixture f;
    f.library.save("mine", f.material(1));
    EXPECT_EQ(f.library.load("mine").name, "mine");
    Preset named = f.material(1);
    named.name = "Shown name";
    f.library.save("other", named);
    EXPECT_EQ(f.library.load("other").name, "Shown name");
}

TEST(PresetLibrary, SaveAsRefusesToReplace) {
    Fixture f;
    f.library.save_as("mine", f.material(1));
    EXPECT_EQ(f.library.load("mine").name, "mine");
    EXPECT_THROW(f.library.save_as("mine", f.material(2)), LibraryError);
    EXPECT_EQ(f.library.load("mine").material->shininess, 1);
    // Under a shipped name, save as makes the shadowing copy.
    f.library.save_as("jade", f.material(3));
    EXPECT_EQ(f.library.load("jade").material->shininess, 3);
}

TEST(PresetLibrary, RenameMovesAUserPresetAndItsName) {
    Fixture f;
    f.library.save_as("old", f.material(4));
    f.library.rename("old", "new");
    EXPECT_FALSE(f.library.find("old"));
    EXPECT_EQ(f.library.load("new").material->shininess, 4);
    EXPECT_EQ(f.library.load("new").name, "new");
    f.library.save_as("taken", f.material(5));
    EXPECT_THROW(f.library.rename("new", "taken"), LibraryError);
    EXPECT_EQ(f.library.load("taken").material->shininess, 5);
    EXPECT_THROW(f.library.rename("gold", "my-gold"), LibraryError);  // shipped: read-only
    EXPECT_THROW(f.library.rename("missing", "x"), LibraryError);
}

TEST(PresetLibrary, DuplicateCopiesShippedOrUserPresets) {
    Fixture f;
    f.library.duplicate("studio", "my studio");
    const Preset copy = f.library.load("my studio");
    EXPECT_EQ(copy.name, "my studio");
    ASSERT_TRUE(copy.scene);
    EXPECT_EQ(copy.scene->ambient, glm::dvec3(0.5));
    EXPECT_THROW(f.library.duplicate("studio", "my studio"), LibraryError);
    EXPECT_THROW(f.library.duplicate("missing", "x"), LibraryError);
}

TEST(PresetLibrary, DeleteKeepsABackupAndRefusesShippedPresets) {
    Fixture f;
    f.library.save("mine", f.material(1));
    f.library.remove("mine");
    EXPECT_FALSE(f.library.find("mine"));
    EXPECT_TRUE(fs::exists(f.dir / "user" / "mine.json.bak"));
    EXPECT_THROW(f.library.remove("gold"), LibraryError);
    EXPECT_TRUE(fs::exists(f.dir / "shipped" / "materials" / "gold.json"));
    EXPECT_THROW(f.library.remove("mine"), LibraryError);
}

TEST(PresetLibrary, LoadingAMissingPresetNamesIt) {
    Fixture f;
    try {
        f.library.load("nothing");
        FAIL();
    } catch (const LibraryError& e) {
        EXPECT_NE(std::string(e.what()).find("no preset named \"nothing\""), std::string::npos) << e.what();
    }
}

TEST(PresetLibrary, AMalformedUserPresetIsListedWithItsProblem) {
    Fixture f;
    spit(f.dir / "user" / "broken.json", R"({"shadelab": 1, "material": {"kd": 3}})");
    spit(f.dir / "user" / "notes.txt", "not a preset");
    spit(f.dir / "user" / ".hidden.tmp-123456.json", "{}");
    const auto entries = f.library.list();
    ASSERT_EQ(entries[0].name, "broken");
    EXPECT_NE(entries[0].problem.find("material.kd: expected an array of 3 numbers"), std::string::npos) << entries[0].problem;
    EXPECT_EQ(entries.size(), 4u);  // broken + 3 shipped; the .txt and the hidden temp file are not presets
    EXPECT_THROW(f.library.load("broken"), PresetError);
}

TEST(PresetLibrary, AFailedSaveKeepsTheOldPreset) {
    Fixture f;
    f.library.save("mine", f.material(1));
    const std::string old_text = slurp(f.dir / "user" / "mine.json");
    Preset big = f.material(2);
    big.description = std::string(100000, 'x');
    rlimit saved{};
    getrlimit(RLIMIT_FSIZE, &saved);
    auto handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit tiny = saved;
    tiny.rlim_cur = 1000;  // the disk is "full" after 1000 bytes
    setrlimit(RLIMIT_FSIZE, &tiny);
    bool threw = false;
    try {
        f.library.save("mine", big);
    } catch (const LibraryError& e) {
        threw = true;
        EXPECT_NE(std::string(e.what()).find("cannot save preset \"mine\""), std::string::npos) << e.what();
    }
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, handler);
    EXPECT_TRUE(threw);
    EXPECT_EQ(slurp(f.dir / "user" / "mine.json"), old_text);
    EXPECT_EQ(f.library.load("mine").material->shininess, 1);
    EXPECT_EQ(file_names(f.dir / "user"), std::vector<std::string>{"mine.json"});
}

TEST(PresetLibrary, UserFolderFollowsXdg) {
    EXPECT_EQ(user_library_dir("/data", "/home/ann"), fs::path("/data/shadelab/presets"));
    EXPECT_EQ(user_library_dir(nullptr, "/home/ann"), fs::path("/home/ann/.local/share/shadelab/presets"));
    EXPECT_EQ(user_library_dir("", "/home/ann"), fs::path("/home/ann/.local/share/shadelab/presets"));
    EXPECT_EQ(user_library_dir("relative/dir", "/home/ann"), fs::path("/home/ann/.local/share/shadelab/presets"));
    EXPECT_THROW(user_library_dir(nullptr, nullptr), LibraryError);
}

// Names that would leave the library, or hide, or collide with its own files.
struct BadName {
    std::string name;
    std::string problem;
};

class RefusedNames : public testing::TestWithParam<BadName> {};

TEST_P(RefusedNames, AreRefusedEverywhere) {
    Fixture f;
    const BadName& bad = GetParam();
    const auto problem = preset_name_problem(bad.name);
    ASSERT_TRUE(problem) << bad.name;
    EXPECT_EQ(*problem, bad.problem);
    EXPECT_THROW(f.library.save(bad.name, f.material(1)), LibraryError);
    EXPECT_THROW(f.library.save_as(bad.name, f.material(1)), LibraryError);
    EXPECT_THROW(f.library.load(bad.name), LibraryError);
    EXPECT_THROW(f.library.remove(bad.name), LibraryError);
    EXPECT_THROW(f.library.duplicate("gold", bad.name), LibraryError);
    EXPECT_FALSE(f.library.find(bad.name));
    // Nothing was written anywhere: not in the user folder, not beside it.
    EXPECT_FALSE(fs::exists(f.dir / "user"));
    EXPECT_EQ(file_names(f.dir.root()), std::vector<std::string>{"shipped"});
}

INSTANTIATE_TEST_SUITE_P(
    Table, RefusedNames,
    testing::Values(BadName{"", "a name must not be empty"},
                    BadName{"../escape", "a name must not start with \".\""},
                    BadName{"..", "a name must not start with \".\""},
                    BadName{".", "a name must not start with \".\""},
                    BadName{".hidden", "a name must not start with \".\""},
                    BadName{"a/../../b", "a name must not contain \"/\" or \"\\\""},
                    BadName{"/etc/passwd", "a name must not contain \"/\" or \"\\\""},
                    BadName{"sub/dir", "a name must not contain \"/\" or \"\\\""},
                    BadName{"back\\slash", "a name must not contain \"/\" or \"\\\""},
                    BadName{"tab\there", "a name must not contain control characters"},
                    BadName{"new\nline", "a name must not contain control characters"},
                    BadName{std::string("nul\0byte", 8), "a name must not contain control characters"},
                    BadName{"del\x7f", "a name must not contain control characters"},
                    BadName{"bad\xff utf8", "a name must be valid UTF-8"},
                    BadName{"overlong \xc0\xaf", "a name must be valid UTF-8"},
                    BadName{"trailing ", "a name must not end with a space"},
                    BadName{"gold.json", "a name must not end with \".json\" or \".bak\" (give the name without the extension)"},
                    BadName{"gold.json.bak", "a name must not end with \".json\" or \".bak\" (give the name without the extension)"},
                    BadName{std::string(201, 'a'), "a name must be at most 200 bytes, this one has 201"}));

TEST(PresetNames, GoodNamesAreAccepted) {
    for (const std::string& name : std::vector<std::string>{"gold", "My gold", "Material.001", "émeraude", "金", "a..b", "x-1_2", std::string(200, 'a')})
        EXPECT_FALSE(preset_name_problem(name)) << name << ": " << *preset_name_problem(name);
}

struct Sanitised {
    std::string text, name;
};

class SanitisedNames : public testing::TestWithParam<Sanitised> {};

TEST_P(SanitisedNames, BecomeSafeNamesInsideTheLibrary) {
    const std::string name = sanitise_preset_name(GetParam().text);
    EXPECT_EQ(name, GetParam().name);
    EXPECT_FALSE(preset_name_problem(name)) << *preset_name_problem(name);
    // Whatever the text, the file lands directly in the user folder.
    TempFolder dir;
    PresetLibrary library(dir / "shipped", dir / "user");
    Preset p;
    p.material = Material{};
    const fs::path path = library.save(name, p);
    EXPECT_EQ(path.parent_path(), dir / "user");
    EXPECT_EQ(path.lexically_normal().parent_path(), (dir / "user").lexically_normal());
    EXPECT_TRUE(fs::is_regular_file(path));
    EXPECT_EQ(file_names(dir.root()), std::vector<std::string>{"user"});
}

INSTANTIATE_TEST_SUITE_P(
    Table, SanitisedNames,
    testing::Values(Sanitised{"Gold", "Gold"}, Sanitised{"../../etc/passwd", "etc-passwd"},
                    Sanitised{"..", "untitled"}, Sanitised{"", "untitled"}, Sanitised{"/", "untitled"},
                    Sanitised{"a/b\\c", "a-b-c"}, Sanitised{".hidden", "hidden"},
                    Sanitised{"tab\tand\nnewline", "tab-and-newline"}, Sanitised{"bad\xff\xfe bytes", "bad- bytes"},
                    Sanitised{"Material.001", "Material.001"}, Sanitised{"gold.json", "gold"},
                    Sanitised{"x.json .json", "x"}, Sanitised{"  spaced  ", "spaced"},
                    Sanitised{std::string(300, 'a'), std::string(200, 'a')},
                    // 199 ASCII bytes then a 2-byte character: cut before it, not inside it.
                    Sanitised{std::string(199, 'a') + "é", std::string(199, 'a')}));

TEST(ApplyPreset, AMaterialOnlyPresetKeepsTheScene) {
    Model model;
    Material& material = model.material;
    Scene& scene = model.scene;
    scene.ambient = {0.9, 0.8, 0.7};
    Preset p;
    p.material = Material{};
    p.material->shininess = 3;
    apply_preset(p, model);
    EXPECT_EQ(material.shininess, 3);
    EXPECT_EQ(scene.ambient, glm::dvec3(0.9, 0.8, 0.7));
}

TEST(ApplyPreset, ARigKeepsTheMaterialAndAFullPresetReplacesBoth) {
    Model model;
    Material& material = model.material;
    Scene& scene = model.scene;
    material.shininess = 5;
    Preset rig;
    rig.scene = Scene{};
    rig.scene->ambient = {0.1, 0.1, 0.1};
    rig.scene->lights.clear();
    apply_preset(rig, model);
    EXPECT_EQ(material.shininess, 5);
    EXPECT_EQ(scene.ambient, glm::dvec3(0.1));
    EXPECT_TRUE(scene.lights.empty());
    Preset both = rig;
    both.material = Material{};
    both.material->shininess = 9;
    both.scene->ambient = {0.3, 0.3, 0.3};
    apply_preset(both, model);
    EXPECT_EQ(material.shininess, 9);
    EXPECT_EQ(scene.ambient, glm::dvec3(0.3));
}

}  // namespace
}  // namespace shadelab
