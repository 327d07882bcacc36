// Reading and writing images. The format follows the file's extension.
#pragma once

#include "core/image.h"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace shadelab {

class ImageIoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// True for formats that store floating-point radiance (.exr, .hdr): they get
// the unclamped image; every other format gets display values in [0,1].
bool is_float_format(const std::filesystem::path& path);

struct ImageWriteOptions {
    int bits = 8;                // 8 or 16 for integer formats that support both (PNG, TIFF)
    std::string preset_json;     // stored in the file's metadata when not empty
};

// Writes atomically: a temporary file beside `path`, then a rename, so an
// existing file is replaced whole or left as it was. Throws ImageIoError.
void write_image(const std::filesystem::path& path, const Image& image, const ImageWriteOptions& options = {});

// Reads any format OpenImageIO reads, as floats in the file's own scale
// (8-bit 255 reads as 1.0). Throws ImageIoError.
Image read_image(const std::filesystem::path& path);

// The preset JSON stored by write_image, if the file carries one.
std::optional<std::string> read_preset_metadata(const std::filesystem::path& path);

}  // namespace shadelab
