// glTF 2.0 export and import (docs/gltf.md). The only file that includes tinygltf.
//
// tinygltf parses and serialises; everything it hands back is checked here
// before it is used: indices against their arrays, accessors against their
// buffer views, buffer views against their buffers, the .glb container against
// its own header. A hostile file gets a GltfError naming the field, never a
// read out of bounds.
#include "core/formats/gltf_io.h"

#include "core/formats/atomic_file.h"
#include "core/formats/material_mapping.h"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace shadelab {

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------- files

std::string read_whole_file(const fs::path& path, const std::string& source) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw GltfError(source, "is a directory, not a glTF file");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) throw GltfError(source, "cannot open the file (missing or unreadable)");
    if (size > kMaxGltfFileBytes)
        throw GltfError(source, "is " + std::to_string(size) + " bytes, more than the " +
                                    std::to_string(kMaxGltfFileBytes) + " this reads");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw GltfError(source, "cannot open the file (missing or unreadable)");
    std::string bytes(static_cast<std::size_t>(size), '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    if (static_cast<std::uintmax_t>(in.gcount()) != size) throw GltfError(source, "read error");
    return bytes;
}

// ---------------------------------------------------------------- the .glb container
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

struct GlbChunks {
    std::string_view json, bin;
};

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

// ---------------------------------------------------------------- loading

// tinygltf turns JSON into its Value recursively: refuse absurd nesting first.
constexpr int kMaxJsonDepth = 128;

void check_json_depth(std::string_view json, const std::string& source) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < json.size(); ++i) {
        const char c = json[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth)
                throw GltfError(source, "the JSON is nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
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
        check_json_depth(split_glb(bytes, source).json, source);
        ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                         static_cast<unsigned int>(bytes.size()), base_dir.string());
    } else {
        check_json_depth(bytes, source);
        ok = loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                        base_dir.string());
    }
    if (!ok) throw GltfError(source, err.empty() ? "not a glTF file" : one_line(err));
    return model;
}

fs::path folder_of(const fs::path& path) { return path.parent_path(); }

// ---------------------------------------------------------------- export

using tinygltf::Value;

Value number_array(std::initializer_list<double> values) {
    Value::Array array;
    for (double v : values) array.emplace_back(v);
    return Value(std::move(array));
}

// Appends `bytes` to buffer 0 at a 4-byte boundary; returns the new buffer view's index.
int add_buffer_view(tinygltf::Model& model, const void* bytes, std::size_t size, int target) {
    std::vector<unsigned char>& data = model.buffers[0].data;
    data.resize((data.size() + 3) & ~std::size_t{3}, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* first = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), first, first + size);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& model, int view, int component_type, int type, std::size_t count) {
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = count;
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
}

// The preview mesh: positions (with the min/max glTF requires), unit normals, indices.
int add_mesh(tinygltf::Model& model, Mesh mesh) {
    if (mesh.normals.size() != mesh.positions.size()) average_face_normals(mesh);
    for (glm::vec3& n : mesh.normals) {
        const float len = glm::length(n);
        n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0, 0, 1);
    }
    if (model.buffers.empty()) model.buffers.emplace_back();
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = 0;

    const std::size_t n = mesh.positions.size();
    const int positions = add_accessor(
        model, add_buffer_view(model, mesh.positions.data(), n * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    model.accessors[positions].minValues = {lo.x, lo.y, lo.z};
    model.accessors[positions].maxValues = {hi.x, hi.y, hi.z};
    primitive.attributes["POSITION"] = positions;
    primitive.attributes["NORMAL"] = add_accessor(
        model, add_buffer_view(model, mesh.normals.data(), n * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);

    // 16-bit indices when every index fits below 65535 (the primitive-restart value glTF reserves).
    if (n < 65535) {
        std::vector<std::uint16_t> small(mesh.indices.begin(), mesh.indices.end());
        primitive.indices = add_accessor(
            model, add_buffer_view(model, small.data(), small.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
            TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, small.size());
    } else {
        primitive.indices = add_accessor(
            model, add_buffer_view(model, mesh.indices.data(), mesh.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, mesh.indices.size());
    }
    std::vector<unsigned char>& data = model.buffers[0].data;
    data.resize((data.size() + 3) & ~std::size_t{3}, 0);

    tinygltf::Mesh gltf_mesh;
    gltf_mesh.name = "preview";
    gltf_mesh.primitives.push_back(primitive);
    model.meshes.push_back(gltf_mesh);
    tinygltf::Node node;
    node.name = "preview";
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    model.nodes.push_back(node);
    return static_cast<int>(model.nodes.size() - 1);
}

// The unit quaternion turning a node's -z axis to `forward` with its +y axis
// as close to `up` as possible (glTF cameras and lights look down -z).
glm::dquat look_rotation(glm::dvec3 forward, glm::dvec3 up) {
    forward = glm::normalize(forward);
    glm::dvec3 right = glm::cross(forward, up);
    if (glm::length(right) < 1e-12) right = glm::cross(forward, std::abs(forward.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0));
    right = glm::normalize(right);
    const glm::dvec3 true_up = glm::cross(right, forward);
    return glm::normalize(glm::quat_cast(glm::dmat3(right, true_up, -forward)));
}

void set_rotation(tinygltf::Node& node, const glm::dquat& q) { node.rotation = {q.x, q.y, q.z, q.w}; }

// The scene's lights as KHR_lights_punctual and its camera as a glTF camera.
std::vector<int> add_lights_and_camera(tinygltf::Model& model, const Scene& scene, std::vector<std::string>& warnings) {
    std::vector<int> nodes;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        const std::string field = "scene.lights[" + std::to_string(i) + "]";
        if (!light.enabled) {
            warnings.push_back(field + ": disabled, not exported as a glTF light (it stays in the material's extras)");
            continue;
        }
        // glTF lights have one colour in [0,1] and an intensity: Ld, split into its hue and its peak.
        const glm::dvec3 colour = light.diffuse * light.intensity;
        const double peak = std::max({colour.r, colour.g, colour.b});
        tinygltf::Light gltf_light;
        gltf_light.name = field;
        gltf_light.type = light.type == LightType::point ? "point" : "directional";
        gltf_light.color = peak > 0 ? std::vector<double>{colour.r / peak, colour.g / peak, colour.b / peak}
                                    : std::vector<double>{1, 1, 1};
        gltf_light.intensity = peak;
        Value::Object extras;
        extras["diffuse"] = number_array({light.diffuse.r, light.diffuse.g, light.diffuse.b});
        extras["specular"] = number_array({light.specular.r, light.specular.g, light.specular.b});
        extras["intensity"] = Value(light.intensity);
        if (light.type == LightType::point)
            extras["attenuation"] = Value(Value::Object{{"c1", Value(light.attenuation.c1)},
                                                        {"c2", Value(light.attenuation.c2)},
                                                        {"c3", Value(light.attenuation.c3)}});
        gltf_light.extras = Value(std::move(extras));
        model.lights.push_back(gltf_light);

        tinygltf::Node node;
        node.name = field;
        if (light.type == LightType::point) node.translation = {light.position.x, light.position.y, light.position.z};
        else set_rotation(node, look_rotation(light.direction, {0, 1, 0}));
        node.extensions["KHR_lights_punctual"] =
            Value(Value::Object{{"light", Value(static_cast<int>(model.lights.size() - 1))}});
        model.nodes.push_back(node);
        nodes.push_back(static_cast<int>(model.nodes.size() - 1));
    }
    if (!model.lights.empty() &&
        std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_lights_punctual") == model.extensionsUsed.end())
        model.extensionsUsed.push_back("KHR_lights_punctual");

    const Camera& c = scene.camera;
    tinygltf::Camera camera;
    camera.name = "scene.camera";
    camera.type = "perspective";
    camera.perspective.yfov = c.fov_y * M_PI / 180.0;
    camera.perspective.aspectRatio = double(scene.render.width) / scene.render.height;
    camera.perspective.znear = 0.01;
    // Our renderer has no far plane; glTF's infinite projection (no zfar) is
    // not written by tinygltf, so the far plane goes well beyond the scene.
    camera.perspective.zfar = 1000.0 * std::max(1.0, glm::length(c.target - c.eye));
    model.cameras.push_back(camera);
    tinygltf::Node node;
    node.name = "scene.camera";
    node.camera = static_cast<int>(model.cameras.size() - 1);
    node.translation = {c.eye.x, c.eye.y, c.eye.z};
    set_rotation(node, look_rotation(c.target - c.eye, c.up));
    model.nodes.push_back(node);
    nodes.push_back(static_cast<int>(model.nodes.size() - 1));
    return nodes;
}

// Replaces the JSON string token `placeholder` in `json` by `replacement`.
// Returns false unless the token occurs exactly once.
bool replace_placeholder(std::string& json, const std::string& placeholder, const std::string& replacement) {
    const std::string token = "\"" + placeholder + "\"";
    const std::size_t at = json.find(token);
    if (at == std::string::npos || json.find(token, at + 1) != std::string::npos) return false;
    json.replace(at, token.size(), replacement);
    return true;
}

// format_preset's text, trimmed, its lines indented to sit at `column`.
std::string indented_preset(const Preset& preset, std::size_t column) {
    std::string text = format_preset(preset);
    while (!text.empty() && text.back() == '\n') text.pop_back();
    std::string out;
    for (char c : text) {
        out += c;
        if (c == '\n') out.append(column, ' ');
    }
    return out;
}

}  // namespace

GltfExport export_gltf(const Preset& preset, const GltfExportOptions& options) {
    GltfExport result;
    const Material material = preset.material.value_or(Material{});
    const Scene scene = preset.scene.value_or(Scene{});

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "Shadelab " SHADELAB_VERSION;

    Mapped<PbrFactors> mapped = phong_to_pbr(material, scene.render.specular_model, options.metallic);
    for (const std::string& w : mapped.warnings) result.warnings.push_back("material: " + w);
    const PbrFactors& f = mapped.value;
    tinygltf::Material gltf_material;
    gltf_material.name = preset.name.empty() ? "Shadelab material" : preset.name;
    gltf_material.pbrMetallicRoughness.baseColorFactor = {f.base_color.r, f.base_color.g, f.base_color.b, f.base_color.a};
    gltf_material.pbrMetallicRoughness.metallicFactor = f.metallic;
    gltf_material.pbrMetallicRoughness.roughnessFactor = f.roughness;
    gltf_material.extensions["KHR_materials_specular"] = Value(Value::Object{
        {"specularFactor", Value(f.specular)},
        {"specularColorFactor", number_array({f.specular_color.r, f.specular_color.g, f.specular_color.b})}});
    model.extensionsUsed.push_back("KHR_materials_specular");

    std::vector<int> roots;
    if (options.mesh) roots.push_back(add_mesh(model, *options.mesh));
    if (options.lights) {
        const std::vector<int> more = add_lights_and_camera(model, scene, result.warnings);
        roots.insert(roots.end(), more.begin(), more.end());
    }
    if (!roots.empty()) {
        tinygltf::Scene gltf_scene;
        gltf_scene.name = preset.name;
        gltf_scene.nodes = roots;
        model.scenes.push_back(gltf_scene);
        model.defaultScene = 0;
    }

    // The whole preset goes into the material's extras as format_preset's text,
    // spliced in after serialisation: tinygltf's Value would turn integers
    // beyond 2^31 into other numbers, and the point is to lose nothing.
    std::string placeholder = "shadelab-preset";
    std::string json, bin;
    for (int attempt = 0;; ++attempt) {
        gltf_material.extras = Value(placeholder);
        model.materials = {gltf_material};
        std::ostringstream out;
        tinygltf::TinyGLTF writer;
        if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!options.binary, /*writeBinary=*/options.binary))
            throw GltfError("glTF export", "tinygltf could not serialise the asset");
        std::string bytes = out.str();
        if (options.binary) {
            const GlbChunks chunks = split_glb(bytes, "glTF export");
            json = std::string(chunks.json);
            bin = std::string(chunks.bin);
        } else {
            json = std::move(bytes);
        }
        // Indent the preset's lines like the line that holds the placeholder.
        const std::size_t at = json.find("\"" + placeholder + "\"");
        const std::size_t line_start = at == std::string::npos ? 0 : json.rfind('\n', at) + 1;
        const std::size_t column = json.find_first_not_of(' ', line_start) - line_start;
        if (replace_placeholder(json, placeholder, indented_preset(preset, column))) break;
        if (attempt == 8) throw GltfError("glTF export", "cannot place the preset in the material's extras");
        placeholder += "-" + std::to_string(attempt);  // the name held the token: pick another
    }
    if (options.binary) {
        while (!json.empty() && json.back() == ' ') json.pop_back();  // tinygltf's padding; make_glb pads again
        result.bytes = make_glb(json, bin);
    } else {
        result.bytes = json + "\n";
    }
    return result;
}

std::vector<std::string> write_gltf(const fs::path& path, const Preset& preset, const GltfExportOptions& options) {
    GltfExport exported = export_gltf(preset, options);
    write_file_atomically(path, exported.bytes);
    return exported.warnings;
}

// ---------------------------------------------------------------- import: checked access

namespace {

// "what[i]" for messages.
std::string item(const char* what, std::size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

template <class T>
const T& checked_index(const std::vector<T>& items, long long index, const char* what, const std::string& field,
                       const std::string& source) {
    if (index < 0 || static_cast<unsigned long long>(index) >= items.size())
        throw GltfError(source, field + ": refers to " + item(what, static_cast<std::size_t>(std::max(index, 0LL))) +
                                    (index < 0 ? " (negative index " + std::to_string(index) + ")" : "") + ", but there are " +
                                    std::to_string(items.size()));
    return items[static_cast<std::size_t>(index)];
}

std::string component_name(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE (5120)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE (5121)";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT (5122)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT (5123)";
        case TINYGLTF_COMPONENT_TYPE_INT: return "INT (5124)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT (5125)";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT (5126)";
        default: return std::to_string(type);
    }
}

// An accessor's elements, every byte of which lies inside its buffer.
struct ElementRange {
    const unsigned char* first = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int component_type = 0;
};

ElementRange checked_accessor(const tinygltf::Model& model, int index, const std::string& field, int type,
                              std::initializer_list<int> component_types, const std::string& source) {
    const tinygltf::Accessor& accessor = checked_index(model.accessors, index, "accessors", field, source);
    const std::string where = item("accessors", static_cast<std::size_t>(index));
    if (accessor.sparse.isSparse) throw GltfError(source, where + ": sparse accessors are not supported");
    if (accessor.type != type)
        throw GltfError(source, where + " (" + field + "): expected type " + (type == TINYGLTF_TYPE_VEC3 ? "VEC3" : "SCALAR") +
                                    ", got type code " + std::to_string(accessor.type));
    if (std::find(component_types.begin(), component_types.end(), accessor.componentType) == component_types.end()) {
        std::string expected;
        for (int t : component_types) expected += (expected.empty() ? "" : " or ") + component_name(t);
        throw GltfError(source, where + " (" + field + "): componentType " + component_name(accessor.componentType) +
                                    ", expected " + expected);
    }
    if (accessor.count == 0) throw GltfError(source, where + ": count is 0");
    if (accessor.count > kMaxGltfElements)
        throw GltfError(source, where + ": count " + std::to_string(accessor.count) + " is more than the " +
                                    std::to_string(kMaxGltfElements) + " this reads");
    if (accessor.bufferView < 0) throw GltfError(source, where + ": has no bufferView (all zeros), nothing to draw");
    const tinygltf::BufferView& view =
        checked_index(model.bufferViews, accessor.bufferView, "bufferViews", where + ".bufferView", source);
    const std::string view_name = item("bufferViews", static_cast<std::size_t>(accessor.bufferView));
    const tinygltf::Buffer& buffer = checked_index(model.buffers, view.buffer, "buffers", view_name + ".buffer", source);
    const std::uint64_t buffer_size = buffer.data.size();
    const std::uint64_t view_offset = view.byteOffset, view_length = view.byteLength;
    if (view_offset > buffer_size || view_length > buffer_size - view_offset)
        throw GltfError(source, view_name + ": bytes [" + std::to_string(view_offset) + ", " +
                                    std::to_string(view_offset + view_length) + ") lie outside " +
                                    item("buffers", static_cast<std::size_t>(view.buffer)) + ", which has " +
                                    std::to_string(buffer_size) + " bytes");
    const std::uint64_t component_size = static_cast<std::uint64_t>(tinygltf::GetComponentSizeInBytes(accessor.componentType));
    const std::uint64_t element_size = component_size * (type == TINYGLTF_TYPE_VEC3 ? 3 : 1);
    const std::uint64_t stride = view.byteStride == 0 ? element_size : view.byteStride;
    if (stride < element_size)
        throw GltfError(source, view_name + ": byteStride " + std::to_string(stride) + " is smaller than the " +
                                    std::to_string(element_size) + "-byte elements of " + where);
    const std::uint64_t offset = accessor.byteOffset;
    // count <= 2^26 and stride < 2^32 (tinygltf reads it as an int), so this cannot overflow.
    const std::uint64_t end = offset + (static_cast<std::uint64_t>(accessor.count) - 1) * stride + element_size;
    if (offset > view_length || end > view_length)
        throw GltfError(source, where + ": reads bytes [" + std::to_string(offset) + ", " + std::to_string(end) + ") of " +
                                    view_name + ", which has " + std::to_string(view_length) + " bytes");
    ElementRange range;
    range.first = buffer.data.data() + view_offset + offset;
    range.stride = static_cast<std::size_t>(stride);
    range.count = accessor.count;
    range.component_type = accessor.componentType;
    return range;
}

std::vector<glm::vec3> read_vec3s(const tinygltf::Model& model, int index, const std::string& field, const std::string& source) {
    const ElementRange r = checked_accessor(model, index, field, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, source);
    std::vector<glm::vec3> out(r.count);
    for (std::size_t i = 0; i < r.count; ++i) {
        std::memcpy(&out[i], r.first + i * r.stride, sizeof(glm::vec3));
        if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
            throw GltfError(source, item("accessors", static_cast<std::size_t>(index)) + " (" + field + "): element " +
                                        std::to_string(i) + " is not a finite number");
    }
    return out;
}

std::vector<std::uint32_t> read_indices(const tinygltf::Model& model, int index, const std::string& field,
                                        const std::string& source) {
    const ElementRange r = checked_accessor(model, index, field, TINYGLTF_TYPE_SCALAR,
                                            {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                            source);
    std::vector<std::uint32_t> out(r.count);
    for (std::size_t i = 0; i < r.count; ++i) {
        const unsigned char* p = r.first + i * r.stride;
        if (r.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
            out[i] = p[0];
        } else if (r.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            out[i] = v;
        } else {
            std::memcpy(&out[i], p, 4);
        }
    }
    return out;
}

glm::dmat4 local_transform(const tinygltf::Node& node, const std::string& field, const std::string& source) {
    const auto finite = [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    const auto check = [&](const std::vector<double>& v, std::size_t size, const char* name) {
        if (!v.empty() && (v.size() != size || !finite(v)))
            throw GltfError(source, field + "." + name + ": expected " + std::to_string(size) + " finite numbers");
    };
    check(node.matrix, 16, "matrix");
    check(node.translation, 3, "translation");
    check(node.rotation, 4, "rotation");
    check(node.scale, 3, "scale");
    if (!node.matrix.empty()) return glm::make_mat4(node.matrix.data());  // both column-major
    glm::dmat4 m(1.0);
    if (!node.translation.empty()) m = glm::translate(m, glm::make_vec3(node.translation.data()));
    if (!node.rotation.empty()) {
        glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // glTF: x, y, z, w
        const double len = glm::length(q);
        if (!(len > 0)) throw GltfError(source, field + ".rotation: a zero quaternion");
        m *= glm::mat4_cast(q / len);
    }
    if (!node.scale.empty()) m = glm::scale(m, glm::make_vec3(node.scale.data()));
    return m;
}

const char* mode_name(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS: return "POINTS";
        case TINYGLTF_MODE_LINE: return "LINES";
        case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
        default: return "an unknown mode";
    }
}

// One primitive's triangles, transformed by `transform`, appended to `out`.
void append_primitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const glm::dmat4& transform,
                      const std::string& field, const std::string& source, Mesh& out, std::vector<std::string>& warnings) {
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        warnings.push_back(source + ": " + field + ": mode " + std::to_string(mode) + " (" + mode_name(mode) +
                           ") skipped: only triangles are drawn");
        return;
    }
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) {
        warnings.push_back(source + ": " + field + ": no POSITION attribute, skipped");
        return;
    }
    Mesh part;
    part.positions = read_vec3s(model, position->second, field + ".attributes.POSITION", source);
    const std::size_t vertex_count = part.positions.size();
    if (const auto normal = primitive.attributes.find("NORMAL"); normal != primitive.attributes.end()) {
        part.normals = read_vec3s(model, normal->second, field + ".attributes.NORMAL", source);
        if (part.normals.size() != vertex_count)
            throw GltfError(source, field + ".attributes: NORMAL has " + std::to_string(part.normals.size()) +
                                        " elements, POSITION " + std::to_string(vertex_count));
    }
    std::vector<std::uint32_t> order;
    if (primitive.indices >= 0) {
        order = read_indices(model, primitive.indices, field + ".indices", source);
        for (std::size_t i = 0; i < order.size(); ++i)
            if (order[i] >= vertex_count)
                throw GltfError(source, field + ".indices: index " + std::to_string(i) + " is " + std::to_string(order[i]) +
                                            ", but there are " + std::to_string(vertex_count) + " vertices");
    } else {
        order.resize(vertex_count);
        for (std::size_t i = 0; i < vertex_count; ++i) order[i] = static_cast<std::uint32_t>(i);
    }
    // glTF 2.0 specification, "Primitive topologies": triangle i of a strip is
    // (i, i+1, i+2) with every other one reversed; of a fan, (i+1, i+2, 0).
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (order.size() % 3 != 0)
            warnings.push_back(source + ": " + field + ": " + std::to_string(order.size()) +
                               " indices is not a multiple of 3; the last " + std::to_string(order.size() % 3) + " ignored");
        part.indices.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(order.size() / 3 * 3));
    } else {
        for (std::size_t i = 0; i + 2 < order.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                if (i % 2 == 0) part.indices.insert(part.indices.end(), {order[i], order[i + 1], order[i + 2]});
                else part.indices.insert(part.indices.end(), {order[i + 1], order[i], order[i + 2]});
            } else {
                part.indices.insert(part.indices.end(), {order[i + 1], order[i + 2], order[0]});
            }
        }
    }
    if (out.indices.size() + part.indices.size() > kMaxGltfElements || out.positions.size() + vertex_count > kMaxGltfElements)
        throw GltfError(source, field + ": the meshes hold more than " + std::to_string(kMaxGltfElements) +
                                    " vertices or indices in all");

    for (std::size_t i = 0; i < part.positions.size(); ++i) {
        const glm::dvec3 world(transform * glm::dvec4(part.positions[i], 1.0));
        constexpr double kFloatMax = std::numeric_limits<float>::max();
        if (!(std::abs(world.x) <= kFloatMax && std::abs(world.y) <= kFloatMax && std::abs(world.z) <= kFloatMax))
            throw GltfError(source, field + ": the node transforms move vertex " + std::to_string(i) +
                                        " beyond the range of a float (check the scale, matrix and translation of its nodes)");
        part.positions[i] = glm::vec3(world);
    }
    const glm::dmat3 linear(transform);
    const double det = glm::determinant(linear);
    if (det < 0)  // a mirroring transform turns counter-clockwise triangles clockwise: turn them back
        for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) std::swap(part.indices[t + 1], part.indices[t + 2]);
    bool normals_ok = !part.normals.empty() && det != 0;
    if (normals_ok) {
        const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(linear));
        for (glm::vec3& n : part.normals) {
            const glm::dvec3 m = normal_matrix * glm::dvec3(n);
            const double len = glm::length(m);
            if (!(len > 0) || !std::isfinite(len)) {
                normals_ok = false;
                break;
            }
            n = glm::vec3(m / len);
        }
        if (!normals_ok) warnings.push_back(source + ": " + field + ": zero-length normals, recomputed from the faces");
    }
    if (!normals_ok) average_face_normals(part);

    const auto base = static_cast<std::uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), part.positions.begin(), part.positions.end());
    out.normals.insert(out.normals.end(), part.normals.begin(), part.normals.end());
    for (std::uint32_t i : part.indices) out.indices.push_back(base + i);
}

}  // namespace

Mesh parse_gltf_mesh(std::string_view bytes, const std::string& source, const fs::path& base_dir,
                     std::vector<std::string>* warnings_out) {
    const tinygltf::Model model = load_model(bytes, source, base_dir);
    std::vector<std::string> warnings;
    Mesh mesh;

    // Which nodes to start from: the default scene, else the first, else every root node.
    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int scene_index = model.defaultScene >= 0 ? model.defaultScene : 0;
        roots = checked_index(model.scenes, scene_index, "scenes", "scene", source).nodes;
    } else {
        std::vector<bool> is_child(model.nodes.size(), false);
        for (const tinygltf::Node& node : model.nodes)
            for (int child : node.children)
                if (child >= 0 && static_cast<std::size_t>(child) < model.nodes.size()) is_child[child] = true;
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            if (!is_child[i]) roots.push_back(static_cast<int>(i));
    }
    // Depth first, without recursion; a node met twice (a cycle, or a child of
    // two parents, both invalid glTF) is an error, not an endless loop.
    std::vector<bool> visited(model.nodes.size(), false);
    std::vector<std::pair<int, glm::dmat4>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::dmat4(1.0));
    while (!stack.empty()) {
        const auto [index, parent] = stack.back();
        stack.pop_back();
        const tinygltf::Node& node = checked_index(model.nodes, index, "nodes", "the node hierarchy", source);
        const std::string field = item("nodes", static_cast<std::size_t>(index));
        if (visited[static_cast<std::size_t>(index)])
            throw GltfError(source, field + ": reached twice in the node hierarchy (a cycle or a node with two parents)");
        visited[static_cast<std::size_t>(index)] = true;
        const glm::dmat4 transform = parent * local_transform(node, field, source);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(transform[c][r]))
                    throw GltfError(source, field + ": its transform, with its parents', is not finite (a scale or matrix too large)");
        if (node.mesh >= 0) {
            const tinygltf::Mesh& m = checked_index(model.meshes, node.mesh, "meshes", field + ".mesh", source);
            for (std::size_t p = 0; p < m.primitives.size(); ++p)
                append_primitive(model, m.primitives[p], transform,
                                 item("meshes", static_cast<std::size_t>(node.mesh)) + "." + item("primitives", p), source,
                                 mesh, warnings);
        }
        for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
            stack.emplace_back(*child, transform);
    }
    if (roots.empty() && model.nodes.empty())  // meshes but no nodes: show every mesh untransformed
        for (std::size_t m = 0; m < model.meshes.size(); ++m)
            for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p)
                append_primitive(model, model.meshes[m].primitives[p], glm::dmat4(1.0),
                                 item("meshes", m) + "." + item("primitives", p), source, mesh, warnings);

    if (mesh.indices.empty()) throw GltfError(source, "no triangles to draw (no mesh node with a triangle primitive)");
    // Into the unit sphere at the origin: centre of the bounding box, farthest vertex at distance 1.
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double radius = 0;
    for (const glm::vec3& p : mesh.positions) radius = std::max(radius, glm::length(glm::dvec3(p) - centre));
    if (!(radius > 0) || !std::isfinite(radius)) throw GltfError(source, "every vertex is at the same point");
    for (glm::vec3& p : mesh.positions) p = glm::vec3((glm::dvec3(p) - centre) / radius);
    if (warnings_out) warnings_out->insert(warnings_out->end(), warnings.begin(), warnings.end());
    return mesh;
}

Mesh load_gltf_mesh(const fs::path& path, std::vector<std::string>* warnings) {
    const std::string source = path.string();
    return parse_gltf_mesh(read_whole_file(path, source), source, folder_of(path), warnings);
}

// ---------------------------------------------------------------- import: materials

namespace {

std::optional<double> number_member(const Value& object, const char* key) {
    if (!object.IsObject() || !object.Has(key) || !object.Get(key).IsNumber()) return std::nullopt;
    return object.Get(key).GetNumberAsDouble();
}

// `count` numbers of an array member, or nothing when it is missing or malformed.
std::optional<std::vector<double>> numbers_member(const Value& object, const char* key, std::size_t count) {
    if (!object.IsObject() || !object.Has(key)) return std::nullopt;
    const Value& array = object.Get(key);
    if (!array.IsArray() || array.ArrayLen() != count) return std::nullopt;
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) {
        if (!array.Get(static_cast<int>(i)).IsNumber()) return std::nullopt;
        out.push_back(array.Get(static_cast<int>(i)).GetNumberAsDouble());
    }
    return out;
}

const Value* extension(const tinygltf::Material& material, const char* name) {
    const auto it = material.extensions.find(name);
    return it == material.extensions.end() ? nullptr : &it->second;
}

// The factors a material holds, with glTF's defaults where it says nothing.
PbrFactors read_factors(const tinygltf::Material& material, const std::string& field, std::vector<std::string>& warnings) {
    PbrFactors f;
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) f.base_color = glm::make_vec4(pbr.baseColorFactor.data());
    else warnings.push_back(field + ".pbrMetallicRoughness.baseColorFactor: not 4 numbers, using [1, 1, 1, 1]");
    f.metallic = pbr.metallicFactor;
    f.roughness = pbr.roughnessFactor;
    if (const Value* specular = extension(material, "KHR_materials_specular")) {
        if (auto s = number_member(*specular, "specularFactor")) f.specular = *s;
        if (auto c = numbers_member(*specular, "specularColorFactor", 3)) f.specular_color = glm::make_vec3(c->data());
    }
    if (const Value* ior = extension(material, "KHR_materials_ior"))
        if (auto i = number_member(*ior, "ior")) f.ior = *i;
    // The older specular-glossiness workflow: its diffuse and specular are kd and F0, roughness = 1 - glossiness.
    if (const Value* sg = extension(material, "KHR_materials_pbrSpecularGlossiness")) {
        f.metallic = 0.0;
        f.base_color = {1, 1, 1, 1};
        if (auto d = numbers_member(*sg, "diffuseFactor", 4)) f.base_color = glm::make_vec4(d->data());
        glm::dvec3 specular(1.0);
        if (auto s = numbers_member(*sg, "specularFactor", 3)) specular = glm::make_vec3(s->data());
        f.specular = 1.0;
        f.ior = 1.5;
        f.specular_color = specular / dielectric_f0(1.5);
        f.roughness = 1.0 - number_member(*sg, "glossinessFactor").value_or(1.0);
    }
    const std::pair<const char*, int> textures[] = {
        {"pbrMetallicRoughness.baseColorTexture", pbr.baseColorTexture.index},
        {"pbrMetallicRoughness.metallicRoughnessTexture", pbr.metallicRoughnessTexture.index},
        {"normalTexture", material.normalTexture.index},
        {"occlusionTexture", material.occlusionTexture.index},
        {"emissiveTexture", material.emissiveTexture.index}};
    for (const auto& [name, index] : textures)
        if (index >= 0) warnings.push_back(field + "." + name + ": textures have no Phong equivalent, ignored");
    if (material.emissiveFactor.size() == 3 &&
        std::any_of(material.emissiveFactor.begin(), material.emissiveFactor.end(), [](double e) { return e != 0; }))
        warnings.push_back(field + ".emissiveFactor: emission has no Phong equivalent, ignored");
    return f;
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); }

// Whether the file's factors are still those Shadelab wrote for `preset`
// (they are not when another tool edited the material after the export).
bool factors_match(const PbrFactors& file, const Preset& preset) {
    const Scene scene = preset.scene.value_or(Scene{});
    const PbrFactors wrote = phong_to_pbr(preset.material.value_or(Material{}), scene.render.specular_model, file.metallic).value;
    for (int i = 0; i < 3; ++i)
        if (!close(file.base_color[i], wrote.base_color[i]) || !close(file.specular_color[i] * file.specular,
                                                                       wrote.specular_color[i] * wrote.specular))
            return false;
    return close(file.roughness, wrote.roughness);
}

}  // namespace

std::vector<GltfMaterial> parse_gltf_materials(std::string_view bytes, const std::string& source, const fs::path& base_dir) {
    const tinygltf::Model model = load_model(bytes, source, base_dir);
    std::vector<GltfMaterial> materials;
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& m = model.materials[i];
        const std::string field = item("materials", i);
        GltfMaterial out;
        out.name = m.name;
        std::vector<std::string> factor_warnings;
        const PbrFactors factors = read_factors(m, field, factor_warnings);
        // A Shadelab material's extras are the whole preset, marked by the format key "shadelab".
        if (m.extras.IsObject() && m.extras.Has("shadelab")) {
            out.from_shadelab = true;
            try {
                std::vector<std::string> warnings;
                out.preset = parse_preset(m.extras_json_string, source + ": " + field + ".extras", &warnings);
                out.warnings = warnings;
                if (!factors_match(factors, *out.preset))
                    out.warnings.push_back(source + ": " + field +
                                           ": the glTF factors differ from the Shadelab preset in its extras (edited in "
                                           "another tool?); the preset in the extras is used");
            } catch (const PresetError& e) {
                out.preset.reset();
                out.error = e.what();
            }
        } else {
            Mapped<Material> mapped = pbr_to_phong(factors, Scene{}.render.specular_model);
            Preset preset;
            preset.name = m.name.empty() ? "glTF material " + std::to_string(i) : m.name;
            preset.description = "Imported from " + fs::path(source).filename().string() + " (" + field +
                                 ") by the inverse mapping of docs/gltf.md";
            preset.material = mapped.value;
            out.preset = preset;
            for (const std::string& w : factor_warnings) out.warnings.push_back(source + ": " + w);
            for (const std::string& w : mapped.warnings) out.warnings.push_back(source + ": " + field + ": " + w);
        }
        materials.push_back(std::move(out));
    }
    return materials;
}

std::vector<GltfMaterial> read_gltf_materials(const fs::path& path) {
    const std::string source = path.string();
    return parse_gltf_materials(read_whole_file(path, source), source, folder_of(path));
}

}  // namespace shadelab
