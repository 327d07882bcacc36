// shadelab render and import with scene.render.color_space (docs/model.md,
// "What the numbers are"): a linear render's PNG bytes are the sRGB encoding of
// its EXR's values, computed here from the transfer function; the tags read back.
#include "cli/run.h"

#include "core/formats/image_io.h"
#include "core/formats/png_io.h"
#include "core/formats/preset_io.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadelab {
namespace {

const char* kPreset = R"({"shadelab": 1, "name": "Tags",
  "scene": {"lights": [{"type": "point", "position": [2, 2, 3], "diffuse": [1.5, 1.5, 1.5]}],
            "render": {"width": 48, "height": 40}}})";

// IEC 61966-2-1, written out again: the value after clamping, encoded, as a byte.
int srgb_byte(float value) {
    const double x = std::min(std::max(double(value), 0.0), 1.0);
    const double e = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::floor(255.0 * e + 0.5));
}
int classic_byte(float value) {
    const double x = std::min(std::max(double(value), 0.0), 1.0);
    return static_cast<int>(std::floor(255.0 * x + 0.5));
}

TEST(ColorSpaceCli, APngHoldsTheEncodedValuesOfTheExr) {
    TempDir dir;
    const std::string file = dir.write("p.json", kPreset);
    for (const char* mode : {"classic", "linear"}) {
        const std::string set = std::string("color_space=") + mode;
        const std::string png = dir.path(std::string(mode) + ".png"), exr = dir.path(std::string(mode) + ".exr");
        ASSERT_EQ(run_shadelab({"render", file, "--set", set, "-o", png}).exit_code, 0);
        ASSERT_EQ(run_shadelab({"render", file, "--set", set, "-o", exr}).exit_code, 0);
        const Image radiance = read_image(exr);
        const PngPixels bytes = read_png(png);
        ASSERT_EQ(bytes.samples.size(), radiance.pixels.size() * 3);
        const bool linear = std::string(mode) == "linear";
        int over_one = 0, mid_tones = 0;
        for (std::size_t i = 0; i < radiance.pixels.size(); ++i)
            for (int c = 0; c < 3; ++c) {
                const float v = radiance.pixels[i][c];
                over_one += v > 1.0f;
                mid_tones += v > 0.05f && v < 0.95f;
                const int expected = linear ? srgb_byte(v) : classic_byte(v);
                ASSERT_EQ(std::lround(bytes.samples[3 * i + c] * 255.0f), expected) << mode << " pixel " << i << " channel " << c << " " << v;
            }
        EXPECT_GT(over_one, 0) << "the scene overflows, so that clamping comes before encoding";
        EXPECT_GT(mid_tones, 100);
    }
    // The same radiance either way: the colour space changes only what 8-bit files hold.
    const Image a = read_image(dir.path("classic.exr")), b = read_image(dir.path("linear.exr"));
    EXPECT_EQ(a.pixels, b.pixels);
}

TEST(ColorSpaceCli, SixteenBitsAndTheFieldsName) {
    TempDir dir;
    const std::string file = dir.write("p.json", kPreset);
    ASSERT_EQ(run_shadelab({"render", file, "--set", "scene.render.color_space=linear", "--bits", "16", "-o", dir.path("a.png")}).exit_code, 0);
    ASSERT_EQ(run_shadelab({"render", file, "--set", "scene.render.color_space=linear", "-o", dir.path("a.exr")}).exit_code, 0);
    const Image radiance = read_image(dir.path("a.exr"));
    const PngPixels words = read_png(dir.path("a.png"));
    for (std::size_t i = 0; i < radiance.pixels.size(); ++i) {
        const double x = std::min(std::max(double(radiance.pixels[i].g), 0.0), 1.0);
        const double e = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
        ASSERT_EQ(std::lround(words.samples[3 * i + 1] * 65535.0f), std::lround(std::floor(65535.0 * e + 0.5))) << i;
    }
    const CommandResult bad = run_shadelab({"render", file, "--set", "color_space=srgb", "-o", dir.path("b.png")});
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("color_space"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("\"classic\", \"linear\""), std::string::npos) << bad.err;
}

TEST(ColorSpaceCli, ImportReportsTheTagAndWarnsWhenItDisagrees) {
    TempDir dir;
    const std::string file = dir.write("p.json", kPreset);
    for (const char* mode : {"classic", "linear"}) {
        for (const char* ext : {"png", "exr"}) {
            const std::string image = dir.path(std::string(mode) + "." + ext);
            ASSERT_EQ(run_shadelab({"render", file, "--set", std::string("color_space=") + mode, "-o", image}).exit_code, 0);
            // The tag is in the status line of a written preset, and with -v when the preset goes to stdout.
            const std::string json = dir.path(std::string(mode) + "-" + ext + ".json");
            const CommandResult written = run_shadelab({"import", image, "-o", json});
            ASSERT_EQ(written.exit_code, 0) << written.err;
            EXPECT_NE(written.err.find("wrote " + json + ": \"Tags\" (colour tag "), std::string::npos) << written.err;
            const CommandResult r = run_shadelab({"import", "-v", image});
            ASSERT_EQ(r.exit_code, 0) << r.err;
            const std::string tag = std::string(ext) == "png" ? "sRGB"
                                    : std::string(mode) == "linear" ? "lin_rec709_scene"
                                                                   : "srgb_rec709_scene";
            EXPECT_NE(r.err.find("colour tag " + tag + "; the preset's color_space is " + mode), std::string::npos) << r.err;
            EXPECT_EQ(r.err.find("disagrees"), std::string::npos) << r.err;
        }
    }
    // Files whose tag says something else than their preset: an EXR tagged linear
    // that carries a classic preset, and a PNG another program tagged gAMA 1.0.
    const Preset classic = parse_preset(kPreset, "p.json");
    ImageWriteOptions options;
    options.preset_json = format_preset(classic);
    options.color_space = ColorSpace::linear;
    write_image(dir.path("mislabelled.exr"), Image(2, 2, glm::vec3(0.5f)), options);
    CommandResult r = run_shadelab({"import", dir.path("mislabelled.exr")});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.err.find("warning: " + dir.path("mislabelled.exr") +
                         ": the colour tag (lin_rec709_scene) disagrees with the preset's scene.render.color_space "
                         "\"classic\", which Shadelab tags srgb_rec709_scene"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, format_preset(classic));  // the preset still imports

    PngWriteSpec spec;
    spec.width = spec.height = 1;
    spec.color_space = "Linear";
    spec.texts.push_back({"shadelab:preset", options.preset_json, true});
    const std::uint8_t samples[3] = {10, 20, 30};
    write_png(dir.path("gamma1.png"), spec, samples);
    r = run_shadelab({"import", dir.path("gamma1.png")});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.err.find("the colour tag (gAMA 1.0) disagrees"), std::string::npos) << r.err;
    // -q silences it, as every warning; a file whose tag agrees prints nothing beside the preset.
    r = run_shadelab({"import", "-q", dir.path("gamma1.png")});
    EXPECT_EQ(r.err, "");
    r = run_shadelab({"import", dir.path("linear.exr")});
    EXPECT_EQ(r.err, "");
}

}  // namespace
}  // namespace shadelab
