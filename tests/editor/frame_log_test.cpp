// --frame-log: the documented columns, a line per frame, a clear error for a
// file that cannot be written.
#include "editor/frame_log.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace shadelab::editor {
namespace {

std::filesystem::path temp_dir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "shadelab-frame-log-XXXXXX").string();
    return mkdtemp(pattern.data());
}

TEST(FrameLog, ALineHasTheColumnsInTheDocumentedOrder) {
    FrameRecord r;
    r.frame = 41;
    r.time_ms = 1234.5;
    r.submitted = 17;
    r.interactive = true;
    r.shown = 16;
    r.coarse = false;
    r.width = 512;
    r.height = 384;
    r.render_ms = 2.25;
    EXPECT_EQ(format_frame(r), "41 1234.500 17 1 16 0 512 384 2.250");
    EXPECT_EQ(format_frame(FrameRecord{}), "0 0.000 0 0 0 0 0 0 0.000");
}

TEST(FrameLog, WritesTheHeaderAndALinePerFrameAsItGoes) {
    const std::filesystem::path dir = temp_dir(), file = dir / "frames.txt";
    {
        FrameLog log(file);
        FrameRecord r;
        r.frame = 0;
        log.write(r);
        r.frame = 1;
        r.shown = 1;
        r.coarse = true;
        log.write(r);
        // Flushed: readable while the log is still open (the editor may be killed).
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        EXPECT_EQ(text.str(),
                  "# frame time_ms submitted interactive shown coarse width height render_ms\n"
                  "0 0.000 0 0 0 0 0 0 0.000\n"
                  "1 0.000 0 0 1 1 0 0 0.000\n");
    }
    std::filesystem::remove_all(dir);
}

TEST(FrameLog, AFileThatCannotBeWrittenIsAnErrorNamingIt) {
    const std::filesystem::path dir = temp_dir(), file = dir / "no-such-folder" / "frames.txt";
    try {
        FrameLog log(file);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shadelab::editor
