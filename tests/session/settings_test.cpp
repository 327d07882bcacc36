// Settings persistence and crash restore.
#include "editor/session/autosave.h"
#include "editor/session/settings.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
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

// Files that are no settings file, as a new user's machine may hold them: each
// gives the defaults at once, with a problem that names the file and the
// reason, and none is read past its limit or waits for a writer.
TEST(Settings, HugeEndlessAndFifoSettingsFilesGiveTheDefaultsAndSayWhy) {
    TempDir dir;
    {
        std::ofstream huge(dir.path / "huge.ini", std::ios::binary);
        huge << "window_width = 1600\n" << std::string(1024 * 1024, '#');  // past the 1 MiB limit
    }
    std::filesystem::create_symlink("/dev/zero", dir.path / "endless.ini");
    ASSERT_EQ(mkfifo((dir.path / "fifo.ini").c_str(), 0600), 0);  // no writer: a plain read would wait forever
    std::filesystem::create_directory(dir.path / "folder.ini");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"huge.ini", "larger than the 1 MiB limit of a settings file"},
        {"endless.ini", "is a device, not a settings file"},
        {"fifo.ini", "not a settings file"},
        {"folder.ini", "directory"},
    };
    for (const auto& [name, reason] : cases) {
        std::vector<std::string> problems;
        EXPECT_EQ(load_settings(dir.path / name, &problems), Settings{}) << name;
        ASSERT_EQ(problems.size(), 1u) << name;
        EXPECT_NE(problems[0].find((dir.path / name).string()), std::string::npos) << problems[0];
        EXPECT_NE(problems[0].find(reason), std::string::npos) << problems[0];
        EXPECT_NE(problems[0].find("the editor starts with the default settings"), std::string::npos) << problems[0];
    }
    // Nor is one written back at exit: a FIFO would hold the exit until a reader came.
    EXPECT_THROW(save_settings(dir.path / "fifo.ini", Settings{}), std::exception);
    EXPECT_TRUE(std::filesystem::is_fifo(dir.path / "fifo.ini"));

    // Just under the limit still loads.
    {
        std::ofstream fits(dir.path / "fits.ini", std::ios::binary);
        fits << "window_width = 1600\n#" << std::string(1024 * 1024 - 40, '#') << "\n";
    }
    std::vector<std::string> problems;
    EXPECT_EQ(load_settings(dir.path / "fits.ini", &problems).window_width, 1600);
    EXPECT_TRUE(problems.empty());
}

TEST(Autosave, AnAutosaveThatIsAFifoOrTooLargeIsNoWorkAndSaysWhy) {
    TempDir dir;
    std::ofstream(dir.path / "session.lock") << "999999999\n";  // a crashed session
    ASSERT_EQ(mkfifo((dir.path / "autosave.json").c_str(), 0600), 0);
    std::string problem;
    EXPECT_FALSE(Autosave(dir.path).crashed_work(&problem));
    EXPECT_NE(problem.find((dir.path / "autosave.json").string()), std::string::npos) << problem;
    EXPECT_NE(problem.find("not a preset file"), std::string::npos) << problem;

    std::filesystem::remove(dir.path / "autosave.json");
    {
        std::ofstream huge(dir.path / "autosave.json", std::ios::binary);
        huge << std::string(16 * 1024 * 1024 + 1, ' ');
    }
    problem.clear();
    EXPECT_FALSE(Autosave(dir.path).crashed_work(&problem));
    EXPECT_NE(problem.find("larger than the 16 MiB limit of a preset file"), std::string::npos) << problem;

    // A FIFO where the lock belongs: no restore, and the session starts without autosave
    // rather than wait to write its pid into it.
    std::filesystem::remove(dir.path / "session.lock");
    ASSERT_EQ(mkfifo((dir.path / "session.lock").c_str(), 0600), 0);
    problem.clear();
    EXPECT_FALSE(Autosave(dir.path).crashed_work(&problem));
    EXPECT_NE(problem.find("not a settings file"), std::string::npos) << problem;
    EXPECT_THROW(Autosave(dir.path).begin_session(), std::exception);

    // A lock that is a device: read with its bound, refused, nothing to restore.
    std::filesystem::remove(dir.path / "session.lock");
    std::filesystem::create_symlink("/dev/zero", dir.path / "session.lock");
    problem.clear();
    EXPECT_FALSE(Autosave(dir.path).crashed_work(&problem));
    EXPECT_NE(problem.find("is a device"), std::string::npos) << problem;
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
