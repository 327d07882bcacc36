// Image-metadata import (`shadelab import IMAGE.png|IMAGE.exr`): the preset
// `shadelab render` stores in the image's `shadelab:preset` attribute, read
// with read_preset_metadata and checked with parse_preset, as
// editor/cli/import_image.cpp does. OpenImageIO reads files, so every
// input goes through a file in /dev/shm (no disk, and write_image's fsync is free there).
//
// The first byte chooses the mode:
//   'p', 'e'  the rest is the bytes of a .png / .exr file. PNG chunk CRCs are
//             recomputed first, so that libpng does not drop every mutated chunk
//             (the fuzzer sees no coverage inside the uninstrumented OpenImageIO).
//   'P', 'E'  the rest is preset text: written into a 1x1 PNG / EXR by
//             write_image exactly as `shadelab render` writes it (the canonical
//             text), then imported. The import must give back that very text.
//   other     as 'p'.
// The only documented failures are an ImageIoError and a PresetError, each
// naming the file.
#include "core/render/image.h"
#include "core/formats/image_io.h"
#include "core/formats/preset_io.h"

#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz_image_metadata: %s\n%s\n", what, detail.c_str());
    std::abort();
}

struct Scratch {
    fs::path folder;
    Scratch() {
        std::error_code ec;
        const fs::path base = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path(ec);
        folder = base / ("shadelab-fuzz-image-" + std::to_string(::getpid()));
        fs::create_directories(folder, ec);
        if (ec) fail("cannot make the scratch folder", folder.string() + ": " + ec.message());
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(folder, ec);
    }
};

// CRC-32 of ISO 3309 / PNG (ISO/IEC 15948 Annex D), bitwise.
std::uint32_t crc32(const char* data, std::size_t size) {
    static const std::array<std::uint32_t, 256> table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < size; ++i) c = table[(c ^ static_cast<unsigned char>(data[i])) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

std::uint32_t read_be32(const std::string& s, std::size_t at) {
    return (std::uint32_t(static_cast<unsigned char>(s[at])) << 24) | (std::uint32_t(static_cast<unsigned char>(s[at + 1])) << 16) |
           (std::uint32_t(static_cast<unsigned char>(s[at + 2])) << 8) | std::uint32_t(static_cast<unsigned char>(s[at + 3]));
}

// Every complete chunk after the 8-byte signature gets its correct CRC.
void fix_png_crcs(std::string& png) {
    std::size_t at = 8;
    while (at + 12 <= png.size()) {
        const std::uint64_t length = read_be32(png, at);
        if (length > png.size() - at - 12) break;
        const std::uint32_t crc = crc32(png.data() + at + 4, static_cast<std::size_t>(length) + 4);
        const std::size_t where = at + 8 + static_cast<std::size_t>(length);
        for (int i = 0; i < 4; ++i) png[where + i] = static_cast<char>((crc >> (24 - 8 * i)) & 0xFF);
        at = where + 4;
    }
}

void write_bytes(const fs::path& path, std::string_view bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) fail("cannot write the scratch file", path.string());
}

// import_image.cpp's path: the metadata, then the preset it holds. Returns the metadata text.
std::optional<std::string> import(const fs::path& path) {
    std::optional<std::string> text;
    try {
        text = shadelab::read_preset_metadata(path);
    } catch (const shadelab::ImageIoError& e) {
        if (std::string_view(e.what()).rfind(path.string() + ": ", 0) != 0) fail("an ImageIoError that does not name the file", e.what());
        return std::nullopt;
    }
    if (!text) return std::nullopt;
    const std::string source = path.string() + " (metadata)";
    try {
        const shadelab::Preset preset = shadelab::parse_preset(*text, source);
        const std::string once = shadelab::format_preset(preset);
        if (shadelab::format_preset(shadelab::parse_preset(once, "canonical.json")) != once)
            fail("an imported preset whose canonical text is not a fixed point", once);
    } catch (const shadelab::PresetError& e) {
        if (e.source() != source) fail("a PresetError that does not name the image", e.what());
    }
    return text;
}

}  // namespace

// OpenImageIO's PNG reader leaves a truncated file by libpng's longjmp, past
// the destructor of an error string: 31 bytes lost per such file, inside
// libOpenImageIO (not instrumented, not ours). LeakSanitizer ignores leaks
// allocated under it; a leak in our code is still an error.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOpenImageIO.so\n"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Scratch scratch;
    if (size == 0) return 0;
    const char mode = static_cast<char>(data[0]);
    std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);

    if (mode == 'P' || mode == 'E') {
        // What `shadelab render` writes for a preset, then what `shadelab import` reads back.
        shadelab::Preset preset;
        try {
            preset = shadelab::parse_preset(rest, "fuzz.json");
        } catch (const shadelab::PresetError&) {
            return 0;
        }
        const fs::path path = scratch.folder / (mode == 'P' ? "render.png" : "render.exr");
        shadelab::ImageWriteOptions options;
        options.preset_json = shadelab::format_preset(preset);
        shadelab::Image image(1, 1);
        try {
            shadelab::write_image(path, image, options);
        } catch (const shadelab::ImageIoError& e) {
            fail("cannot write a 1x1 image", e.what());
        }
        const std::optional<std::string> back = import(path);
        if (back != options.preset_json)
            fail("the preset stored in the image does not come back whole",
                 options.preset_json + "\n--- came back as ---\n" + back.value_or("(nothing)"));
        return 0;
    }

    const bool exr = mode == 'e';
    if (!exr) fix_png_crcs(rest);
    const fs::path path = scratch.folder / (exr ? "input.exr" : "input.png");
    write_bytes(path, rest);
    import(path);
    return 0;
}
