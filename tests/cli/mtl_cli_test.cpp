// shadelab import FILE.mtl and shadelab export-mtl, run as a user runs them.
#include "cli/run.h"

#include "core/formats/preset_io.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace shadelab {
namespace {

const std::string kHandWritten = std::string(SHADELAB_SOURCE_DIR) + "/tests/data/hand-written.mtl";

TEST(ImportCommand, MtlMakesOnePresetPerNewmtlInTheFolder) {
    TempDir dir;
    const CommandResult r = run_shadelab({"import", kHandWritten, "-o", dir.path("out")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    for (const std::string& line : {"imported \"Gold\" -> " + dir.path("out/Gold.json") + "\n",
                                   "imported \"matte red\" -> " + dir.path("out/matte red.json") + "\n",
                                   "imported \"too/bright\" -> " + dir.path("out/too-bright.json") + "\n",
                                   "imported \"Glass\" -> " + dir.path("out/Glass.json") + "\n"})
        EXPECT_NE(r.err.find("shadelab import: " + line), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("warning: " + kHandWritten + ": too/bright: Kd[0] 1.5 is outside [0,1]; using 1"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("note: \"too/bright\" is saved as the file name \"too-bright.json\""), std::string::npos) << r.err;
    const Preset gold = load_preset(dir.path("out/Gold.json"));
    EXPECT_EQ(gold.name, "Gold");
    EXPECT_EQ(gold.material->kd, glm::dvec3(0.75164, 0.60648, 0.22648));
    EXPECT_EQ(gold.material->shininess, 51.2);
    EXPECT_EQ(load_preset(dir.path("out/too-bright.json")).name, "too/bright");  // the name as in the file
    // Again: nothing is replaced without --force.
    const CommandResult again = run_shadelab({"import", kHandWritten, "-o", dir.path("out")});
    EXPECT_EQ(again.exit_code, 2);
    EXPECT_NE(again.err.find(dir.path("out/Gold.json") + ": exists; not replaced"), std::string::npos) << again.err;
    EXPECT_EQ(run_shadelab({"import", kHandWritten, "-o", dir.path("out"), "--force"}).exit_code, 0);
    EXPECT_TRUE(std::filesystem::exists(dir.path("out/Gold.json.bak")));
}

TEST(ImportCommand, WithoutAFolderGoesIntoTheUserLibrary) {
    TempDir dir;
    setenv("XDG_DATA_HOME", dir.path("data").c_str(), 1);
    const CommandResult r = run_shadelab({"import", kHandWritten});
    unsetenv("XDG_DATA_HOME");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir.path("data/shadelab/presets/matte red.json")));
}

TEST(ImportCommand, BadInputExitsTwo) {
    TempDir dir;
    const auto empty = dir.write("empty.mtl", "# nothing\n");
    CommandResult r = run_shadelab({"import", empty, "-o", dir.path("out")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab import: " + empty + ": no material (no \"newmtl NAME\" line) in the file\n");
    const auto unknown = dir.write("x.xyz", "");
    r = run_shadelab({"import", unknown});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("cannot import \".xyz\" files (known: .mtl"), std::string::npos) << r.err;
    EXPECT_EQ(run_shadelab({"import", dir.path("missing.mtl")}).exit_code, 2);
    EXPECT_FALSE(std::filesystem::exists(dir.path("out")));
}

TEST(ExportMtlCommand, ExportThenImportGivesTheSamePreset) {
    TempDir dir;
    const std::string gold = std::string(SHADELAB_SOURCE_DIR) + "/presets/materials/gold.json";
    CommandResult r = run_shadelab({"export-mtl", gold, "-o", dir.path("gold.mtl")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string mtl = read_file(dir.path("gold.mtl"));
    EXPECT_NE(mtl.find("newmtl Gold\nKa 0.24725 0.1995 0.0745\nKd 0.75164 0.60648 0.22648\n"
                       "Ks 0.628281 0.555802 0.366065\nNs 51.2\nillum 2\n"),
              std::string::npos)
        << mtl;
    r = run_shadelab({"import", dir.path("gold.mtl"), "-o", dir.path("back")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Preset original = load_preset(gold), back = load_preset(dir.path("back/Gold.json"));
    EXPECT_EQ(back.name, original.name);
    Preset a = original, b = back;
    a.description = b.description = "";
    EXPECT_EQ(format_preset(b), format_preset(a));  // the same material, byte for byte
}

TEST(ExportMtlCommand, ErrorsAndStandardOutput) {
    TempDir dir;
    const std::string rig = std::string(SHADELAB_SOURCE_DIR) + "/presets/rigs/teapots.json";
    CommandResult r = run_shadelab({"export-mtl", rig, "-o", dir.path("x.mtl")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("has no material to export"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path("x.mtl")));
    const auto bad = dir.write("bad.json", R"({"shadelab": 1, "material": {"kd": 1}})");
    EXPECT_EQ(run_shadelab({"export-mtl", bad, "-o", dir.path("x.mtl")}).exit_code, 2);
    r = run_shadelab({"export-mtl", "jade", "-o", "-"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("newmtl Jade\n"), std::string::npos) << r.out;
    const std::string gold = std::string(SHADELAB_SOURCE_DIR) + "/presets/materials/gold.json";
    EXPECT_EQ(run_shadelab({"export-mtl", gold, "-o", "/nonexistent-dir/x.mtl"}).exit_code, 1);
}

}  // namespace
}  // namespace shadelab
