// render.color_space (docs/model.md, "What the numbers are"): the sRGB transfer
// function against values computed by hand and against a second, plain
// implementation; the field in presets; the colour tags of PNG and OpenEXR files,
// read from the files' own bytes.
#include "core/formats/image_io.h"
#include "core/formats/preset_io.h"
#include "core/formats/png_io.h"
#include "core/model/enum_names.h"
#include "core/model/fields.h"
#include "core/render/display.h"

#include "test_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace shadelab {
namespace {

// The plain implementation: IEC 61966-2-1 written out, one pow per value, then round(255 e).
double reference_encode(double x) {
    x = std::min(std::max(x, 0.0), 1.0);
    if (x <= 0.0031308) return 12.92 * x;
    return 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}
int reference_byte(float x) { return static_cast<int>(std::floor(255.0 * reference_encode(x) + 0.5)); }

TEST(SrgbEncoding, HandComputedValues) {
    EXPECT_EQ(encode_srgb(0.0), 0.0);
    EXPECT_NEAR(encode_srgb(1.0), 1.0, 1e-12);                  // 1.055 - 0.055
    EXPECT_NEAR(encode_srgb(0.0031308), 0.04044994, 1e-8);     // 12.92 x at the joint ...
    EXPECT_NEAR(1.055 * std::pow(0.0031308, 1 / 2.4) - 0.055, 0.04044994, 2e-6);  // ... which the power branch meets
    EXPECT_NEAR(encode_srgb(0.001), 0.01292, 1e-12);           // the linear part: 12.92 x
    EXPECT_NEAR(encode_srgb(0.5), 0.735357, 1e-6);             // 1.055 * 0.5^(1/2.4) - 0.055
    EXPECT_NEAR(encode_srgb(0.18), 0.461356, 1e-6);            // mid grey
    EXPECT_EQ(encode_srgb(-1.0), 0.0);                          // clamped
    EXPECT_NEAR(encode_srgb(7.0), 1.0, 1e-12);
    EXPECT_NEAR(decode_srgb(0.04045), 0.0031308, 1e-7);
    EXPECT_NEAR(decode_srgb(0.735357), 0.5, 1e-6);
    // Bytes: round(255 e).
    EXPECT_EQ(to_srgb_byte(0.5f), 188);        // 255 * 0.735357 = 187.52
    EXPECT_EQ(to_srgb_byte(0.18f), 118);       // 117.65
    EXPECT_EQ(to_srgb_byte(0.0031308f), 10);   // 10.31
    EXPECT_EQ(to_srgb_byte(0.001f), 3);        // 3.29
    EXPECT_EQ(to_srgb_byte(0.0f), 0);
    EXPECT_EQ(to_srgb_byte(-0.5f), 0);
    EXPECT_EQ(to_srgb_byte(1.0f), 255);
    EXPECT_EQ(to_srgb_byte(2.0f), 255);
    EXPECT_EQ(to_srgb_byte(std::nanf("")), 0);
    EXPECT_EQ(to_srgb_word(0.5f), 48192);      // 65535 * 0.735357 = 48191.6
    EXPECT_EQ(to_srgb_word(1.0f), 65535);
    EXPECT_EQ(to_srgb_word(0.0f), 0);
    // The classic byte of the same values: round(255 I), no encoding.
    EXPECT_EQ(display_byte(0.5f, ColorSpace::classic), 128);
    EXPECT_EQ(display_byte(0.5f, ColorSpace::linear), 188);
}

TEST(SrgbEncoding, EveryByteIsThePlainImplementations) {
    std::mt19937 random(16);
    std::uniform_real_distribution<float> value(-0.05f, 1.05f);
    for (int i = 0; i < 1000000; ++i) {
        const float x = value(random);
        ASSERT_EQ(to_srgb_byte(x), reference_byte(x)) << x;
    }
    // Each byte's lower boundary, and the floats on either side of it.
    for (int k = 1; k <= 255; ++k) {
        const float at = static_cast<float>(decode_srgb((k - 0.5) / 255.0));
        for (float x : {std::nextafter(at, 0.0f), at, std::nextafter(at, 1.0f)}) ASSERT_EQ(to_srgb_byte(x), reference_byte(x)) << k;
    }
    for (int i = 0; i < 100000; ++i) {
        const float x = value(random);
        ASSERT_EQ(to_srgb_word(x), static_cast<int>(std::floor(65535.0 * reference_encode(x) + 0.5))) << x;
    }
}

TEST(SrgbEncoding, DisplayBytesEncodeAfterTheOverflowStep) {
    Image radiance(2, 1);
    radiance.pixels = {glm::vec3(0.5f, 2.0f, 0.25f), glm::vec3(4.0f, 1.0f, 0.0f)};
    std::vector<std::uint8_t> rgb(6);
    write_display_bytes(radiance, Overflow::clamp, 0, 2, rgb, ColorSpace::linear);
    EXPECT_EQ(rgb, (std::vector<std::uint8_t>{188, 255, uint8_t(reference_byte(0.25f)), 255, 255, 0}));
    // normalize divides by the largest channel (4) first, then encodes.
    write_display_bytes(radiance, Overflow::normalize, 0, 2, rgb, ColorSpace::linear);
    EXPECT_EQ(rgb[0], reference_byte(0.125f));
    EXPECT_EQ(rgb[1], reference_byte(0.5f));
    EXPECT_EQ(rgb[3], 255);
    write_display_bytes(radiance, Overflow::clamp, 0, 2, rgb, ColorSpace::classic);
    EXPECT_EQ(rgb, (std::vector<std::uint8_t>{128, 255, 64, 255, 255, 0}));
}

TEST(ColorSpaceField, ClassicByDefaultAndWrittenOnlyWhenLinear) {
    const Field& field = preset_field("scene.render.color_space");
    EXPECT_EQ(field.type, FieldType::enumeration);
    ASSERT_EQ(field.choices.size(), 2u);
    EXPECT_EQ(field.choices[0], "classic");
    EXPECT_EQ(field.choices[1], "linear");
    EXPECT_EQ(field.default_value().name, "classic");
    EXPECT_EQ(find_field_alias("color_space"), &field);

    // A preset written before the field existed loads as classic, and keeps its bytes.
    const std::string old = format_preset(parse_preset(R"({"shadelab": 1, "scene": {"render": {"width": 8}}})", "old.json"));
    EXPECT_EQ(parse_preset(old, "old.json").scene->render.color_space, ColorSpace::classic);
    EXPECT_EQ(old.find("color_space"), std::string::npos);

    const Preset linear = parse_preset(R"({"shadelab": 1, "scene": {"render": {"color_space": "linear"}}})", "l.json");
    EXPECT_EQ(linear.scene->render.color_space, ColorSpace::linear);
    const std::string text = format_preset(linear);
    EXPECT_NE(text.find("\"color_space\": \"linear\""), std::string::npos);
    EXPECT_EQ(format_preset(parse_preset(text, "l.json")), text);

    try {
        parse_preset(R"({"shadelab": 1, "scene": {"render": {"color_space": "srgb"}}})", "bad.json");
        FAIL();
    } catch (const PresetError& e) {
        EXPECT_STREQ(e.what(), "bad.json: scene.render.color_space: expected one of \"classic\", \"linear\", got \"srgb\"");
    }
}

// The colour chunks and attributes, found in the files' bytes rather than through our reader.
TEST(ColorTags, PngIsSrgbInBothModesExrSaysWhatItsNumbersAre) {
    test::TempFolder dir;
    Image image(2, 2, glm::vec3(0.5f, 0.25f, 2.0f));
    for (ColorSpace space : {ColorSpace::classic, ColorSpace::linear}) {
        const std::string mode(enum_name(space));
        ImageWriteOptions options;
        options.color_space = space;
        write_image(dir / (mode + ".png"), image, options);
        const std::string png = test::slurp(dir / (mode + ".png"));
        EXPECT_NE(png.find(std::string("\0\0\0\1sRGB\3", 9)), std::string::npos) << mode;  // length 1, absolute colorimetric
        EXPECT_EQ(read_color_tag(dir / (mode + ".png")).name, "sRGB") << mode;
        const Image bytes = read_image(dir / (mode + ".png"));
        EXPECT_FLOAT_EQ(bytes.pixels[0].r, (space == ColorSpace::linear ? 188 : 128) / 255.0f) << mode;

        write_image(dir / (mode + ".exr"), image, options);
        const std::string exr = test::slurp(dir / (mode + ".exr"));
        const std::string id = space == ColorSpace::linear ? "lin_rec709_scene" : "srgb_rec709_scene";
        EXPECT_NE(exr.find(std::string("colorInteropID\0string\0", 22)), std::string::npos) << mode;
        EXPECT_NE(exr.find(id), std::string::npos) << mode;
        EXPECT_NE(exr.find(std::string("chromaticities\0chromaticities\0", 30)), std::string::npos) << mode;
        EXPECT_EQ(read_color_tag(dir / (mode + ".exr")).name, id) << mode;
        EXPECT_EQ(color_tag_for(dir / (mode + ".exr"), space), id);
        EXPECT_EQ(color_tag_for(dir / (mode + ".png"), space), "sRGB");
        // The EXR holds the values as they were, in both modes.
        const Image back = read_image(dir / (mode + ".exr"));
        EXPECT_EQ(back.pixels[3], image.pixels[3]) << mode;
    }
    // A PNG tagged linear by another program (gAMA 1.0, no sRGB chunk), and one with no tag.
    const std::uint8_t samples[3] = {1, 2, 3};
    PngWriteSpec spec;
    spec.width = spec.height = 1;
    spec.color_space = "Linear";
    write_png(dir / "linear-tag.png", spec, samples);
    EXPECT_EQ(read_color_tag(dir / "linear-tag.png").name, "gAMA 1.0");
    spec.color_space.clear();
    write_png(dir / "untagged.png", spec, samples);
    EXPECT_EQ(read_color_tag(dir / "untagged.png").name, "");
}

}  // namespace
}  // namespace shadelab
