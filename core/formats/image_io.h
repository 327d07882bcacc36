// Reading and writing images. The format follows the file's extension: PNG
// through libpng, every other format through OpenImageIO, whose module is
// loaded on first use (docs/startup.md); without the module those formats are
// an ImageIoError that names the format and where the module was looked for.
#pragma once

#include "core/model/model.h"
#include "core/render/image.h"

#include <filesystem>
#include <string_view>
#include <vector>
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
    // What the image's values are (docs/model.md, "What the numbers are"). classic:
    // display values, written to integer formats as round(max I) and tagged sRGB,
    // so that viewers show them as they are; float formats keep them, tagged as
    // sRGB-encoded. linear: linear light, written to integer formats as
    // round(max encode_srgb(I)) and tagged sRGB; float formats keep them, tagged linear.
    ColorSpace color_space = ColorSpace::classic;
};

// The colour tag a file carries, as read back: PNG's sRGB or gAMA chunk ("sRGB",
// "gAMA 1.0"), OpenEXR's colorInteropID ("lin_rec709_scene", "srgb_rec709_scene");
// empty when the file has none.
struct ColorTag {
    std::string name;
};

// The OpenEXR colorInteropID of each colour space's float values.
std::string_view exr_color_interop_id(ColorSpace space);

// The tag write_image gives a file named `path` whose image is in `space`: "sRGB" for
// PNG (its samples are sRGB-encoded display values either way), the colorInteropID for OpenEXR.
std::string color_tag_for(const std::filesystem::path& path, ColorSpace space);

ColorTag read_color_tag(const std::filesystem::path& path);

// Writes atomically: a temporary file beside `path`, then a rename, so an
// existing file is replaced whole or left as it was. A device or a pipe
// (/dev/null) is written straight, as PNG unless its name has an extension.
// Throws ImageIoError.
void write_image(const std::filesystem::path& path, const Image& image, const ImageWriteOptions& options = {});

// One named float channel of a multi-channel file, read where it lies: the sample
// at (x, y) is data[(y * width + x) * stride], row 0 at the top.
struct NamedChannel {
    std::string name;  // OpenEXR's layer.channel: "R", "ambient.R", "n_dot_l0.Y"
    const float* data = nullptr;
    int stride = 1;
};

// Writes float channels under their names, as one OpenEXR file (docs/cli.md, --aov),
// atomically as write_image does, with options.preset_json in the metadata. Only
// .exr keeps the names; any other extension is an ImageIoError. Throws ImageIoError.
void write_channels(const std::filesystem::path& path, int width, int height, const std::vector<NamedChannel>& channels,
                    const ImageWriteOptions& options = {});

// Reads PNG, and any format OpenImageIO reads, as floats in the file's own scale
// (8-bit 255 reads as 1.0). Throws ImageIoError.
Image read_image(const std::filesystem::path& path);

// True for the integer formats write_image writes with 16 bits when asked (PNG, TIFF).
bool supports_16_bits(const std::filesystem::path& path);

// True for PNG, and when OpenImageIO has a writer for the file's extension
// (or its module is missing: write_image then says so).
bool can_write_format(const std::filesystem::path& path);

// True for formats whose files keep write_image's preset metadata on reading
// (PNG and OpenEXR; TIFF, JPEG and HDR drop it).
bool keeps_preset_metadata(const std::filesystem::path& path);

// The bytes of the file write_image would write for a file named `name`
// (only its extension matters), for writing an image to standard output.
std::vector<char> encode_image(const std::filesystem::path& name, const Image& image,
                               const ImageWriteOptions& options = {});

// Text drawn into our images with OpenImageIO's text rendering and a Debian
// font (fonts-dejavu-core). Throws ImageIoError when the font cannot be used.
struct TextStyle {
    int size = 14;                          // nominal height in pixels
    glm::vec3 color{1.0f, 1.0f, 1.0f};
    std::filesystem::path font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
};
// The width in pixels `text` takes.
int text_width(std::string_view text, const TextStyle& style);
// Draws `text` centred on (x, y), clipped to the image.
void draw_text(Image& image, int x, int y, std::string_view text, const TextStyle& style);

// The preset JSON stored by write_image, if the file carries one.
std::optional<std::string> read_preset_metadata(const std::filesystem::path& path);

}  // namespace shadelab
