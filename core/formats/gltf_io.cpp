// glTF 2.0 files (docs/gltf.md): reading them whole, the .glb container, and
// parsing through tinygltf. gltf_write.cpp, gltf_mesh.cpp and gltf_read.cpp
// build export and import on these.
//
// tinygltf parses and serialises; everything it hands back is checked
// before it is used: indices against their arrays, accessors against their
// buffer views, buffer views against their buffers, the .glb container against
// its own header. A hostile file gets a GltfError naming the field, never a
// read out of bounds.
#include "core/formats/gltf_io.h"

#include "core/formats/bounded_read.h"
#include "core/formats/gltf_tinygltf.h"
#include "core/formats/gltf_offsets.h"
#include "core/formats/json_depth.h"

#include <cstdint>
#include <system_error>

namespace shadelab::gltf_detail {

namespace fs = std::filesystem;

namespace {

// glTF 2.0 specification, "Binary glTF Layout": a 12-byte header (magic,
// version, length), a JSON chunk, an optional BIN chunk, all little-endian.

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"

std::uint32_t read_u32(std::string_view bytes, std::size_t offset) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes[offset + i]);
    return v;
}

void append_u32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}

bool looks_like_glb(std::string_view bytes) { return bytes.size() >= 4 && read_u32(bytes, 0) == kGlbMagic; }

}  // namespace

// ---------------------------------------------------------------- files

std::string read_whole_file(const fs::path& path, const std::string& source) {
    try {
        return read_bounded(path, kGltfRead, source);
    } catch (const BoundedReadError& e) {
        throw GltfError(e.source(), e.reason());
    }
}

// ---------------------------------------------------------------- the .glb container

// Checks every length of the container against the bytes there are, in 64-bit
// arithmetic, before tinygltf sees them.
GlbChunks split_glb(std::string_view bytes, const std::string& source) {
    const std::uint64_t size = bytes.size();
    if (size < 12) throw GltfError(source, "truncated .glb: " + std::to_string(size) + " bytes, less than the 12-byte header");
    if (read_u32(bytes, 4) != 2)
        throw GltfError(source, "GLB container version " + std::to_string(read_u32(bytes, 4)) + ", only version 2 is read");
    const std::uint64_t length = read_u32(bytes, 8);
    if (length > size)
        throw GltfError(source, "truncated .glb: the header says " + std::to_string(length) + " bytes, the file has " +
                                    std::to_string(size));
    if (length < size)
        throw GltfError(source, "the .glb header says " + std::to_string(length) + " bytes, the file has " +
                                    std::to_string(size));
    if (length < 20) throw GltfError(source, "truncated .glb: no JSON chunk");
    const std::uint64_t json_length = read_u32(bytes, 12);
    if (read_u32(bytes, 16) != kGlbChunkJson) throw GltfError(source, ".glb: the first chunk is not the JSON chunk");
    if (json_length > length - 20)
        throw GltfError(source, "truncated .glb: the JSON chunk claims " + std::to_string(json_length) + " bytes, " +
                                    std::to_string(length - 20) + " remain");
    GlbChunks chunks;
    chunks.json = bytes.substr(20, json_length);
    const std::uint64_t next = 20 + json_length;
    if (next == length) return chunks;
    if (length - next < 8) throw GltfError(source, "truncated .glb: an incomplete chunk header at byte " + std::to_string(next));
    const std::uint64_t bin_length = read_u32(bytes, next);
    if (read_u32(bytes, next + 4) != kGlbChunkBin)
        throw GltfError(source, ".glb: the chunk at byte " + std::to_string(next) + " is not a BIN chunk");
    if (bin_length > length - next - 8)
        throw GltfError(source, "truncated .glb: the BIN chunk claims " + std::to_string(bin_length) + " bytes, " +
                                    std::to_string(length - next - 8) + " remain");
    chunks.bin = bytes.substr(next + 8, bin_length);
    return chunks;
}

// A .glb of `json` (padded with spaces) and `bin` (padded with zeros).
std::string make_glb(std::string_view json, std::string_view bin) {
    const auto padded = [](std::size_t n) { return (n + 3) & ~std::size_t{3}; };
    const std::size_t json_size = padded(json.size()), bin_size = padded(bin.size());
    const std::size_t total = 12 + 8 + json_size + (bin.empty() ? 0 : 8 + bin_size);
    std::string out;
    out.reserve(total);
    append_u32(out, kGlbMagic);
    append_u32(out, 2);
    append_u32(out, static_cast<std::uint32_t>(total));
    append_u32(out, static_cast<std::uint32_t>(json_size));
    append_u32(out, kGlbChunkJson);
    out += json;
    out.append(json_size - json.size(), ' ');
    if (!bin.empty()) {
        append_u32(out, static_cast<std::uint32_t>(bin_size));
        append_u32(out, kGlbChunkBin);
        out += bin;
        out.append(bin_size - bin.size(), '\0');
    }
    return out;
}

namespace {

// ---------------------------------------------------------------- loading

// tinygltf turns JSON into its Value recursively: refuse absurd nesting first.
constexpr int kMaxGltfJsonDepth = 128;

void check_json_depth(std::string_view json, const std::string& source) {
    if (json_too_deep(json, kMaxGltfJsonDepth))
        throw GltfError(source, "the JSON is nested deeper than " + std::to_string(kMaxGltfJsonDepth) + " levels");
}

// tinygltf's messages end in newlines and may hold several lines: one line, "; "-separated.
std::string one_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
    return text;
}

// Images are never decoded: the preview uses no textures.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

bool file_exists(const std::string& path, void*) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::string expand_nothing(const std::string& path, void*) { return path; }  // no ~, no $VARIABLES

// External buffers and images, with the same size limit as the asset itself.
bool read_limited(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    try {
        const std::string bytes = read_whole_file(path, path);
        out->assign(bytes.begin(), bytes.end());
        return true;
    } catch (const GltfError& e) {
        if (err) *err += std::string(e.what()) + "\n";
        return false;
    }
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing through tinygltf is not used\n";
    return false;
}

}  // namespace

tinygltf::Model load_model(std::string_view bytes, const std::string& source, const fs::path& base_dir) {
    if (bytes.size() > kMaxGltfFileBytes) throw GltfError(source, "more than " + std::to_string(kMaxGltfFileBytes) + " bytes");
    tinygltf::TinyGLTF loader;
    loader.SetStoreOriginalJSONForExtrasAndExtensions(true);
    loader.SetImageLoader(ignore_image, nullptr);
    loader.SetFsCallbacks({file_exists, expand_nothing, read_limited, refuse_write, nullptr});
    tinygltf::Model model;
    std::string err, warn;
    bool ok;
    if (looks_like_glb(bytes)) {
        const std::string_view json = split_glb(bytes, source).json;
        check_json_depth(json, source);
        check_gltf_offsets(json, source);
        ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                         static_cast<unsigned int>(bytes.size()), base_dir.string());
    } else {
        check_json_depth(bytes, source);
        check_gltf_offsets(bytes, source);
        ok = loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                        base_dir.string());
    }
    if (!ok) throw GltfError(source, err.empty() ? "not a glTF file" : one_line(err));
    return model;
}

}  // namespace shadelab::gltf_detail
