// The only file that includes OpenImageIO.
#include "core/image_io.h"

#include "core/atomic_file.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <system_error>

namespace shadelab {

namespace {

constexpr const char* kPresetAttribute = "shadelab:preset";

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

std::string nonempty(std::string text, const char* fallback) { return text.empty() ? fallback : text; }

}  // namespace

bool is_float_format(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".exr" || ext == ".hdr";
}

void write_image(const std::filesystem::path& path, const Image& image, const ImageWriteOptions& options) {
    const std::string name = path.string();
    auto out = OIIO::ImageOutput::create(name);
    if (!out) throw ImageIoError(name + ": no image format for the extension '" + path.extension().string() + "'");
    const bool floating = is_float_format(path);
    OIIO::TypeDesc type = floating ? OIIO::TypeDesc::FLOAT : options.bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
    const std::string ext = lower_extension(path);
    if (type == OIIO::TypeDesc::UINT16 && ext != ".png" && ext != ".tif" && ext != ".tiff") type = OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(image.width, image.height, 3, type);
    if (!options.preset_json.empty()) spec.attribute(kPresetAttribute, options.preset_json);
    spec.attribute("Software", "Shadelab");
    if (!floating) spec.attribute("oiio:ColorSpace", "Linear");  // display values, written without gamma

    // Floating-point formats get radiance as it is; integer formats get display
    // values in [0,1], quantised here as round(max * I) so no library rounding rule applies.
    std::vector<float> radiance;
    std::vector<std::uint8_t> bytes;
    std::vector<std::uint16_t> words;
    const void* data = nullptr;
    for (const glm::vec3& p : image.pixels)
        for (int c = 0; c < 3; ++c) {
            const float v = std::clamp(p[c], 0.0f, 1.0f);
            if (type == OIIO::TypeDesc::FLOAT) radiance.push_back(p[c]);
            else if (type == OIIO::TypeDesc::UINT16) words.push_back(static_cast<std::uint16_t>(v * 65535.0f + 0.5f));
            else bytes.push_back(to_display_byte(v));
        }
    data = type == OIIO::TypeDesc::FLOAT ? static_cast<const void*>(radiance.data())
           : type == OIIO::TypeDesc::UINT16 ? static_cast<const void*>(words.data())
                                             : static_cast<const void*>(bytes.data());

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

std::optional<std::string> read_preset_metadata(const std::filesystem::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) throw ImageIoError(path.string() + ": cannot read image: " + OIIO::geterror());
    const std::string value = in->spec().get_string_attribute(kPresetAttribute);
    if (value.empty()) return std::nullopt;
    return value;
}

}  // namespace shadelab
