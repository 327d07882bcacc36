// Settings persistence and crash restore.
#include "editor/session/autosave.h"
#include "editor/session/settings.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace shadelab::editor {
namespace {

struct TempDir {
    std::filesystem::path path;
    TempDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "shadelab-editor-XXXXXX").string();
        path = mkdtemp(pattern.data());
    }
    ~TempDir() { std::filesystem::remove_all(path); }
};

TEST(Settings, RoundTrip) {
    TempDir dir;
    Settings s;
    s.window_width = 1600;
    s.window_height = 900;
    s.last_preset = "/home/u/presets/gold.json";
    s.wireframe = true;
    s.browse_directory = "/tmp";
    save_settings(dir.path / "settings.ini", s);
    std::vector<std::string> problems;
    EXPECT_EQ(load_settings(dir.path / "settings.ini", &problems), s);
    EXPECT_TRUE(problems.empty());
}

TEST(Settings, MissingFileGivesDefaultsAndBadLinesAreReported) {
    TempDir dir;
    EXPECT_EQ(load_settings(dir.path / "none.ini"), Settings{});
    std::ofstream(dir.path / "bad.ini") << "window_width = huge\nwireframe = maybe\nwho = me\nnonsense\nwindow_height = 700\n";
    std::vector<std::string> problems;
    const Settings s = load_settings(dir.path / "bad.ini", &problems);
    EXPECT_EQ(s.window_width, Settings{}.window_width);
    EXPECT_EQ(s.window_height, 700);
    ASSERT_EQ(problems.size(), 4u);
    EXPECT_EQ(problems[0], "bad.ini:1: window_width: expected 320..16384");
    EXPECT_EQ(problems[2], "bad.ini:3: unknown key who");
}

TEST(Settings, ConfigDirectoryFollowsXdg) {
    TempDir dir;
    setenv("XDG_CONFIG_HOME", dir.path.c_str(), 1);
    EXPECT_EQ(config_directory(), dir.path / "shadelab");
    EXPECT_TRUE(std::filesystem::is_directory(dir.path / "shadelab"));
}

TEST(Autosave, ACleanExitLeavesNothingToRestore) {
    TempDir dir;
    {
        Autosave a(dir.path);
        EXPECT_FALSE(a.crashed_work());
        a.begin_session();
        a.save("{\"shadelab\": 1}\n");
        a.end_session();
    }
    EXPECT_FALSE(Autosave(dir.path).crashed_work());
}

TEST(Autosave, ASessionWhoseProcessIsGoneIsACrash) {
    TempDir dir;
    Autosave a(dir.path);
    a.begin_session();
    a.save("{\"shadelab\": 1, \"name\": \"work\"}\n");
    // The session's process died without end_session(): a pid that is not running.
    std::ofstream(dir.path / "session.lock") << "999999999\n";
    const std::optional<std::string> work = Autosave(dir.path).crashed_work();
    ASSERT_TRUE(work);
    EXPECT_EQ(*work, "{\"shadelab\": 1, \"name\": \"work\"}\n");
}

TEST(Autosave, ARunningSessionIsNotACrash) {
    TempDir dir;
    Autosave a(dir.path);
    a.begin_session();
    a.save("{}");
    std::ofstream(dir.path / "session.lock") << getppid() << "\n";  // another live process
    EXPECT_FALSE(Autosave(dir.path).crashed_work());
}

}  // namespace
}  // namespace shadelab::editor
