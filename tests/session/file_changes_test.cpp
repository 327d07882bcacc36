// Another writer changes the preset open in the editor (docs/reliability.md):
// the session notices, refuses to overwrite without being told to, and can
// reload. Changes are made by replacing the file (a new inode) or changing its
// size, so that no verdict rests on a clock's resolution.
#include "editor/session/session.h"

#include "core/formats/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace shadelab::editor {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMine = R"({"shadelab": 1, "name": "Mine", "material": {"shininess": 10}})";
constexpr const char* kTheirs = R"({"shadelab": 1, "name": "Theirs", "material": {"shininess": 77}})";

class FileChanges : public testing::Test {
protected:
    void SetUp() override {
        root = fs::temp_directory_path() / ("shadelab-changes-" + std::to_string(getpid()) + "-" +
                                            testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root);
        fs::create_directories(root / "shipped");
        fs::create_directories(root / "user");
        session.emplace(PresetLibrary(root / "shipped", root / "user"), Settings{});
        session->refresh_library();
    }
    void TearDown() override { fs::remove_all(root); }
    static std::string read(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    fs::path root;
    std::optional<Session> session;
};

TEST_F(FileChanges, AFileReplacedByAnotherWriterIsNoticedAndNotOverwritten) {
    const fs::path file = root / "mine.json";
    write_file_atomically(file, kMine);
    ASSERT_TRUE(session->open(file));
    EXPECT_FALSE(session->file_changed_on_disk());
    session->document().model().material.shininess = 20;  // an edit of ours

    write_file_atomically(file, kTheirs);  // another process saves
    EXPECT_TRUE(session->file_changed_on_disk());
    EXPECT_EQ(session->save(), Session::SaveOutcome::changed_on_disk);
    EXPECT_EQ(read(file), kTheirs);  // their change is untouched
    EXPECT_TRUE(session->document().dirty());

    // Overwrite, asked for: ours is written, and the new file is what we know.
    EXPECT_EQ(session->save(true), Session::SaveOutcome::saved);
    EXPECT_NE(read(file).find("\"shininess\": 20"), std::string::npos) << read(file);
    EXPECT_FALSE(session->file_changed_on_disk());
    EXPECT_EQ(session->save(), Session::SaveOutcome::saved);  // our own save is no change
}

TEST_F(FileChanges, ReloadTakesTheOtherWritersVersion) {
    const fs::path file = root / "mine.json";
    write_file_atomically(file, kMine);
    ASSERT_TRUE(session->open(file));
    session->document().model().material.shininess = 20;
    std::ofstream(file, std::ios::app) << "\n\n";  // an edit in place: the size changes
    EXPECT_TRUE(session->file_changed_on_disk());
    ASSERT_TRUE(session->reload());
    EXPECT_EQ(session->document().model().material.shininess, 10.0);
    EXPECT_FALSE(session->document().dirty());
    EXPECT_FALSE(session->file_changed_on_disk());
}

TEST_F(FileChanges, ALibraryPresetSavedByAnotherProcess) {
    Preset mine;
    mine.name = "shared";
    mine.material = Material{};
    const fs::path file = session->library().save("shared", mine);
    session->refresh_library();
    ASSERT_TRUE(session->open(file));
    ASSERT_EQ(session->library_name(), "shared");
    Preset theirs = mine;
    theirs.material->shininess = 99;
    PresetLibrary(root / "shipped", root / "user").save("shared", theirs);
    EXPECT_TRUE(session->file_changed_on_disk());
    EXPECT_EQ(session->save(), Session::SaveOutcome::changed_on_disk);
    EXPECT_EQ(load_preset(file).material->shininess, 99.0);
    // A deleted file is a change too.
    fs::remove(file);
    EXPECT_TRUE(session->file_changed_on_disk());
}

TEST_F(FileChanges, AnUntitledDocumentHasNoFileToWatch) {
    EXPECT_FALSE(session->file_changed_on_disk());
    EXPECT_FALSE(session->reload());
    EXPECT_EQ(file_stamp(root / "none.json"), FileStamp{});
    EXPECT_TRUE(file_stamp(root).exists);
}

}  // namespace
}  // namespace shadelab::editor
