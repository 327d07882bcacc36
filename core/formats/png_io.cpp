// The only file that includes libpng.
//
// libpng reports errors by longjmp. Each function that calls setjmp below holds
// only plain values and pointers, and the handles and buffers it uses belong to
// its caller, so the jump skips no destructor; the callers free the handles.
#include "core/formats/png_io.h"

#include <png.h>

#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace shadelab {

namespace {

// Where the error callback leaves libpng's message before it jumps.
struct Failure {
    char message[256] = "";
};

void on_error(png_structp png, png_const_charp message) {
    auto* failure = static_cast<Failure*>(png_get_error_ptr(png));
    std::snprintf(failure->message, sizeof failure->message, "%s", message);
    png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // a damaged but readable file still reads

std::string reason(const Failure& failure, const char* fallback) {
    return failure.message[0] ? failure.message : fallback;
}

class File {
public:
    File(const std::filesystem::path& path, const char* mode) : file_(std::fopen(path.c_str(), mode)) {}
    ~File() {
        if (file_) std::fclose(file_);
    }
    File(const File&) = delete;
    File& operator=(const File&) = delete;
    std::FILE* get() const { return file_; }
    // Closes now, so that a failed flush (a full disk) is seen; false on error.
    bool close() {
        std::FILE* file = file_;
        file_ = nullptr;
        return std::fclose(file) == 0;
    }

private:
    std::FILE* file_;
};

// ---- writing ----

struct WriteHandles {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~WriteHandles() { png_destroy_write_struct(&png, info ? &info : nullptr); }
};

bool write_all(png_structp png, png_infop info, std::FILE* file, const PngWriteSpec& spec, png_text* texts,
               int text_count, const void* samples) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, file);
    png_set_IHDR(png, info, static_cast<png_uint_32>(spec.width), static_cast<png_uint_32>(spec.height), spec.bits,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // The colour tags the images have always carried (docs/cli.md): display values.
    if (spec.color_space == "sRGB")
        png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
    else if (spec.color_space == "Linear")
        png_set_gAMA(png, info, 1.0);
    png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
    if (text_count > 0) png_set_text(png, info, texts, text_count);
    png_write_info(png, info);
    if (spec.bits == 16) png_set_swap(png);  // PNG stores words big-endian
    const std::size_t row_bytes = std::size_t(spec.width) * 3 * (spec.bits == 16 ? 2 : 1);
    const auto* rows = static_cast<const png_byte*>(samples);
    for (int y = 0; y < spec.height; ++y) png_write_row(png, rows + row_bytes * std::size_t(y));
    png_write_end(png, info);
    return true;
}

// ---- reading ----

struct ReadHandles {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~ReadHandles() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

struct Header {
    png_uint_32 width = 0, height = 0;
    int channels = 0;
    int bits = 0;
    std::size_t row_bytes = 0;
};

// Opens `path` as a PNG and sets up the handles: throws PngError.
void open_png(File& file, ReadHandles& handles, Failure& failure) {
    if (!file.get()) throw PngError(std::strerror(errno));
    png_byte signature[8];
    if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
        png_sig_cmp(signature, 0, sizeof signature) != 0)
        throw PngError("not a valid PNG file");
    handles.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, on_error, on_warning);
    if (handles.png) handles.info = png_create_info_struct(handles.png);
    if (!handles.info) throw PngError("out of memory");
}

bool read_info(png_structp png, png_infop info, std::FILE* file, bool decode, Header& header) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_init_io(png, file);
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    if (!decode) return true;
    // Palettes become RGB(A), 1-, 2- and 4-bit grey 8-bit, a tRNS chunk alpha.
    png_set_expand(png);
    if (png_get_bit_depth(png, info) == 16) png_set_swap(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    header.width = png_get_image_width(png, info);
    header.height = png_get_image_height(png, info);
    header.channels = png_get_channels(png, info);
    header.bits = png_get_bit_depth(png, info);
    header.row_bytes = png_get_rowbytes(png, info);
    return true;
}

bool read_rows(png_structp png, png_bytepp rows) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_read_image(png, rows);
    return true;
}

}  // namespace

void write_png(const std::filesystem::path& path, const PngWriteSpec& spec, const void* samples) {
    if (spec.width <= 0 || spec.height <= 0) throw PngError("empty image");
    std::vector<png_text> texts(spec.texts.size());
    for (std::size_t i = 0; i < texts.size(); ++i) {
        const PngText& in = spec.texts[i];
        png_text& out = texts[i];
        out.compression = in.utf8 ? PNG_ITXT_COMPRESSION_NONE : PNG_TEXT_COMPRESSION_NONE;
        out.key = const_cast<png_charp>(in.key.c_str());  // libpng copies, never writes
        out.text = const_cast<png_charp>(in.text.c_str());
        out.text_length = in.utf8 ? 0 : in.text.size();
        out.itxt_length = in.utf8 ? in.text.size() : 0;
        out.lang = nullptr;
        out.lang_key = nullptr;
    }
    File file(path, "wb");
    if (!file.get()) throw PngError(std::strerror(errno));
    Failure failure;
    WriteHandles handles;
    handles.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, on_error, on_warning);
    if (handles.png) handles.info = png_create_info_struct(handles.png);
    if (!handles.info) throw PngError("out of memory");
    if (!write_all(handles.png, handles.info, file.get(), spec, texts.data(), static_cast<int>(texts.size()), samples))
        throw PngError(reason(failure, "write failed"));
    if (!file.close()) throw PngError(std::strerror(errno));
}

// A PNG opened and its header read: libpng's handles, its error text, and the file
// they read, kept together since libpng's handlers point into them.
struct OpenedPng {
    File file;
    Failure failure;
    ReadHandles handles;
    Header header;
    // decode: the header as read_png wants the pixels (read_info); false: as stored.
    OpenedPng(const std::filesystem::path& path, bool decode) : file(path, "rb") {
        open_png(file, handles, failure);
        if (!read_info(handles.png, handles.info, file.get(), decode, header))
            throw PngError("not a valid PNG file: " + reason(failure, "unreadable header"));
    }
};

PngPixels read_png(const std::filesystem::path& path) {
    OpenedPng opened(path, true);
    const Header& header = opened.header;
    ReadHandles& handles = opened.handles;
    Failure& failure = opened.failure;
    std::vector<png_byte> bytes(header.row_bytes * header.height);
    std::vector<png_bytep> rows(header.height);
    for (png_uint_32 y = 0; y < header.height; ++y) rows[y] = bytes.data() + header.row_bytes * y;
    if (!read_rows(handles.png, rows.data())) throw PngError("not a valid PNG file: " + reason(failure, "unreadable pixels"));

    PngPixels pixels;
    pixels.width = static_cast<int>(header.width);
    pixels.height = static_cast<int>(header.height);
    pixels.channels = header.channels;
    const std::size_t count = std::size_t(header.width) * header.height * header.channels;
    pixels.samples.resize(count);
    // A multiply by the reciprocal, as image libraries convert integer samples to float.
    if (header.bits == 16) {
        constexpr float scale = 1.0f / 65535.0f;
        for (std::size_t i = 0; i < count; ++i) {
            std::uint16_t word;
            std::memcpy(&word, bytes.data() + 2 * i, sizeof word);
            pixels.samples[i] = float(word) * scale;
        }
    } else {
        constexpr float scale = 1.0f / 255.0f;
        for (std::size_t i = 0; i < count; ++i) pixels.samples[i] = float(bytes[i]) * scale;
    }
    return pixels;
}

PngColorChunks read_png_color_chunks(const std::filesystem::path& path) {
    OpenedPng opened(path, false);
    ReadHandles& handles = opened.handles;
    PngColorChunks chunks;
    chunks.srgb = png_get_valid(handles.png, handles.info, PNG_INFO_sRGB) != 0;
    double file_gamma = 0;
    if (png_get_gAMA(handles.png, handles.info, &file_gamma) && file_gamma > 0) {
        // gAMA stores the encoding exponent (1/2.2 = 0.45455); say the display gamma, rounded as viewers do.
        chunks.gamma = std::round(100.0 / file_gamma) / 100.0;
        char text[32];
        std::snprintf(text, sizeof text, "%.1f", *chunks.gamma);
        chunks.gamma_text = text;
    }
    return chunks;
}

std::optional<std::string> read_png_text(const std::filesystem::path& path, const std::string& key) {
    OpenedPng opened(path, false);
    ReadHandles& handles = opened.handles;
    png_textp texts = nullptr;
    const int count = png_get_text(handles.png, handles.info, &texts, nullptr);
    for (int i = 0; i < count; ++i) {
        if (key != texts[i].key) continue;
        // An iTXt chunk holds UTF-8; a tEXt chunk's bytes are kept as they are,
        // since Shadelab's older files put UTF-8 there too.
        const std::size_t length = texts[i].compression >= PNG_ITXT_COMPRESSION_NONE ? texts[i].itxt_length : texts[i].text_length;
        return std::string(texts[i].text, length);
    }
    return std::nullopt;
}

}  // namespace shadelab
