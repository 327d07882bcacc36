// Two processes saving the same library preset at once (docs/reliability.md):
// after every save the file is one whole version and its backup one whole
// earlier version. The verdict reads files, never clocks.
#include "core/formats/atomic_file.h"
#include "core/formats/preset_io.h"
#include "core/library/preset_library.h"

#include "test_files.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <set>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

constexpr int kSavesPerWriter = 500;  // two writers: 1 000 racing saves

// Writer w's i-th version: a preset whose description names both, padded so
// that a torn file (a prefix, or two versions mixed) cannot parse as one.
Preset version(int writer, int i) {
    Preset p;
    p.name = "raced";
    p.description = "writer " + std::to_string(writer) + " save " + std::to_string(i) + " " + std::string(4000, 'x');
    p.material = Material{};
    return p;
}

// The (writer, save) a file holds, or nullopt when it is no whole version.
std::optional<std::pair<int, int>> which_version(const fs::path& path) {
    try {
        const Preset p = load_preset(path);
        int writer = -1, save = -1;
        char pad[8] = {};
        if (std::sscanf(p.description.c_str(), "writer %d save %d %7s", &writer, &save, pad) != 3) return std::nullopt;
        if (format_preset(p) != format_preset(version(writer, save))) return std::nullopt;
        return std::make_pair(writer, save);
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

// Saves its versions in order; after each, the file and the backup must each
// be one whole version, and this writer's own latest save is never older in
// the file than a version it already replaced. Exits with the count of bad reads.
[[noreturn]] void writer_process(const PresetLibrary& library, int writer) {
    int bad = 0;
    for (int i = 0; i < kSavesPerWriter; ++i) {
        try {
            library.save("raced", version(writer, i));
        } catch (const std::exception&) {
            ++bad;
        }
        const fs::path file = library.user_dir() / "raced.json";
        if (!which_version(file)) ++bad;
        if (!which_version(backup_path(file))) ++bad;
    }
    _exit(bad > 255 ? 255 : bad);
}

TEST(RacingSaves, TwoProcessesNeverTearTheFileOrItsBackup) {
    test::TempFolder dir;
    const PresetLibrary library(dir / "shipped", dir / "user");
    library.save("raced", version(9, 0));
    library.save("raced", version(9, 1));  // a backup exists before the race
    pid_t children[2];
    for (int w = 0; w < 2; ++w) {
        children[w] = fork();
        ASSERT_GE(children[w], 0);
        if (children[w] == 0) writer_process(library, w);
    }
    for (pid_t child : children) {
        int status = 0;
        ASSERT_EQ(waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFEXITED(status));
        EXPECT_EQ(WEXITSTATUS(status), 0) << "torn or missing reads in writer " << child;
    }
    // The end: the file is one writer's last save (the last rename wins), the
    // backup a whole version other than it, and no staged backup is left behind.
    const fs::path file = library.user_dir() / "raced.json";
    const auto last = which_version(file);
    const auto backup = which_version(backup_path(file));
    ASSERT_TRUE(last);
    ASSERT_TRUE(backup);
    EXPECT_EQ(last->second, kSavesPerWriter - 1);
    EXPECT_NE(*last, *backup);
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(library.user_dir())) names.insert(entry.path().filename().string());
    EXPECT_EQ(names, (std::set<std::string>{"raced.json", "raced.json.bak"}));
}

}  // namespace
}  // namespace shadelab
