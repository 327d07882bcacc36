// What shadelab loads to start (docs/startup.md): commands that write PNG or
// no image never load OpenImageIO; the formats that need it load its module,
// and a missing module is a clear error, not a crash. The dynamic loader's own
// trace (LD_DEBUG=files) says which libraries a run opened.
#include "cli/run.h"

#include "core/formats/image_io.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace shadelab {
namespace {

// Sets an environment variable for the children run while it lives.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const std::string& value) : name_(name) { setenv(name, value.c_str(), 1); }
    ~ScopedEnv() { unsetenv(name_); }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
};

const std::string kGold = std::string(SHADELAB_SOURCE_DIR) + "/presets/materials/gold.json";

bool loaded_openimageio(const CommandResult& r) {
    return r.err.find("libOpenImageIO") != std::string::npos || r.err.find("libshadelab_oiio") != std::string::npos;
}

TEST(Startup, VersionPresetsAndPngLoadNoOpenImageIO) {
    TempDir dir;
    const ScopedEnv trace("LD_DEBUG", "files");
    const std::vector<std::vector<std::string>> commands = {
        {"--version"},
        {"preset", "list"},
        {"preset", "validate", kGold},
        {"render", kGold, "-o", dir.path("gold.png"), "--size", "32"},
        {"render", kGold, "-o", dir.path("gold16.png"), "--size", "32", "--bits", "16"},
    };
    for (const auto& args : commands) {
        const CommandResult r = run_shadelab(args);
        EXPECT_EQ(r.exit_code, 0) << args[0] << "\n" << r.err.substr(0, 2000);
        // The trace itself is there: the check below would pass for the wrong reason otherwise.
        EXPECT_NE(r.err.find("libpng16"), std::string::npos) << args[0];
        EXPECT_FALSE(loaded_openimageio(r)) << args[0];
    }
    const CommandResult back = run_shadelab({"import", dir.path("gold.png")});
    EXPECT_EQ(back.exit_code, 0) << back.err.substr(0, 2000);
    EXPECT_FALSE(loaded_openimageio(back));
    EXPECT_NE(back.out.find("\"name\": \"Gold\""), std::string::npos);
}

TEST(Startup, ExrLoadsTheModuleAndWrites) {
    TempDir dir;
    CommandResult r;
    {
        const ScopedEnv trace("LD_DEBUG", "files");
        r = run_shadelab({"render", kGold, "-o", dir.path("gold.exr"), "--size", "24"});
    }
    ASSERT_EQ(r.exit_code, 0) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find("libshadelab_oiio.so"), std::string::npos);
    EXPECT_NE(r.err.find("libOpenImageIO"), std::string::npos);
    const Image image = read_image(dir.path("gold.exr"));
    EXPECT_EQ(image.width, 24);
    EXPECT_EQ(image.height, 24);
    const CommandResult back = run_shadelab({"import", dir.path("gold.exr")});
    EXPECT_EQ(back.exit_code, 0) << back.err;
    EXPECT_NE(back.out.find("\"name\": \"Gold\""), std::string::npos);
}

TEST(Startup, AMissingModuleNamesTheFormatAndThePath) {
    TempDir dir;
    const std::string module = dir.path("nowhere/libshadelab_oiio.so");
    const ScopedEnv missing("SHADELAB_OIIO_MODULE", module);
    const CommandResult r = run_shadelab({"render", kGold, "-o", dir.path("gold.exr"), "--size", "16"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(".exr"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(module), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path("gold.exr")));
    // PNG needs no module.
    const CommandResult png = run_shadelab({"render", kGold, "-o", dir.path("gold.png"), "--size", "16"});
    EXPECT_EQ(png.exit_code, 0) << png.err;
    EXPECT_TRUE(std::filesystem::exists(dir.path("gold.png")));
}

}  // namespace
}  // namespace shadelab
