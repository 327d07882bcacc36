// shadelab render with scene.render.color_space (docs/model.md, "What the numbers
// are"): a linear render's PNG bytes are the sRGB encoding of its EXR's values,
// computed here from the transfer function.
#include "cli/run.h"

#include "core/formats/image_io.h"
#include "core/formats/png_io.h"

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

}  // namespace
}  // namespace shadelab
