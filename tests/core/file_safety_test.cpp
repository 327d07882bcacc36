// No failure loses a file: a save killed at any moment, a full disk, a folder
// the user may not write, and an image written to a device.
#include "core/formats/atomic_file.h"
#include "core/formats/image_io.h"
#include "core/formats/preset_io.h"
#include "core/library/preset_library.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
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

// The child saves in a loop and tells the parent, through a pipe, when each save
// begins ('b') and ends ('e'). The parent waits for the first 'b' before it
// kills, so a slow start (fork, sanitizer start-up) cannot push every kill out
// of the saves, and it spreads the kills over the measured duration of one save.
// What the test exercises is then counted from the child's own reports, not
// assumed from the clock.
class SavingChild {
public:
    template <class Save>
    explicit SavingChild(Save save) {
        int fds[2];
        if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
        pid_ = fork();
        if (pid_ < 0) throw std::runtime_error("fork failed");
        if (pid_ == 0) {
            ::close(fds[0]);
            for (int i = 0;; ++i) {  // until killed
                report(fds[1], 'b');
                save(i);
                report(fds[1], 'e');
            }
        }
        ::close(fds[1]);
        reports_ = fds[0];
    }
    ~SavingChild() {
        if (pid_ > 0) kill_and_wait();
        if (reports_ >= 0) ::close(reports_);
    }
    SavingChild(const SavingChild&) = delete;
    SavingChild& operator=(const SavingChild&) = delete;

    // Blocks until the child reports `what`; false if the child died first.
    bool wait_for(char what) {
        char c = 0;
        while (::read(reports_, &c, 1) == 1) {
            last_ = c;
            if (c == what) return true;
        }
        return false;
    }
    // Kills the child and reads what it reported; true when its last report was
    // the beginning of a save, that is, when the kill landed inside one.
    bool kill_and_wait() {
        ::kill(pid_, SIGKILL);
        int status = 0;
        waitpid(pid_, &status, 0);
        pid_ = -1;
        char buffer[4096];
        ssize_t n;
        while ((n = ::read(reports_, buffer, sizeof buffer)) > 0) last_ = buffer[n - 1];
        return last_ == 'b';
    }

private:
    static void report(int fd, char what) {
        if (::write(fd, &what, 1) != 1) _exit(3);
    }
    pid_t pid_ = -1;
    int reports_ = -1;
    char last_ = 0;
};

TEST(FileSafety, ASaveKilledAtAnyMomentLeavesTheOldOrTheNewFile) {
    ScratchDir dir;
    const PresetLibrary library(dir.root / "shipped", dir.root / "user");
    const Preset a = big_preset("A"), b = big_preset("B");
    const fs::path path = library.save("victim", a);
    const std::string bytes_a = read_all(path), bytes_b = format_preset(b);
    ASSERT_NE(bytes_a, bytes_b);
    const auto save_alternately = [&](int i) { library.save("victim", i % 2 ? a : b); };

    // The duration of one save, measured in a child like the ones killed below
    // (same build, same sanitizers, same machine load).
    using Clock = std::chrono::steady_clock;
    Clock::duration save_time{};
    {
        constexpr int kTimedSaves = 20;
        SavingChild child(save_alternately);
        ASSERT_TRUE(child.wait_for('b'));
        const Clock::time_point first = Clock::now();
        for (int i = 0; i < kTimedSaves; ++i) ASSERT_TRUE(child.wait_for('e'));
        save_time = (Clock::now() - first) / kTimedSaves;
    }
    const auto save_us = std::max<std::int64_t>(
        1, std::chrono::duration_cast<std::chrono::microseconds>(save_time).count());

    std::mt19937 random(42);
    std::uniform_int_distribution<std::int64_t> delay_us(0, save_us);
    int saw_a = 0, saw_b = 0, mid_save = 0;
    constexpr int kKills = 300;
    for (int round = 0; round < kKills; ++round) {
        SavingChild child(save_alternately);
        ASSERT_TRUE(child.wait_for('b')) << "round " << round << ": the child died before saving";
        std::this_thread::sleep_for(std::chrono::microseconds(delay_us(random)));
        if (child.kill_and_wait()) ++mid_save;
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
    // A kill between one save's end and the next one's beginning is the only kind
    // that is not mid-save; the loop leaves nothing else between them.
    // How many kills land mid-save depends on the machine's load: reported, not
    // asserted (the verdict is that every file read above was whole).
    std::cout << "one save: " << save_us << " us, kills: " << kKills << ", mid-save: " << mid_save << "\n";
    // Kills that landed mid-save may leave hidden temporary files behind; the
    // library lists none of them, and still loads what is there.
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
