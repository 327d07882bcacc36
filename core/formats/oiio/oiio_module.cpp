// The OpenImageIO module: the only file that includes OpenImageIO. Built as a
// shared module that the core loads on first use (core/formats/oiio_loader.cpp),
// so that commands writing PNG or no image at all never start OpenImageIO and
// its hundreds of libraries (docs/startup.md).
#include "core/formats/oiio/oiio_api.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr const char* kSoftware = "Shadelab";

std::string nonempty(std::string text, const char* fallback) { return text.empty() ? fallback : text; }

// OpenImageIO's messages may hold several lines: one line, "; "-separated.
std::string one_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
    return text;
}

int fail(const std::string& message, char* error, size_t error_size) {
    if (error_size > 0) std::snprintf(error, error_size, "%s", message.c_str());
    return 0;
}

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

int can_write(const char* name) { return OIIO::ImageOutput::create(name) != nullptr; }

int write(const char* name, const char* temp_path, int width, int height, int type, const void* pixels,
          const char* preset_json, const char* color_space, char* error, size_t error_size) {
    auto out = OIIO::ImageOutput::create(name);
    if (!out) return fail(std::string(name) + ": no image format for the file's extension", error, error_size);
    const OIIO::TypeDesc format = type == SHADELAB_OIIO_FLOAT    ? OIIO::TypeDesc::FLOAT
                                  : type == SHADELAB_OIIO_UINT16 ? OIIO::TypeDesc::UINT16
                                                                 : OIIO::TypeDesc::UINT8;
    OIIO::ImageSpec spec(width, height, 3, format);
    if (preset_json && *preset_json) spec.attribute("shadelab:preset", preset_json);
    spec.attribute("Software", kSoftware);
    if (color_space && *color_space) {
        if (type == SHADELAB_OIIO_FLOAT) {
            // OpenImageIO 2.4's OpenEXR writer drops every "oiio:" attribute and its reader
            // calls every file "Linear", so a float file says what its values are with
            // OpenEXR's own attributes: the colorInteropID (OpenEXR 3.4; readers before it
            // keep it as a string) and the Rec.709 primaries with D65 white, which are
            // the primaries of both colour spaces (docs/model.md, "What the numbers are").
            spec.attribute("colorInteropID", color_space);
            static const float rec709[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
            spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), rec709);
        } else {
            spec.attribute("oiio:ColorSpace", color_space);
        }
    }
    if (!out->open(temp_path, spec))
        return fail(std::string(name) + ": cannot write: " + nonempty(out->geterror(), "open failed"), error, error_size);
    const bool written = out->write_image(format, pixels);
    const bool closed = out->close();
    if (!written || !closed)
        return fail(std::string(name) + ": cannot write: " + nonempty(out->geterror(), "write failed"), error, error_size);
    return 1;
}

int read(const char* name, shadelab_oiio_allocate allocate, void* context, char* error, size_t error_size) {
    auto in = OIIO::ImageInput::open(name);
    if (!in) return fail(std::string(name) + ": cannot read image: " + OIIO::geterror(), error, error_size);
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return fail(std::string(name) + ": empty image", error, error_size);
    float* data = allocate(context, spec.width, spec.height, spec.nchannels);
    if (!data) return fail(std::string(name) + ": cannot read image: out of memory", error, error_size);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data))
        return fail(std::string(name) + ": cannot read image: " + in->geterror(), error, error_size);
    return 1;
}

int read_attribute(const char* name, const char* extension, const char* attribute, int* found, shadelab_oiio_store store, void* context,
                   char* error, size_t error_size) {
    *found = 0;
    // Only the reader the extension names: ImageInput::open would hand a file
    // that is not what its name says to every decoder OpenImageIO has, each of
    // them another parser for a hostile file to reach.
    const std::string ext = lower(extension);
    auto in = ext.size() > 1 ? OIIO::ImageInput::create(ext.substr(1)) : nullptr;
    if (!in) {
        OIIO::geterror();  // create's "no such format" is ours to report
        return fail(std::string(name) + ": cannot read image: no image format for the extension '" + extension + "'",
                    error, error_size);
    }
    OIIO::ImageSpec spec;
    if (!in->open(name, spec))
        return fail(std::string(name) + ": cannot read image: " +
                        nonempty(one_line(in->geterror()), (std::string("not a valid ") + in->format_name() + " file").c_str()),
                    error, error_size);
    const std::string value = spec.get_string_attribute(attribute);
    in->close();
    in->geterror();  // warnings of a damaged but readable file do not outlive it
    if (!value.empty()) {
        *found = 1;
        store(context, value.data(), value.size());
    }
    return 1;
}

int text_width(const char* text, int size, const char* font, int* width, char* error, size_t error_size) {
    const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, size, font);
    if (!box.defined()) return fail(std::string("cannot measure text with the font ") + font + ": " + OIIO::geterror(), error, error_size);
    *width = box.width();
    return 1;
}

int draw_text(float* pixels, int width, int height, int x, int y, const char* text, int size, const char* font,
              const float color[3], char* error, size_t error_size) {
    // An ImageBuf over the caller's pixels: OpenImageIO draws straight into them.
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buffer(spec, pixels);
    if (!OIIO::ImageBufAlgo::render_text(buffer, x, y, text, size, font, OIIO::cspan<float>(color, 3), OIIO::ImageBufAlgo::TextAlignX::Center,
                                         OIIO::ImageBufAlgo::TextAlignY::Center))
        return fail(std::string("cannot draw text with the font ") + font + ": " + buffer.geterror(), error, error_size);
    return 1;
}

int write_channels(const char* name, const char* temp_path, int width, int height, int channels, const char* const* names,
                   const float* const* data, const int* strides, const char* preset_json, char* error, size_t error_size) {
    auto out = OIIO::ImageOutput::create(name);
    if (!out) return fail(std::string(name) + ": no image format for the file's extension", error, error_size);
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
    spec.channelnames.assign(names, names + channels);
    if (preset_json && *preset_json) spec.attribute("shadelab:preset", preset_json);
    spec.attribute("Software", kSoftware);
    if (!out->open(temp_path, spec))
        return fail(std::string(name) + ": cannot write: " + nonempty(out->geterror(), "open failed"), error, error_size);
    // One interleaved row at a time: the whole image is never copied.
    std::vector<float> row(static_cast<std::size_t>(width) * channels);
    bool written = true;
    for (int y = 0; y < height && written; ++y) {
        for (int c = 0; c < channels; ++c) {
            const float* source = data[c] + static_cast<std::size_t>(y) * width * strides[c];
            for (int x = 0; x < width; ++x) row[static_cast<std::size_t>(x) * channels + c] = source[static_cast<std::size_t>(x) * strides[c]];
        }
        written = out->write_scanline(y, 0, OIIO::TypeDesc::FLOAT, row.data());
    }
    const bool closed = out->close();
    if (!written || !closed)
        return fail(std::string(name) + ": cannot write: " + nonempty(out->geterror(), "write failed"), error, error_size);
    return 1;
}

constexpr ShadelabOiioApi kApi = {SHADELAB_OIIO_API_VERSION, can_write, write, read, read_attribute, text_width, draw_text,
                                  write_channels};

}  // namespace

extern "C" __attribute__((visibility("default"))) const ShadelabOiioApi* shadelab_oiio_api(void) { return &kApi; }
