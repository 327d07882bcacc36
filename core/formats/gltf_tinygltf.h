// The glTF files' private door to tinygltf (docs/architecture.md): only the
// gltf_*.cpp files of core/formats include this header, and no other file
// includes tinygltf. gltf_io.h, their public header, speaks our own types.
#pragma once

#include "core/formats/gltf_io.h"

#include <tiny_gltf.h>

#include <glm/mat4x4.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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

// The nodes of the default scene (else the first, else every root node), depth first,
// each with its field name ("nodes[i]") and its world transform (its parents' matrices
// or TRS times its own). Throws GltfError for a bad index, a cycle or a non-finite
// transform. Returns whether there was a node to start from.
using NodeVisitor = std::function<void(int index, const tinygltf::Node& node, const std::string& field, const glm::dmat4& world)>;
bool visit_nodes(const tinygltf::Model& model, const std::string& source, const NodeVisitor& visit);

// The default scene's KHR_lights_punctual lights, in node order (at most kMaxLights),
// placed by their nodes' world transforms, their strengths by the inverse of the export's
// light units, and its first camera, as the scene of a preset imported from another
// tool's file (gltf_lights_read.cpp; docs/gltf.md, "The file's lights and camera");
// nothing when no light is placed. What is dropped or clamped goes to `warnings` as
// "<source>: <field>: <reason>". Throws GltfError for a broken node hierarchy.
std::optional<Scene> read_gltf_scene(const tinygltf::Model& model, const std::string& source,
                                     std::vector<std::string>& warnings);

inline std::filesystem::path folder_of(const std::filesystem::path& path) { return path.parent_path(); }

// "what[i]" for messages.
inline std::string item(const char* what, std::size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

}  // namespace shadelab::gltf_detail
