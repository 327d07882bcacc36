// The glTF files' private door to tinygltf (docs/architecture.md): only the
// gltf_*.cpp files of core/formats include this header, and no other file
// includes tinygltf. gltf_io.h, their public header, speaks our own types.
#pragma once

#include "core/formats/gltf_io.h"

#include <tiny_gltf.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace shadelab::gltf_detail {

// The bytes of `path`, refused beyond kMaxGltfFileBytes; `source` names it in messages.
std::string read_whole_file(const std::filesystem::path& path, const std::string& source);

// The two chunks of a .glb, every length checked against the bytes there are.
struct GlbChunks {
    std::string_view json, bin;
};
GlbChunks split_glb(std::string_view bytes, const std::string& source);

// A .glb of `json` (padded with spaces) and `bin` (padded with zeros).
std::string make_glb(std::string_view json, std::string_view bin);

// A .gltf or .glb (told by its content) parsed by tinygltf, images not decoded,
// external buffers read from `base_dir` under the same size limit.
tinygltf::Model load_model(std::string_view bytes, const std::string& source, const std::filesystem::path& base_dir);

inline std::filesystem::path folder_of(const std::filesystem::path& path) { return path.parent_path(); }

// "what[i]" for messages.
inline std::string item(const char* what, std::size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

}  // namespace shadelab::gltf_detail
