#include "core/formats/atomic_file.h"

#include "test_files.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>

namespace shadelab {
namespace {

using test::file_names;
using test::slurp;
using test::spit;
using test::TempFolder;

// While alive, no file of this process may grow beyond `bytes`: a write past
// the limit fails with EFBIG, as a full disk fails with ENOSPC. Works as root,
// where an unwritable folder would not stop anything.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &saved_);
        old_handler_ = std::signal(SIGXFSZ, SIG_IGN);  // else the kernel kills the process
        rlimit limit = saved_;
        limit.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, old_handler_);
    }

private:
    rlimit saved_{};
    void (*old_handler_)(int) = nullptr;
};

TEST(AtomicFile, WritesANewFileAndReplacesAnOldOne) {
    TempFolder dir;
    write_file_atomically(dir / "a.txt", "first");
    EXPECT_EQ(slurp(dir / "a.txt"), "first");
    write_file_atomically(dir / "a.txt", "second, longer");
    EXPECT_EQ(slurp(dir / "a.txt"), "second, longer");
    EXPECT_EQ(file_names(dir.root()), std::vector<std::string>{"a.txt"});  // no temporary file left
}

TEST(AtomicFile, KeepsThePreviousVersionAsABackup) {
    TempFolder dir;
    AtomicWriteOptions keep;
    keep.keep_backup = true;
    write_file_atomically(dir / "p.json", "v1", keep);
    EXPECT_FALSE(std::filesystem::exists(dir / "p.json.bak"));  // nothing to back up yet
    write_file_atomically(dir / "p.json", "v2", keep);
    write_file_atomically(dir / "p.json", "v3", keep);
    EXPECT_EQ(slurp(dir / "p.json"), "v3");
    EXPECT_EQ(slurp(dir / "p.json.bak"), "v2");
    EXPECT_EQ(backup_path(dir / "p.json"), dir / "p.json.bak");
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileWhole) {
    TempFolder dir;
    const std::string old_text = "the old contents, which must survive\n";
    spit(dir / "p.json", old_text);
    const std::string big(64 * 1024, 'x');
    try {
        FileSizeLimit limit(4096);  // the write fails midway: 4 KiB of 64 KiB written
        AtomicWriteOptions keep;
        keep.keep_backup = true;
        write_file_atomically(dir / "p.json", big, keep);
        FAIL() << "the write should have failed";
    } catch (const AtomicFileError& e) {
        EXPECT_EQ(e.path(), dir / "p.json");
        EXPECT_NE(std::string(e.what()).find("cannot write: File too large"), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(dir / "p.json"), old_text);
    EXPECT_EQ(file_names(dir.root()), std::vector<std::string>{"p.json"});  // no temp, no backup of a failed save
}

TEST(AtomicFile, AMissingFolderIsAClearError) {
    TempFolder dir;
    try {
        write_file_atomically(dir / "no-such-folder" / "p.json", "x");
        FAIL();
    } catch (const AtomicFileError& e) {
        EXPECT_NE(std::string(e.what()).find("cannot create a temporary file in"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
    }
}

TEST(AtomicFile, ADirectoryIsNotReplaced) {
    TempFolder dir;
    std::filesystem::create_directory(dir / "d.json");
    EXPECT_THROW(write_file_atomically(dir / "d.json", "x"), AtomicFileError);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "d.json"));
}

TEST(AtomicFile, AnUncommittedWriterLeavesNothing) {
    TempFolder dir;
    spit(dir / "out.png", "old");
    {
        AtomicFile file(dir / "out.png");
        EXPECT_EQ(file.temp_path().parent_path(), dir.root());
        EXPECT_EQ(file.temp_path().extension(), ".png");  // libraries choose the format by extension
        spit(file.temp_path(), "half written");
        // no commit: an exception or an early return
    }
    EXPECT_EQ(slurp(dir / "out.png"), "old");
    EXPECT_EQ(file_names(dir.root()), std::vector<std::string>{"out.png"});
}

TEST(AtomicFile, ACommittedWriterReplacesTheTargetAndKeepsItsMode) {
    TempFolder dir;
    spit(dir / "out.txt", "old");
    std::filesystem::permissions(dir / "out.txt", std::filesystem::perms(0640));
    AtomicFile file(dir / "out.txt");
    spit(file.temp_path(), "new");
    file.commit();
    EXPECT_EQ(slurp(dir / "out.txt"), "new");
    struct stat st {};
    ASSERT_EQ(stat((dir / "out.txt").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
    EXPECT_EQ(file_names(dir.root()), std::vector<std::string>{"out.txt"});
}

}  // namespace
}  // namespace shadelab
