// PNG through libpng: samples, bit depths and text chunks, checked against
// hand-computed values and the file's own bytes (docs/cli.md, docs/startup.md).
#include "core/formats/image_io.h"
#include "core/formats/png_io.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

namespace shadelab {
namespace {

class Folder {
public:
    Folder() {
        std::string pattern = (std::filesystem::temp_directory_path() / "shadelab-png-XXXXXX").string();
        root_ = mkdtemp(pattern.data());
    }
    ~Folder() {
        std::error_code ec;
        std::filesystem::remove_all(root_, ec);
    }
    std::filesystem::path operator/(const std::string& name) const { return root_ / name; }

private:
    std::filesystem::path root_;
};

std::string bytes_of(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PngIo, EightBitSamplesReadBackAsTheirFractionOf255) {
    Folder dir;
    const std::uint8_t samples[] = {0, 1, 128, 254, 255, 37};  // two RGB pixels
    PngWriteSpec spec;
    spec.width = 2;
    spec.height = 1;
    write_png(dir / "a.png", spec, samples);
    const PngPixels back = read_png(dir / "a.png");
    ASSERT_EQ(back.width, 2);
    ASSERT_EQ(back.height, 1);
    ASSERT_EQ(back.channels, 3);
    for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(back.samples[i], samples[i] / 255.0f) << i;
}

TEST(PngIo, SixteenBitSamplesKeepEveryBit) {
    Folder dir;
    const std::uint16_t samples[] = {0, 1, 256, 0x1234, 65534, 65535};
    PngWriteSpec spec;
    spec.width = 1;
    spec.height = 2;
    spec.bits = 16;
    write_png(dir / "a.png", spec, samples);
    const std::string bytes = bytes_of(dir / "a.png");
    EXPECT_EQ(bytes[24], 16) << "IHDR bit depth";
    const PngPixels back = read_png(dir / "a.png");
    ASSERT_EQ(back.samples.size(), 6u);
    for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(back.samples[i], samples[i] / 65535.0f) << i;
}

TEST(PngIo, RenderedImagesCarryTheirTagsAndTheUtf8PresetInITXt) {
    Folder dir;
    Image image(3, 2);
    image.pixels.assign(6, glm::vec3(0.5f, 0.25f, 1.0f));
    ImageWriteOptions options;
    options.preset_json = "{\"name\": \"Caf\xC3\xA9\"}";
    write_image(dir / "tagged.png", image, options);
    const std::string bytes = bytes_of(dir / "tagged.png");
    // iTXt: keyword, NUL, compression flag 0, method 0, empty language and translated keyword.
    EXPECT_NE(bytes.find(std::string("iTXtshadelab:preset\0\0\0\0\0", 24) + options.preset_json), std::string::npos);
    EXPECT_NE(bytes.find(std::string("tEXtSoftware\0Shadelab", 21)), std::string::npos);
    EXPECT_NE(bytes.find(std::string("tEXtoiio:ColorSpace\0sRGB", 24)), std::string::npos);
    EXPECT_NE(bytes.find(std::string("sRGB\x03", 5)), std::string::npos);  // rendering intent: absolute colorimetric
    EXPECT_NE(bytes.find(std::string("gAMA\x00\x00\xb1\x8f", 8)), std::string::npos);  // 1 / 2.2, times 100000
    EXPECT_EQ(read_preset_metadata(dir / "tagged.png"), options.preset_json);
    const Image back = read_image(dir / "tagged.png");
    ASSERT_EQ(back.pixels.size(), 6u);
    EXPECT_FLOAT_EQ(back.pixels[5].r, 128 / 255.0f);  // round(255 * 0.5)
    EXPECT_FLOAT_EQ(back.pixels[5].g, 64 / 255.0f);   // round(255 * 0.25)
    EXPECT_FLOAT_EQ(back.pixels[5].b, 1.0f);
}

TEST(PngIo, OlderFilesWithThePresetInTExtStillRead) {
    Folder dir;
    const std::uint8_t samples[] = {1, 2, 3};
    PngWriteSpec spec;
    spec.width = 1;
    spec.height = 1;
    spec.texts.push_back({"shadelab:preset", "{\"name\": \"Caf\xC3\xA9\"}", false});  // UTF-8 bytes, as they were written
    write_png(dir / "old.png", spec, samples);
    EXPECT_NE(bytes_of(dir / "old.png").find("tEXtshadelab:preset"), std::string::npos);
    EXPECT_EQ(read_preset_metadata(dir / "old.png"), std::string("{\"name\": \"Caf\xC3\xA9\"}"));
    EXPECT_EQ(read_png_text(dir / "old.png", "Software"), std::nullopt);
}

TEST(PngIo, DamagedFilesAreErrorsNotCrashes) {
    Folder dir;
    std::ofstream(dir / "text.png") << "not a PNG at all";
    EXPECT_THROW(read_png(dir / "text.png"), PngError);
    EXPECT_THROW(read_png(dir / "missing.png"), PngError);
    const std::uint8_t samples[3 * 64 * 64] = {};
    PngWriteSpec spec;
    spec.width = 64;
    spec.height = 64;
    write_png(dir / "whole.png", spec, samples);
    const std::string whole = bytes_of(dir / "whole.png");
    for (std::size_t cut : {std::size_t(12), std::size_t(40), whole.size() - 20}) {
        std::ofstream(dir / "cut.png", std::ios::binary) << whole.substr(0, cut);
        EXPECT_THROW(read_png(dir / "cut.png"), PngError) << cut;
    }
    EXPECT_THROW(read_preset_metadata(dir / "text.png"), ImageIoError);
}

}  // namespace
}  // namespace shadelab
