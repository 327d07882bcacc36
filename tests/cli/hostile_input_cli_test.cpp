// Hostile inputs as a new user might give them (docs/reliability.md): each is
// refused with exit code 2 and a message naming the file, quickly and without
// running out of stack or memory.
#include "cli/run.h"

#include "core/formats/mtl_io.h"

#include <gtest/gtest.h>

#include <fcntl.h>

namespace shadelab {
namespace {

std::string deep_preset() {
    return R"({"shadelab": 1, "material": )" + std::string(200000, '[') + std::string(200000, ']') + "}";
}

TEST(HostileInputs, DeeplyNestedPresetIsRefusedNotACrash) {
    TempDir dir;
    const std::string deep = dir.write("deep.json", deep_preset());
    CommandResult r = run_shadelab({"render", deep, "-o", dir.path("deep.png")});
    EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 300);
    EXPECT_NE(r.err.find(deep + ": line 1, column 92: invalid JSON: nested deeper than 64 levels"), std::string::npos)
        << r.err.substr(0, 300);
    EXPECT_LT(r.err.size(), 1000u);
    r = run_shadelab({"preset", "validate", deep});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("nested deeper than 64 levels"), std::string::npos) << r.err.substr(0, 300);
    EXPECT_LT(r.err.size(), 1000u);
}

TEST(HostileInputs, DevicesAsFilesAreRefused) {
    TempDir dir;
    CommandResult r = run_shadelab({"render", "/dev/zero", "-o", dir.path("z.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("/dev/zero: is a device, not a preset file: refused"), std::string::npos) << r.err;
    r = run_shadelab({"preset", "validate", "/dev/zero"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("/dev/zero: is a device, not a preset file: refused"), std::string::npos) << r.err;
    // A link to a device is the device.
    std::filesystem::create_symlink("/dev/zero", dir.path("zero.mtl"));
    r = run_shadelab({"import", dir.path("zero.mtl"), "-o", dir.path("out")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(dir.path("zero.mtl") + ": is a device, not a MTL file: refused"), std::string::npos) << r.err;
}

TEST(HostileInputs, EndlessStandardInputIsBounded) {
    TempDir dir;
    const CommandResult r = run_shadelab_with_stdin_file({"render", "-", "-o", dir.path("z.png")}, "/dev/zero");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab render: standard input: larger than the 16 MiB limit of a preset file (docs/reliability.md)\n");
    EXPECT_FALSE(std::filesystem::exists(dir.path("z.png")));
}

TEST(HostileInputs, AnOversizedRenderIsRefusedAndTheBatchGoesOn) {
    TempDir dir;
    const std::string small = dir.write("small.json", R"({"shadelab": 1, "scene": {"render": {"width": 16, "height": 16}}})");
    const std::string huge = dir.write("huge.json", R"({"shadelab": 1, "scene": {"render": {"width": 8192, "height": 8192},
        "mesh": {"shape": "sphere", "stacks": 2048, "slices": 2048}}})");
    CommandResult r = run_shadelab({"render", huge, small, "-o", dir.path("{name}.png"), "-q", "--max-memory", "4G"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(huge + ": the render needs about "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(8192x8192, 8388608 triangles), more than the --max-memory budget of 4.0 GiB (docs/reliability.md)"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir.path("small.png")));
    EXPECT_FALSE(std::filesystem::exists(dir.path("huge.png")));
    // The command line's own request, over a smaller budget.
    r = run_shadelab({"render", small, "--size", "8192", "--set", "scene.mesh.stacks=2048", "--set", "scene.mesh.slices=2048",
                      "--max-memory", "2G", "-o", dir.path("big.png"), "-q"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("more than the --max-memory budget of 2.0 GiB"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path("big.png")));
    // A budget that fits renders.
    r = run_shadelab({"render", small, "--max-memory", "64M", "-o", dir.path("fits.png"), "-q"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = run_shadelab({"render", small, "--max-memory", "lots", "-o", dir.path("x.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("expected a size such as 4G"), std::string::npos) << r.err;
}

TEST(HostileInputs, MtlNamesWithBlanksAreOneWord) {
    TempDir dir;
    const std::string preset = dir.write("rubber.json", R"({"shadelab": 1, "name": "Black rubber",
        "material": {"kd": [0.02, 0.02, 0.02], "ks": [0.1, 0.1, 0.1]}})");
    CommandResult r = run_shadelab({"export-mtl", preset, "-o", dir.path("rubber.mtl")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "shadelab export-mtl: wrote " + dir.path("rubber.mtl") + " (newmtl Black_rubber)\n");
    const std::string mtl = read_file(dir.path("rubber.mtl"));
    EXPECT_NE(mtl.find("# name: Black rubber\nnewmtl Black_rubber\n"), std::string::npos) << mtl;
    r = run_shadelab({"import", dir.path("rubber.mtl"), "-o", dir.path("back")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(load_mtl(dir.path("rubber.mtl"))[0].name, "Black rubber");
}

}  // namespace
}  // namespace shadelab
