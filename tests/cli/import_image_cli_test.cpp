// The preset travels inside the images shadelab render writes, and
// shadelab import IMAGE brings it back.
#include "cli/run.h"

#include "core/formats/image_io.h"
#include "core/formats/preset_io.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

const char* kPreset = R"({"shadelab": 1, "name": "Round trip é", "description": "with \"quotes\"\nand a newline",
  "material": {"ka": [0.1, 0.2, 0.3], "kd": [0.4, 0.5, 0.6], "ks": [0.7, 0.8, 0.9], "shininess": 12.5},
  "scene": {"ambient": [0.25, 0.25, 0.25],
            "lights": [{"type": "point", "position": [1, 2, 3], "diffuse": [2, 2, 2], "attenuation": {"c1": 0, "c2": 0.5, "c3": 0.125}}],
            "render": {"width": 16, "height": 12, "shading": "gouraud", "specular_model": "blinn-phong"}}})";

TEST(ImportImage, PngAndExrCarryThePresetBack) {
    TempDir dir;
    const std::string file = dir.write("p.json", kPreset);
    const std::string expected = format_preset(parse_preset(kPreset, "p.json"));
    for (const char* ext : {"png", "exr"}) {
        const std::string image = dir.path(std::string("p.") + ext);
        ASSERT_EQ(run_shadelab({"render", file, "-o", image}).exit_code, 0);
        // The metadata itself, read back through OpenImageIO.
        const std::optional<std::string> stored = read_preset_metadata(image);
        ASSERT_TRUE(stored) << ext;
        EXPECT_EQ(*stored, expected) << ext;
        // ... and through the command, to a file and to standard output.
        const std::string back = dir.path(std::string("back_") + ext + ".json");
        const CommandResult r = run_shadelab({"import", image, "-o", back});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(read_file(back), expected) << ext;
        const CommandResult out = run_shadelab({"import", image});
        EXPECT_EQ(out.exit_code, 0);
        EXPECT_EQ(out.out, expected);
    }
}

TEST(ImportImage, TheImportedPresetRendersTheSameImage) {
    TempDir dir;
    const std::string file = dir.write("p.json", kPreset);
    ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path("a.png"), "--set", "material.shininess=99"}).exit_code, 0);
    ASSERT_EQ(run_shadelab({"import", dir.path("a.png"), "-o", dir.path("a.json")}).exit_code, 0);
    EXPECT_EQ(load_preset(dir.path("a.json")).material->shininess, 99.0);  // the overrides are in it
    ASSERT_EQ(run_shadelab({"render", dir.path("a.json"), "-o", dir.path("b.png")}).exit_code, 0);
    EXPECT_EQ(read_file(dir.path("a.png")).size(), read_file(dir.path("b.png")).size());
    const Image a = read_image(dir.path("a.png")), b = read_image(dir.path("b.png"));
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    for (std::size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]);
}

TEST(ImportImage, Errors) {
    TempDir dir;
    const std::string file = dir.write("p.json", kPreset);
    ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path("p.jpg")}).exit_code, 0);
    CommandResult r = run_shadelab({"import", dir.path("p.jpg")});  // JPEG keeps no metadata: no importer for it
    EXPECT_EQ(r.exit_code, 2);
    // A PNG from elsewhere (here: re-encoded without the metadata).
    write_image(dir.path("plain.png"), read_image(dir.path("p.jpg")));
    r = run_shadelab({"import", dir.path("plain.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("carries no Shadelab preset"), std::string::npos) << r.err;
    r = run_shadelab({"import", dir.path("missing.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;
    r = run_shadelab({"import", dir.write("x.unknown", "data")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("cannot import \".unknown\" files"), std::string::npos) << r.err;
    ASSERT_EQ(run_shadelab({"render", file, "-o", dir.path("p.png")}).exit_code, 0);
    r = run_shadelab({"import", dir.path("p.png"), "-o", dir.path("no/such/folder/p.json")});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(run_shadelab({"import", "--help"}).out.find("Examples:"), std::string::npos);
}

}  // namespace
}  // namespace shadelab
