// No failure loses a file: a save killed at any moment, a full disk, a folder
// the user may not write, and an image written to a device.
#include "core/atomic_file.h"
#include "core/image_io.h"
#include "core/preset.h"
#include "core/preset_library.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

struct ScratchDir {
    fs::path root;
    ScratchDir() {
        std::string pattern = (fs::temp_directory_path() / "shadelab-safety-XXXXXX").string();
        root = mkdtemp(pattern.data());
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::permissions(root, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(root, ec);
    }
};

std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A preset padded to a size that takes a while to write, so kills land mid-save.
Preset big_preset(const std::string& label) {
    Preset p;
    p.name = label;
    p.description = std::string(128 * 1024, label[0]);
    p.material = Material{};
    p.scene = Scene{};
    return p;
}

TEST(FileSafety, ASaveKilledAtAnyMomentLeavesTheOldOrTheNewFile) {
    ScratchDir dir;
    const PresetLibrary library(dir.root / "shipped", dir.root / "user");
    const Preset a = big_preset("A"), b = big_preset("B");
    const fs::path path = library.save("victim", a);
    const std::string bytes_a = read_all(path), bytes_b = format_preset(b);
    ASSERT_NE(bytes_a, bytes_b);

    std::mt19937 random(42);
    std::uniform_int_distribution<int> delay_us(0, 4000);
    int saw_a = 0, saw_b = 0;
    constexpr int kKills = 300;
    for (int round = 0; round < kKills; ++round) {
        const pid_t child = fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            for (int i = 0;; ++i) library.save("victim", i % 2 ? a : b);  // until killed
        }
        std::this_thread::sleep_for(std::chrono::microseconds(delay_us(random)));
        kill(child, SIGKILL);
        int status = 0;
        waitpid(child, &status, 0);
        const std::string now = read_all(path);
        ASSERT_TRUE(now == bytes_a || now == bytes_b) << "round " << round << ": " << now.size() << " bytes";
        (now == bytes_a ? saw_a : saw_b)++;
        // The backup, when there is one, is a whole version too.
        if (fs::exists(backup_path(path))) {
            const std::string backup = read_all(backup_path(path));
            ASSERT_TRUE(backup == bytes_a || backup == bytes_b) << "round " << round;
        }
    }
    EXPECT_EQ(saw_a + saw_b, kKills);
    // Kills that landed mid-save leave their hidden temporary files behind; the
    // library lists none of them, and still loads what is there.
    int interrupted = 0;
    for (const auto& entry : fs::directory_iterator(library.user_dir()))
        if (entry.path().filename().string().rfind(".victim.tmp-", 0) == 0) ++interrupted;
    std::cout << "kills: " << kKills << ", interrupted mid-save: " << interrupted << "\n";
    EXPECT_GT(interrupted, 0);
    const std::vector<LibraryEntry> entries = library.list();
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].name, "victim");
    EXPECT_NO_THROW(library.load("victim"));
}

TEST(FileSafety, AFullDeviceGivesAClearError) {
    try {
        write_file_atomically("/dev/full", "some bytes");
        FAIL() << "writing to /dev/full succeeded";
    } catch (const AtomicFileError& e) {
        EXPECT_EQ(std::string(e.what()), "/dev/full: cannot write: No space left on device");
    }
    EXPECT_TRUE(fs::is_character_file("/dev/full"));  // the device itself is never replaced

    Image image(4, 4, glm::vec3(0.5f));
    EXPECT_THROW(write_image("/dev/full", image), ImageIoError);  // written as PNG: ENOSPC is reported
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(FileSafety, WritingToDevNullSucceedsAndLeavesTheDevice) {
    write_file_atomically("/dev/null", "discarded");
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// Runs `body` as an unprivileged user when this test runs as root (CI does), so
// that file permissions apply. Returns the child's exit code.
template <class Body>
int as_unprivileged_user(Body body) {
    const pid_t child = fork();
    if (child == 0) {
        if (getuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(100);
        _exit(body());
    }
    int status = 0;
    waitpid(child, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 200;
}

TEST(FileSafety, AReadOnlyFolderGivesAClearErrorAndKeepsTheFile) {
    ScratchDir dir;
    const fs::path folder = dir.root / "read-only";
    fs::create_directory(folder);
    const fs::path file = folder / "keep.json";
    write_file_atomically(file, "original\n");
    fs::permissions(dir.root, fs::perms::all, fs::perm_options::add);  // reachable by the unprivileged user
    fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    const int code = as_unprivileged_user([&] {
        try {
            write_file_atomically(file, "replacement\n");
            return 1;
        } catch (const AtomicFileError& e) {
            const std::string message = e.what();
            const bool names_file = message.rfind(file.string() + ": cannot create a temporary file in", 0) == 0;
            const bool says_why = message.find("Permission denied") != std::string::npos;
            return names_file && says_why ? 0 : 2;
        }
    });
    EXPECT_EQ(code, 0);
    EXPECT_EQ(read_all(file), "original\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);  // no temporary left
}

}  // namespace
}  // namespace shadelab
