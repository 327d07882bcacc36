// The shadelab executable run as a user runs it: exit codes, messages, files.
#include "cli/run.h"

#include "core/formats/image_io.h"
#include "core/formats/mesh_source.h"
#include "core/formats/preset_io.h"
#include "core/render/renderer.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include <cstdint>
#include <fstream>

namespace shadelab {
namespace {

TEST(RenderCommand, WritesThePngAFreshRenderProduces) {
    TempDir dir;
    const auto preset = dir.write("gold.json", R"({"shadelab": 1, "material": {"shininess": 20},
        "scene": {"render": {"width": 40, "height": 30}}})");
    const CommandResult r = run_shadelab({"render", preset, "-o", dir.path("gold.png")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Image png = read_image(dir.path("gold.png"));
    ASSERT_EQ(png.width, 40);
    ASSERT_EQ(png.height, 30);
    // The same frame rendered here through the library, quantised as round(255 I).
    const Preset p = load_preset(preset);
    Renderer renderer;
    const Image expected = apply_overflow(renderer.render(*p.material, *p.scene, build_mesh(p.scene->mesh)), Overflow::clamp);
    for (std::size_t i = 0; i < png.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(to_display_byte(png.pixels[i][c]), to_display_byte(expected.pixels[i][c]));
}

// The PNG's chunks, read by hand: the bytes are display values, tagged sRGB, so a
// viewer shows them as the editor does (a gAMA of 1.0 would make it brighten them).
TEST(RenderCommand, PngIsTaggedAsDisplayValues) {
    TempDir dir;
    const auto preset = dir.write("p.json", R"({"shadelab": 1, "scene": {"render": {"width": 8, "height": 8}}})");
    ASSERT_EQ(run_shadelab({"render", preset, "-o", dir.path("p.png")}).exit_code, 0);
    const std::string png = read_file(dir.path("p.png"));
    ASSERT_EQ(png.substr(1, 3), "PNG");
    bool srgb = false;
    std::uint32_t gamma = 0;
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const auto byte = [&](std::size_t i) { return std::uint32_t(static_cast<unsigned char>(png[i])); };
        const std::uint32_t length = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
        const std::string type = png.substr(at + 4, 4);
        if (type == "sRGB") srgb = true;
        if (type == "gAMA") gamma = byte(at + 8) << 24 | byte(at + 9) << 16 | byte(at + 10) << 8 | byte(at + 11);
        at += 12 + length;
    }
    EXPECT_TRUE(srgb);
    EXPECT_NE(gamma, 100000u) << "gAMA 1.0 (linear) would wash the image out in viewers";
}

TEST(RenderCommand, OverridesAndStats) {
    TempDir dir;
    const auto preset = dir.write("p.json", R"({"shadelab": 1})");
    const CommandResult r = run_shadelab({"render", preset, "-o", dir.path("p.png"), "--width", "64", "--height", "32",
                                          "--shading", "gouraud", "--specular-model", "blinn-phong", "--viewer",
                                          "infinite", "--overflow", "normalize", "--repeat", "3", "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // One JSON line naming the input and the output (2*96*47 triangles, 64*32 pixels).
    ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    const nlohmann::json stats = nlohmann::json::parse(r.out);
    EXPECT_EQ(stats["input"], preset);
    EXPECT_EQ(stats["path"], dir.path("p.png"));
    EXPECT_GE(stats["median_ms"].get<double>(), 0.0);
    EXPECT_EQ(stats["triangles"], 9024);
    EXPECT_EQ(stats["pixels"], 2048);
    EXPECT_EQ(read_image(dir.path("p.png")).width, 64);
}

TEST(RenderCommand, HelpPrintsUsage) {
    const CommandResult r = run_shadelab({"--help"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("render"), std::string::npos);
}

// With no subcommand shadelab opens the editor; with no display it says so.
TEST(RenderCommand, NoArgumentsWithoutADisplayExplains) {
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    const CommandResult r = run_shadelab({});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("shadelab --help"), std::string::npos) << r.err;
}

struct BadInput {
    const char* text;
    const char* message;
};

class RenderCommandErrors : public testing::TestWithParam<BadInput> {};

TEST_P(RenderCommandErrors, ExitTwoWithTheExactMessageAndNoImage) {
    TempDir dir;
    const auto preset = dir.write("bad.json", GetParam().text);
    const CommandResult r = run_shadelab({"render", preset, "-o", dir.path("out.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, std::string("shadelab render: ") + preset + ": " + GetParam().message + "\n");
    EXPECT_FALSE(std::filesystem::exists(dir.path("out.png")));
}

INSTANTIATE_TEST_SUITE_P(
    Table, RenderCommandErrors,
    testing::Values(BadInput{R"({"shadelab": 1, "material": {"kd": [0.5, "x", 0.5]}})",
                             R"(material.kd[1]: expected a number in [0,1], got "x")"},
                    BadInput{R"({"shadelab": 1, "material": {"shininess": null}})",
                             R"(material.shininess: expected a number in (0, 1000000], got null)"},
                    BadInput{R"({"shadelab": 3})",
                             R"(shadelab: format version 3 is newer than this Shadelab reads (1); update Shadelab to open it)"},
                    BadInput{"not json", R"(line 1, column 2: invalid JSON: invalid literal; last read: 'no')"},
                    BadInput{"", R"(line 1, column 1: invalid JSON: unexpected end of input; expected '[', '{', or a literal)"},
                    BadInput{R"({"shadelab": 1, "scene": {"lights": [{"type": "point", "diffuse": [1, -1, 1]}]}})",
                             R"(scene.lights[0].diffuse[1]: expected a number >= 0, got -1)"}));

TEST(RenderCommand, UsageErrorsExitTwo) {
    TempDir dir;
    const auto preset = dir.write("p.json", R"({"shadelab": 1})");
    EXPECT_EQ(run_shadelab({"render", preset}).exit_code, 2);  // no -o
    EXPECT_EQ(run_shadelab({"render", dir.path("missing.json"), "-o", dir.path("x.png")}).exit_code, 2);
    EXPECT_EQ(run_shadelab({"render", preset, "-o", dir.path("x.png"), "--shading", "smooth"}).exit_code, 2);
    EXPECT_EQ(run_shadelab({"render", preset, "-o", dir.path("x.png"), "--width", "0"}).exit_code, 2);
    EXPECT_EQ(run_shadelab({"no-such-command"}).exit_code, 2);
}

TEST(RenderCommand, UnwritableOutputExitsOneAndLeavesNothing) {
    TempDir dir;
    const auto preset = dir.write("p.json", R"({"shadelab": 1, "scene": {"render": {"width": 8, "height": 8}}})");
    const CommandResult r = run_shadelab({"render", preset, "-o", "/nonexistent-dir/x.png"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("/nonexistent-dir/x.png"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace shadelab
