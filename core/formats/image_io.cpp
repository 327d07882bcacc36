// Images by extension: PNG through libpng (core/formats/png_io.cpp), every
// other format through the OpenImageIO module, loaded on first use
// (core/formats/oiio_loader.cpp, docs/startup.md).
#include "core/formats/image_io.h"

#include "core/formats/atomic_file.h"
#include "core/formats/file_kind.h"
#include "core/formats/oiio/oiio_api.h"
#include "core/formats/oiio_loader.h"
#include "core/formats/png_io.h"
#include "core/render/display.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <random>
#include <system_error>

namespace shadelab {

namespace {

constexpr const char* kPresetAttribute = "shadelab:preset";
constexpr const char* kSoftware = "Shadelab";
constexpr const char* kDisplayTag = "sRGB";                  // integer samples: sRGB-encoded display values
constexpr const char* kInteropAttribute = "colorInteropID";  // OpenEXR's colour space of RGB (OpenEXR 3.4)

bool is_png(const std::filesystem::path& path) { return lower_extension(path) == ".png"; }

// The module's table, or an error that says what needed it and why it is not there.
const ShadelabOiioApi& oiio_or_throw(const std::string& what) {
    if (const ShadelabOiioApi* api = oiio_module()) return *api;
    throw ImageIoError(what + ": " + oiio_module_problem());
}

// ... for a file: names the format.
const ShadelabOiioApi& oiio_for(const std::filesystem::path& path, const char* verb) {
    const std::string ext = lower_extension(path);
    return oiio_or_throw(path.string() + ": cannot " + verb + " " + (ext.empty() ? std::string("these") : ext) + " images");
}

// A buffer for the module's messages.
struct Message {
    char text[1024] = "";
};

// A fresh name in `path`'s folder, for encode_image's private file.
std::filesystem::path temporary_beside(const std::filesystem::path& path) {
    std::random_device random;
    const std::string tag = std::to_string(random());
    std::string name(1, '.');
    name += path.stem().string();
    name += ".tmp-";
    name += tag;
    name += path.extension().string();
    return path.parent_path() / name;
}

}  // namespace

bool is_float_format(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);  // a device without an extension gets PNG: not float
    return ext == ".exr" || ext == ".hdr";
}

namespace {

// A device or a pipe (/dev/null, a FIFO): AtomicFile writes it in place, and
// its name usually has no extension to choose a format by.
bool is_device(const std::filesystem::path& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    return !ec && (std::filesystem::is_character_file(status) || std::filesystem::is_fifo(status));
}

// The name whose extension chooses a device's format: its own, or PNG.
std::filesystem::path device_format_name(const std::filesystem::path& path) {
    return path.extension().empty() ? std::filesystem::path("image.png") : path.filename();
}

}  // namespace

void write_image(const std::filesystem::path& path, const Image& image, const ImageWriteOptions& options) {
    const std::string name = path.string();
    if (is_device(path)) {
        // Encoded first, then written by AtomicFile's in-place path, which reports
        // the device's errors (ENOSPC from /dev/full) that OpenImageIO's writers may not.
        const std::vector<char> bytes = encode_image(device_format_name(path), image, options);
        try {
            write_file_atomically(path, std::string_view(bytes.data(), bytes.size()));
        } catch (const AtomicFileError& e) {
            throw ImageIoError(e.what());
        }
        return;
    }
    const bool png = is_png(path);
    const ShadelabOiioApi* oiio = png ? nullptr : &oiio_for(path, "write");
    if (oiio && !oiio->can_write(name.c_str()))
        throw ImageIoError(name + ": no image format for the extension '" + path.extension().string() + "'");
    const bool floating = is_float_format(path);
    const int bits = floating ? 32 : options.bits == 16 && supports_16_bits(path) ? 16 : 8;

    // Floating-point formats get radiance as it is, straight from the image (its pixels
    // are packed RGB floats: no copy); integer formats get display values in [0,1],
    // quantised here as round(max * I) so no library rounding rule applies.
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "Image pixels are packed RGB floats");
    std::vector<std::uint8_t> bytes;
    std::vector<std::uint16_t> words;
    const bool linear = options.color_space == ColorSpace::linear;
    const void* data = image.pixels.data();
    if (bits == 16) {
        words.reserve(3 * image.pixels.size());
        for (const glm::vec3& p : image.pixels)
            for (int c = 0; c < 3; ++c)
                words.push_back(linear ? to_srgb_word(p[c])
                                       : static_cast<std::uint16_t>(std::clamp(p[c], 0.0f, 1.0f) * 65535.0f + 0.5f));
        data = words.data();
    } else if (bits == 8) {
        bytes.reserve(3 * image.pixels.size());
        for (const glm::vec3& p : image.pixels)
            for (int c = 0; c < 3; ++c) bytes.push_back(display_byte(std::clamp(p[c], 0.0f, 1.0f), options.color_space));
        data = bytes.data();
    }

    try {
        AtomicFile file(path);  // a temporary file beside `path`, renamed over it on commit
        if (png) {
            PngWriteSpec spec;
            spec.width = image.width;
            spec.height = image.height;
            spec.bits = bits;
            // Classic or linear, the samples are sRGB-encoded display values: shown as they are.
            spec.color_space = kDisplayTag;
            // The same text as ever; the preset is UTF-8, which PNG keeps in iTXt only.
            if (!options.preset_json.empty()) spec.texts.push_back({kPresetAttribute, options.preset_json, true});
            spec.texts.push_back({"Software", kSoftware, false});
            spec.texts.push_back({"oiio:ColorSpace", kDisplayTag, false});
            try {
                write_png(file.temp_path(), spec, data);
            } catch (const PngError& e) {
                throw ImageIoError(name + ": cannot write: " + e.what());
            }
        } else {
            Message message;
            const int type = bits == 32 ? SHADELAB_OIIO_FLOAT : bits == 16 ? SHADELAB_OIIO_UINT16 : SHADELAB_OIIO_UINT8;
            // Integer samples are display values (OpenImageIO's "sRGB"); float samples are
            // the image's own values, named by their OpenEXR colorInteropID.
            const std::string tag = bits == 32 ? std::string(exr_color_interop_id(options.color_space)) : kDisplayTag;
            if (!oiio->write(name.c_str(), file.temp_path().c_str(), image.width, image.height, type, data,
                             options.preset_json.c_str(), tag.c_str(), message.text, sizeof message.text))
                throw ImageIoError(message.text);
        }
        file.commit();
    } catch (const AtomicFileError& e) {
        throw ImageIoError(e.what());
    }
}

void write_channels(const std::filesystem::path& path, int width, int height, const std::vector<NamedChannel>& channels,
                    const ImageWriteOptions& options) {
    const std::string name = path.string();
    if (lower_extension(path) != ".exr")
        throw ImageIoError(name + ": only OpenEXR (.exr) keeps named channels");
    if (is_device(path)) {
        // Through a private file, then written in place as write_image writes a device.
        std::error_code ec;
        const std::filesystem::path folder = std::filesystem::temp_directory_path(ec);
        if (ec) throw ImageIoError("no temporary folder to encode the image in: " + ec.message());
        const std::filesystem::path temp = temporary_beside(folder / "shadelab-channels.exr");
        write_channels(temp, width, height, channels, options);
        std::ifstream in(temp, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::filesystem::remove(temp, ec);
        try {
            write_file_atomically(path, bytes);
        } catch (const AtomicFileError& e) {
            throw ImageIoError(e.what());
        }
        return;
    }
    const ShadelabOiioApi& oiio = oiio_for(path, "write");
    std::vector<const char*> names;
    std::vector<const float*> data;
    std::vector<int> strides;
    for (const NamedChannel& channel : channels) {
        names.push_back(channel.name.c_str());
        data.push_back(channel.data);
        strides.push_back(channel.stride);
    }
    try {
        AtomicFile file(path);
        Message message;
        if (!oiio.write_channels(name.c_str(), file.temp_path().c_str(), width, height, static_cast<int>(channels.size()),
                                 names.data(), data.data(), strides.data(), options.preset_json.c_str(), message.text,
                                 sizeof message.text))
            throw ImageIoError(message.text);
        file.commit();
    } catch (const AtomicFileError& e) {
        throw ImageIoError(e.what());
    }
}

namespace {

// Samples of `channels` per pixel to RGB: grey fills all three, alpha is dropped.
Image to_rgb(int width, int height, int channels, const std::vector<float>& data) {
    Image image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) image.pixels[i][c] = data[i * channels + std::min(c, channels - 1)];
    return image;
}

struct Samples {
    int width = 0, height = 0, channels = 0;
    std::vector<float> data;
};

float* allocate_samples(void* context, int width, int height, int channels) {
    auto* samples = static_cast<Samples*>(context);
    try {
        samples->data.resize(std::size_t(width) * height * channels);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
    samples->width = width;
    samples->height = height;
    samples->channels = channels;
    return samples->data.data();
}

}  // namespace

Image read_image(const std::filesystem::path& path) {
    const std::string name = path.string();
    if (is_png(path)) {
        PngPixels png;
        try {
            png = read_png(path);
        } catch (const PngError& e) {
            throw ImageIoError(name + ": cannot read image: " + e.what());
        }
        // Opaque images only: with alpha, OpenImageIO's reading (it premultiplies) stays the rule.
        if (png.channels == 1 || png.channels == 3) return to_rgb(png.width, png.height, png.channels, png.samples);
    }
    const ShadelabOiioApi& oiio = oiio_for(path, "read");
    Samples samples;
    Message message;
    if (!oiio.read(name.c_str(), allocate_samples, &samples, message.text, sizeof message.text)) throw ImageIoError(message.text);
    return to_rgb(samples.width, samples.height, samples.channels, samples.data);
}

bool supports_16_bits(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".png" || ext == ".tif" || ext == ".tiff";
}

bool can_write_format(const std::filesystem::path& path) {
    const std::filesystem::path name = is_device(path) ? device_format_name(path) : path;
    if (name.extension().empty()) return false;
    if (is_png(name)) return true;
    // Without the module, write_image says what is missing; here the format stays possible.
    const ShadelabOiioApi* oiio = oiio_module();
    return !oiio || oiio->can_write(name.c_str());
}

bool keeps_preset_metadata(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".png" || ext == ".exr";
}

std::vector<char> encode_image(const std::filesystem::path& name, const Image& image, const ImageWriteOptions& options) {
    // Through a private temporary file: every OpenImageIO writer can write a
    // file, not every one a memory buffer.
    std::error_code ec;
    const std::filesystem::path folder = std::filesystem::temp_directory_path(ec);
    if (ec) throw ImageIoError("no temporary folder to encode the image in: " + ec.message());
    const std::filesystem::path temp = temporary_beside(folder / ("shadelab-stdout" + name.extension().string()));
    write_image(temp, image, options);
    std::ifstream in(temp, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const bool read = !in.bad();
    std::filesystem::remove(temp, ec);
    if (!read) throw ImageIoError(temp.string() + ": cannot read back the encoded image");
    return bytes;
}

namespace {

// OpenImageIO 2.4's UTF-8 decoder (Strutil::utf8_to_unicode) keeps only the
// low six bits of a multi-byte character ("\xC3\xA9" comes out as ')'), so
// labels are drawn in ASCII: Latin-1 letters lose their accents, anything
// else becomes '?'.
std::string drawable_text(std::string_view text) {
    // U+00C0..U+00FF without accents.
    static constexpr std::string_view latin1 = "AAAAAAACEEEEIIIIDNOOOOOxOUUUUYTsaaaaaaaceeeeiiiidnooooo/ouuuuyty";
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            out += (c < 0x20 || c == 0x7f) ? ' ' : static_cast<char>(c);
            ++i;
            continue;
        }
        std::size_t length = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
        if (length == 2 && i + 1 < text.size()) {
            const unsigned code = ((c & 0x1Fu) << 6) | (static_cast<unsigned char>(text[i + 1]) & 0x3Fu);
            out += code >= 0xC0 && code <= 0xFF ? latin1[code - 0xC0] : '?';
        } else {
            out += '?';
        }
        i += length;
    }
    return out;
}

void check_font(const TextStyle& style) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(style.font, ec))
        throw ImageIoError("cannot draw labels: the font " + style.font.string() +
                           " is missing (Debian package fonts-dejavu-core)");
}

}  // namespace

int text_width(std::string_view text, const TextStyle& style) {
    if (text.empty()) return 0;
    check_font(style);
    const ShadelabOiioApi& oiio = oiio_or_throw("cannot draw labels");
    int width = 0;
    Message message;
    if (!oiio.text_width(drawable_text(text).c_str(), style.size, style.font.c_str(), &width, message.text, sizeof message.text))
        throw ImageIoError(message.text);
    return width;
}

void draw_text(Image& image, int x, int y, std::string_view text, const TextStyle& style) {
    if (text.empty() || image.width <= 0 || image.height <= 0) return;
    check_font(style);
    const ShadelabOiioApi& oiio = oiio_or_throw("cannot draw labels");
    const float color[3] = {style.color.r, style.color.g, style.color.b};
    Message message;
    if (!oiio.draw_text(&image.pixels.data()->x, image.width, image.height, x, y, drawable_text(text).c_str(), style.size,
                        style.font.c_str(), color, message.text, sizeof message.text))
        throw ImageIoError(message.text);
}

namespace {

void store_text(void* context, const char* text, std::size_t size) { static_cast<std::string*>(context)->assign(text, size); }

}  // namespace

std::string_view exr_color_interop_id(ColorSpace space) {
    // The Color Interop Forum's IDs: Rec.709 primaries, D65, linear or sRGB-encoded.
    return space == ColorSpace::linear ? "lin_rec709_scene" : "srgb_rec709_scene";
}

std::string color_tag_for(const std::filesystem::path& path, ColorSpace space) {
    if (is_float_format(path)) return std::string(exr_color_interop_id(space));
    return kDisplayTag;
}

ColorTag read_color_tag(const std::filesystem::path& path) {
    const std::string name = path.string();
    ColorTag tag;
    if (is_png(path)) {
        try {
            const PngColorChunks chunks = read_png_color_chunks(path);
            if (chunks.srgb) tag.name = kDisplayTag;
            else if (chunks.gamma) tag.name = "gAMA " + chunks.gamma_text;
        } catch (const PngError& e) {
            throw ImageIoError(name + ": cannot read image: " + e.what());
        }
        return tag;
    }
    const ShadelabOiioApi& oiio = oiio_for(path, "read");
    int found = 0;
    Message message;
    if (!oiio.read_attribute(name.c_str(), path.extension().c_str(), kInteropAttribute, &found, store_text, &tag.name,
                             message.text, sizeof message.text))
        throw ImageIoError(message.text);
    if (!found) tag.name.clear();
    return tag;
}

std::optional<std::string> read_preset_metadata(const std::filesystem::path& path) {
    const std::string name = path.string();
    if (is_png(path)) {
        try {
            std::optional<std::string> text = read_png_text(path, kPresetAttribute);
            if (text && text->empty()) return std::nullopt;
            return text;
        } catch (const PngError& e) {
            throw ImageIoError(name + ": cannot read image: " + e.what());
        }
    }
    const ShadelabOiioApi& oiio = oiio_for(path, "read");
    std::string value;
    int found = 0;
    Message message;
    if (!oiio.read_attribute(name.c_str(), path.extension().c_str(), kPresetAttribute, &found, store_text, &value,
                             message.text, sizeof message.text))
        throw ImageIoError(message.text);
    if (!found) return std::nullopt;
    return value;
}

}  // namespace shadelab
