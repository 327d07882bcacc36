// glTF 2.0 export (docs/gltf.md): a preset's material mapped to
// metallic-roughness + KHR_materials_specular, the whole preset in its extras,
// on an optional preview mesh with the scene's lights and camera.
#include "core/formats/gltf_io.h"

#include "core/formats/atomic_file.h"
#include "core/formats/gltf_tinygltf.h"
#include "core/formats/material_mapping.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace shadelab {

namespace fs = std::filesystem;
using namespace gltf_detail;

namespace {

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
std::vector<int> add_lights_and_camera(tinygltf::Model& model, const Scene& scene, LightUnits units,
                                       std::vector<std::string>& warnings) {
    std::vector<int> nodes;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        const std::string field = "scene.lights[" + std::to_string(i) + "]";
        if (!light.enabled) {
            warnings.push_back(field + ": disabled, not exported as a glTF light (it stays in the material's extras)");
            continue;
        }
        // glTF lights have one colour in [0,1] and an intensity: Ld, split into its hue and
        // its peak, the peak in candela or lux giving the camera's target Phong's irradiance.
        const glm::dvec3 colour = light.diffuse * light.intensity;
        const double peak = std::max({colour.r, colour.g, colour.b});
        tinygltf::Light gltf_light;
        gltf_light.name = field;
        // A spot light without a cone (cutoff 180) is a point light to glTF.
        const bool cone = light.type == LightType::spot && light.spot_cutoff != kSpotCutoffOff;
        const bool positional = light.type != LightType::directional;
        gltf_light.type = cone ? "spot" : positional ? "point" : "directional";
        if (cone) {
            // glTF's cone: full intensity inside innerConeAngle, none outside outerConeAngle.
            // The outer angle is the cutoff; OpenGL's cos^e falloff becomes the inner angle at
            // which cos^e has fallen to 1/2 (no falloff, e = 0: just inside the cutoff).
            const double outer = light.spot_cutoff * M_PI / 180.0;
            const double half = light.spot_exponent > 0 ? std::acos(std::pow(0.5, 1.0 / light.spot_exponent)) : outer;
            gltf_light.spot.outerConeAngle = outer;
            gltf_light.spot.innerConeAngle = std::min(half, 0.99 * outer);
        }
        gltf_light.color = peak > 0 ? std::vector<double>{colour.r / peak, colour.g / peak, colour.b / peak}
                                    : std::vector<double>{1, 1, 1};
        const LightAtTarget at = light_at_target(light, scene);
        gltf_light.intensity = gltf_light_intensity(peak, light.type, at, units);
        Value::Object extras;
        extras["diffuse"] = number_array({light.diffuse.r, light.diffuse.g, light.diffuse.b});
        extras["specular"] = number_array({light.specular.r, light.specular.g, light.specular.b});
        extras["intensity"] = Value(light.intensity);
        extras["units"] = Value(std::string(light_units_name(units)));
        if (positional)
            extras["attenuation"] = Value(Value::Object{{"c1", Value(light.attenuation.c1)},
                                                        {"c2", Value(light.attenuation.c2)},
                                                        {"c3", Value(light.attenuation.c3)}});
        if (light.ambient != Color(0.0)) extras["ambient"] = number_array({light.ambient.r, light.ambient.g, light.ambient.b});
        if (light.type == LightType::spot) {
            extras["spot_direction"] = number_array({light.spot_direction.x, light.spot_direction.y, light.spot_direction.z});
            extras["spot_cutoff"] = Value(light.spot_cutoff);
            extras["spot_exponent"] = Value(light.spot_exponent);
        }
        gltf_light.extras = Value(std::move(extras));
        model.lights.push_back(gltf_light);

        tinygltf::Node node;
        node.name = field;
        if (positional) node.translation = {light.position.x, light.position.y, light.position.z};
        // glTF's directional and spot lights shine along the node's -z.
        if (!positional) set_rotation(node, look_rotation(light.direction, {0, 1, 0}));
        else if (cone) set_rotation(node, look_rotation(light.spot_direction, {0, 1, 0}));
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
    // Emission ke: emissiveFactor is in [0,1], so a brighter ke is split into its hue
    // and KHR_materials_emissive_strength's scale (docs/gltf.md).
    const Color& ke = material.emission;
    const double ke_peak = std::max({ke.r, ke.g, ke.b});
    if (ke_peak > 0) {
        const double scale = ke_peak > 1 ? ke_peak : 1;
        gltf_material.emissiveFactor = {ke.r / scale, ke.g / scale, ke.b / scale};
        if (scale > 1) {
            gltf_material.extensions["KHR_materials_emissive_strength"] =
                Value(Value::Object{{"emissiveStrength", Value(scale)}});
            model.extensionsUsed.push_back("KHR_materials_emissive_strength");
        }
    }

    std::vector<int> roots;
    if (options.mesh) roots.push_back(add_mesh(model, *options.mesh));
    if (options.lights) {
        const std::vector<int> more = add_lights_and_camera(model, scene, options.light_units, result.warnings);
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

}  // namespace shadelab
