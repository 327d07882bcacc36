// The only file that includes OpenImageIO.
#include "core/formats/image_io.h"

#include "core/formats/atomic_file.h"
#include "core/formats/file_kind.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <random>
#include <system_error>

namespace shadelab {

namespace {

constexpr const char* kPresetAttribute = "shadelab:preset";

std::string nonempty(std::string text, const char* fallback) { return text.empty() ? fallback : text; }

// OpenImageIO's messages may hold several lines: one line, "; "-separated.
std::string one_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
    return text;
}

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
    auto out = OIIO::ImageOutput::create(name);
    if (!out) throw ImageIoError(name + ": no image format for the extension '" + path.extension().string() + "'");
    const bool floating = is_float_format(path);
    OIIO::TypeDesc type = floating ? OIIO::TypeDesc::FLOAT : options.bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
    const std::string ext = lower_extension(path);
    if (type == OIIO::TypeDesc::UINT16 && !supports_16_bits(path)) type = OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(image.width, image.height, 3, type);
    if (!options.preset_json.empty()) spec.attribute(kPresetAttribute, options.preset_json);
    spec.attribute("Software", "Shadelab");
    if (!floating) spec.attribute("oiio:ColorSpace", options.color_space);  // display values, shown as they are

    // Floating-point formats get radiance as it is, straight from the image (its pixels
    // are packed RGB floats: no copy); integer formats get display values in [0,1],
    // quantised here as round(max * I) so no library rounding rule applies.
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "Image pixels are packed RGB floats");
    std::vector<std::uint8_t> bytes;
    std::vector<std::uint16_t> words;
    const void* data = image.pixels.data();
    if (type == OIIO::TypeDesc::UINT16) {
        words.reserve(3 * image.pixels.size());
        for (const glm::vec3& p : image.pixels)
            for (int c = 0; c < 3; ++c) words.push_back(static_cast<std::uint16_t>(std::clamp(p[c], 0.0f, 1.0f) * 65535.0f + 0.5f));
        data = words.data();
    } else if (type == OIIO::TypeDesc::UINT8) {
        bytes.reserve(3 * image.pixels.size());
        for (const glm::vec3& p : image.pixels)
            for (int c = 0; c < 3; ++c) bytes.push_back(to_display_byte(std::clamp(p[c], 0.0f, 1.0f)));
        data = bytes.data();
    }

    try {
        AtomicFile file(path);  // a temporary file beside `path`, renamed over it on commit
        if (!out->open(file.temp_path().string(), spec))
            throw ImageIoError(name + ": cannot write: " + nonempty(out->geterror(), "open failed"));
        const bool written = out->write_image(type, data);
        const bool closed = out->close();
        if (!written || !closed) throw ImageIoError(name + ": cannot write: " + nonempty(out->geterror(), "write failed"));
        file.commit();
    } catch (const AtomicFileError& e) {
        throw ImageIoError(e.what());
    }
}

Image read_image(const std::filesystem::path& path) {
    const std::string name = path.string();
    auto in = OIIO::ImageInput::open(name);
    if (!in) throw ImageIoError(name + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) throw ImageIoError(name + ": empty image");
    std::vector<float> data(std::size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
        throw ImageIoError(name + ": cannot read image: " + in->geterror());
    Image image(spec.width, spec.height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) image.pixels[i][c] = data[i * spec.nchannels + std::min(c, spec.nchannels - 1)];
    return image;
}

bool supports_16_bits(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".png" || ext == ".tif" || ext == ".tiff";
}

bool can_write_format(const std::filesystem::path& path) {
    if (is_device(path)) return OIIO::ImageOutput::create(device_format_name(path).string()) != nullptr;
    if (path.extension().empty()) return false;
    return OIIO::ImageOutput::create(path.string()) != nullptr;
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
    const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(drawable_text(text), style.size, style.font.string());
    if (!box.defined()) throw ImageIoError("cannot measure text with the font " + style.font.string() + ": " + OIIO::geterror());
    return box.width();
}

void draw_text(Image& image, int x, int y, std::string_view text, const TextStyle& style) {
    if (text.empty() || image.width <= 0 || image.height <= 0) return;
    check_font(style);
    // An ImageBuf over our own pixels: OpenImageIO draws straight into them.
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buffer(spec, image.pixels.data());
    const float color[3] = {style.color.r, style.color.g, style.color.b};
    if (!OIIO::ImageBufAlgo::render_text(buffer, x, y, drawable_text(text), style.size, style.font.string(), color,
                                         OIIO::ImageBufAlgo::TextAlignX::Center, OIIO::ImageBufAlgo::TextAlignY::Center))
        throw ImageIoError("cannot draw text with the font " + style.font.string() + ": " + buffer.geterror());
}

std::optional<std::string> read_preset_metadata(const std::filesystem::path& path) {
    const std::string name = path.string();
    // Only the reader the extension names: ImageInput::open would hand a file
    // that is not what its name says to every decoder OpenImageIO has, each of
    // them another parser for a hostile file to reach.
    const std::string ext = lower_extension(path);
    auto in = ext.size() > 1 ? OIIO::ImageInput::create(ext.substr(1)) : nullptr;
    if (!in) {
        OIIO::geterror();  // create's "no such format" is ours to report
        throw ImageIoError(name + ": cannot read image: no image format for the extension '" + path.extension().string() + "'");
    }
    OIIO::ImageSpec spec;
    if (!in->open(name, spec))
        throw ImageIoError(name + ": cannot read image: " +
                           nonempty(one_line(in->geterror()), (std::string("not a valid ") + in->format_name() + " file").c_str()));
    const std::string value = spec.get_string_attribute(kPresetAttribute);
    in->close();
    in->geterror();  // warnings of a damaged but readable file do not outlive it
    if (value.empty()) return std::nullopt;
    return value;
}

}  // namespace shadelab
