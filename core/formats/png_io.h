// PNG files through libpng: the format every thumbnail is written in, kept
// apart from OpenImageIO so that writing one loads no more than libpng.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadelab {

// what() is the reason alone; the caller puts the file's name before it.
class PngError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct PngText {
    std::string key;
    std::string text;
    bool utf8 = false;  // an iTXt chunk (UTF-8); otherwise tEXt, which PNG defines as Latin-1
};

struct PngWriteSpec {
    int width = 0;
    int height = 0;
    int bits = 8;                // 8 or 16
    std::string color_space;     // "sRGB" (sRGB, gAMA, cHRM chunks), "Linear" (gAMA 1.0) or none
    std::vector<PngText> texts;  // written before the pixels
};

// Writes RGB samples, row by row: bytes for 8 bits, native-order words for 16.
// Throws PngError.
void write_png(const std::filesystem::path& path, const PngWriteSpec& spec, const void* samples);

struct PngPixels {
    int width = 0;
    int height = 0;
    int channels = 0;            // as stored: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (palettes expanded)
    std::vector<float> samples;  // in [0,1]: the stored value over its maximum (255 or 65535)
};

// Throws PngError.
PngPixels read_png(const std::filesystem::path& path);

// The colour chunks before the pixels: sRGB, and gAMA (as 1 / the stored gamma, and
// as text: "1.0", "2.2").
struct PngColorChunks {
    bool srgb = false;
    std::optional<double> gamma;
    std::string gamma_text;
};
// Throws PngError.
PngColorChunks read_png_color_chunks(const std::filesystem::path& path);

// The text stored under `key` in a tEXt, zTXt or iTXt chunk before the pixels,
// if there is one. Throws PngError for a file that is not a readable PNG.
std::optional<std::string> read_png_text(const std::filesystem::path& path, const std::string& key);

}  // namespace shadelab
