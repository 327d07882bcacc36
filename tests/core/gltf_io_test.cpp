// glTF export and import: structure of what is written (read back with
// nlohmann/json, independently of tinygltf), round trips of every shipped
// preset, another tool's conventions, glTF meshes, and a table of broken files.
#include "core/formats/gltf_io.h"

#include "core/formats/atomic_file.h"
#include "core/formats/material_mapping.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace shadelab {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

std::uint32_t u32(const std::string& bytes, std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

// The JSON of a .gltf, or of a .glb's JSON chunk (the container read by hand).
Json json_of(const std::string& bytes, bool binary) {
    if (!binary) return Json::parse(bytes);
    EXPECT_EQ(bytes.substr(0, 4), "glTF");
    EXPECT_EQ(u32(bytes, 4), 2u);
    EXPECT_EQ(u32(bytes, 8), bytes.size());
    EXPECT_EQ(u32(bytes, 16), 0x4E4F534Au);  // JSON
    const std::uint32_t json_length = u32(bytes, 12);
    EXPECT_EQ(json_length % 4, 0u);
    const std::size_t bin = 20 + json_length;
    EXPECT_EQ(u32(bytes, bin + 4), 0x004E4942u);  // BIN
    EXPECT_EQ(bin + 8 + u32(bytes, bin), bytes.size());
    return Json::parse(bytes.substr(20, json_length));
}

std::vector<fs::path> shipped_presets() {
    std::vector<fs::path> presets;
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(SHADELAB_SOURCE_DIR) / "presets"))
        if (entry.is_regular_file() && entry.path().extension() == ".json") presets.push_back(entry.path());
    std::sort(presets.begin(), presets.end());
    return presets;
}

TEST(GltfExport, StructureReadBackIndependently) {
    Preset preset;
    preset.name = "Gold";
    preset.material = Material{};
    for (bool binary : {false, true}) {
        GltfExportOptions options;
        options.binary = binary;
        options.mesh = make_uv_sphere(8, 16);
        options.lights = true;
        const GltfExport out = export_gltf(preset, options);
        EXPECT_TRUE(out.warnings.empty());
        const Json j = json_of(out.bytes, binary);
        EXPECT_EQ(j["asset"]["version"], "2.0");
        EXPECT_EQ(j["asset"]["generator"], std::string("Shadelab ") + SHADELAB_VERSION);
        const auto& used = j["extensionsUsed"];
        EXPECT_NE(std::find(used.begin(), used.end(), "KHR_materials_specular"), used.end());
        EXPECT_NE(std::find(used.begin(), used.end(), "KHR_lights_punctual"), used.end());
        EXPECT_FALSE(j.contains("extensionsRequired"));  // a viewer without them still shows the material

        ASSERT_EQ(j["materials"].size(), 1u);
        const Json& m = j["materials"][0];
        EXPECT_EQ(m["name"], "Gold");
        const Json& pbr = m["pbrMetallicRoughness"];
        for (int i = 0; i < 4; ++i) {
            EXPECT_GE(pbr["baseColorFactor"][i].get<double>(), 0.0);
            EXPECT_LE(pbr["baseColorFactor"][i].get<double>(), 1.0);
        }
        EXPECT_EQ(pbr["baseColorFactor"][1].get<double>(), 0.60648);
        EXPECT_EQ(pbr["metallicFactor"].get<double>(), 0.0);
        EXPECT_GT(pbr["roughnessFactor"].get<double>(), 0.0);
        EXPECT_LT(pbr["roughnessFactor"].get<double>(), 1.0);
        const Json& specular = m["extensions"]["KHR_materials_specular"];
        EXPECT_GE(specular["specularFactor"].get<double>(), 0.0);
        EXPECT_LE(specular["specularFactor"].get<double>(), 1.0);
        for (int i = 0; i < 3; ++i) EXPECT_GE(specular["specularColorFactor"][i].get<double>(), 0.0);
        // F0 = 0.04 specularColorFactor specularFactor = ks times the lobe scale 8 / (4 * 51.2 + 2).
        EXPECT_NEAR(0.04 * specular["specularColorFactor"][0].get<double>() * specular["specularFactor"].get<double>(),
                    0.628281 * 8 / 206.8, 1e-12);
        // The exact Phong parameters, in the preset format.
        const Json& extras = m["extras"];
        EXPECT_EQ(extras["shadelab"], 1);
        EXPECT_EQ(extras["material"]["ka"][0].get<double>(), 0.24725);
        EXPECT_EQ(extras["material"]["ks"][2].get<double>(), 0.366065);
        EXPECT_EQ(extras["material"]["shininess"].get<double>(), 51.2);

        // The mesh: positions with min/max, normals, 16-bit indices, all in bounds.
        const Json& primitive = j["meshes"][0]["primitives"][0];
        const Json& position = j["accessors"][primitive["attributes"]["POSITION"].get<int>()];
        EXPECT_EQ(position["componentType"], 5126);
        EXPECT_EQ(position["count"], 9 * 17);
        EXPECT_EQ(position["min"], Json::array({-1.0, -1.0, -1.0}));
        EXPECT_EQ(position["max"], Json::array({1.0, 1.0, 1.0}));
        EXPECT_TRUE(primitive["attributes"].contains("NORMAL"));
        const Json& indices = j["accessors"][primitive["indices"].get<int>()];
        EXPECT_EQ(indices["componentType"], 5123);
        EXPECT_EQ(indices["count"], 3 * 2 * 16 * 7);
        EXPECT_EQ(primitive["material"], 0);

        // Lights and camera.
        const Json& lights = j["extensions"]["KHR_lights_punctual"]["lights"];
        ASSERT_EQ(lights.size(), 2u);
        EXPECT_EQ(lights[0]["type"], "point");
        EXPECT_EQ(lights[0]["extras"]["attenuation"]["c1"].get<double>(), 1.0);
        EXPECT_EQ(lights[1]["type"], "directional");
        // Candela and lux (docs/gltf.md): the default point light, strength 1, c1 = 1, at
        // sqrt(3^2 + 3^2 + 4^2) from the target: 683 pi 34; the directional light, 0.3: 683 pi 0.3.
        EXPECT_NEAR(lights[0]["intensity"].get<double>(), 72954.0646, 1e-3);
        EXPECT_EQ(lights[0]["extras"]["units"], "spec");
        EXPECT_NEAR(lights[1]["intensity"].get<double>(), 643.7123348, 1e-6);
        ASSERT_EQ(j["cameras"].size(), 1u);
        EXPECT_NEAR(j["cameras"][0]["perspective"]["yfov"].get<double>(), 35.0 * M_PI / 180.0, 1e-15);
    }
}

// v rotated by the unit quaternion (x, y, z, w): v + 2w (q x v) + 2 q x (q x v).
glm::dvec3 rotated(const Json& q, const glm::dvec3& v) {
    const glm::dvec3 u(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
    const double w = q[3].get<double>();
    const glm::dvec3 t = 2.0 * glm::cross(u, v);
    return v + w * t + glm::cross(u, t);
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << i;
}

TEST(GltfExport, DirectionalLightAndCameraLookDownTheirMinusZ) {
    Preset preset;
    preset.scene = Scene{};
    preset.scene->lights = {Light{}, Light{}};
    preset.scene->lights[0].type = LightType::directional;
    preset.scene->lights[0].direction = {0, -2, 0};  // straight down: parallel to +y, the up it prefers
    preset.scene->lights[1].type = LightType::directional;
    preset.scene->lights[1].direction = {1, -1, -1};
    preset.scene->camera.eye = {4, 0, 0};  // looking along -x, y up
    GltfExportOptions options;
    options.lights = true;
    const Json j = json_of(export_gltf(preset, options).bytes, false);
    ASSERT_EQ(j["nodes"].size(), 3u);
    expect_near(rotated(j["nodes"][0]["rotation"], {0, 0, -1}), {0, -1, 0});
    expect_near(rotated(j["nodes"][1]["rotation"], {0, 0, -1}), glm::normalize(glm::dvec3(1, -1, -1)));
    const Json& camera = j["nodes"][2];
    expect_near(rotated(camera["rotation"], {0, 0, -1}), {-1, 0, 0});
    expect_near(rotated(camera["rotation"], {0, 1, 0}), {0, 1, 0});
    EXPECT_EQ(camera["translation"], Json::array({4.0, 0.0, 0.0}));
}

TEST(GltfRoundTrip, EveryShippedPresetComesBackIdentical) {
    const std::vector<fs::path> presets = shipped_presets();
    ASSERT_FALSE(presets.empty());
    for (const fs::path& path : presets) {
        const Preset preset = load_preset(path);
        for (bool binary : {false, true})
            for (bool mesh : {false, true}) {
                GltfExportOptions options;
                options.binary = binary;
                options.lights = mesh;
                if (mesh) options.mesh = make_uv_sphere(4, 8);
                const std::vector<GltfMaterial> back = parse_gltf_materials(export_gltf(preset, options).bytes, "x");
                ASSERT_EQ(back.size(), 1u) << path;
                ASSERT_TRUE(back[0].from_shadelab) << path;
                ASSERT_TRUE(back[0].preset) << back[0].error;
                EXPECT_TRUE(back[0].warnings.empty()) << back[0].warnings[0];
                EXPECT_EQ(format_preset(*back[0].preset), format_preset(preset)) << path << (binary ? " .glb" : " .gltf");
            }
    }
}

TEST(GltfRoundTrip, NumbersTinygltfWouldBendComeBackExact) {
    Preset preset;
    preset.name = "shadelab-preset";  // the token export splices the extras in by
    preset.description = "quotes \" and \\ and \n newlines";
    preset.material = Material{};
    preset.material->shininess = 1.0 / 3.0;
    preset.scene = Scene{};
    preset.scene->lights[0].position = {1e10, -0.0, 5e-324};  // beyond int, negative zero, denormal
    preset.scene->lights[0].attenuation.c3 = 3e9;
    for (bool binary : {false, true}) {
        GltfExportOptions options;
        options.binary = binary;
        const std::vector<GltfMaterial> back = parse_gltf_materials(export_gltf(preset, options).bytes, "x");
        ASSERT_TRUE(back.at(0).preset) << back[0].error;
        EXPECT_EQ(format_preset(*back[0].preset), format_preset(preset));
        EXPECT_EQ(back[0].preset->scene->lights[0].position.x, 1e10);
        EXPECT_TRUE(std::signbit(back[0].preset->scene->lights[0].position.y));
    }
}

TEST(GltfRoundTrip, WithoutExtrasTheInverseMappingComesClose) {
    Preset preset;
    preset.material = Material{};
    std::string text = export_gltf(preset, {}).bytes;
    Json j = Json::parse(text);
    j["materials"][0].erase("extras");
    const std::vector<GltfMaterial> back = parse_gltf_materials(j.dump(), "x");
    ASSERT_TRUE(back.at(0).preset);
    EXPECT_FALSE(back[0].from_shadelab);
    const Material& m = *back[0].preset->material;
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(m.kd[i], preset.material->kd[i]);
        EXPECT_NEAR(m.ks[i], preset.material->ks[i], 1e-12);
        EXPECT_EQ(m.ka[i], m.kd[i]);  // ka has no glTF equivalent: ka = kd
    }
    EXPECT_NEAR(m.shininess, 51.2, 1e-9);
}

// A data: URI holding `bytes`, base64 (RFC 4648).
std::string data_uri(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out = "data:application/octet-stream;base64,";
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t v = 0;
        for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0);
        for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

template <class T>
std::string raw(std::initializer_list<T> values) {
    std::string out(values.size() * sizeof(T), '\0');
    std::memcpy(out.data(), std::data(values), out.size());
    return out;
}

TEST(GltfImport, AnotherToolsMaterialsByTheInverseMapping) {
    // As obj2gltf, Blender or three.js write them: no extras.
    const std::string text = R"({
      "asset": {"version": "2.0", "generator": "another tool"},
      "extensionsUsed": ["KHR_materials_specular", "KHR_materials_ior"],
      "materials": [
        {"name": "red plastic", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.1, 0.1, 1], "metallicFactor": 0, "roughnessFactor": 0.5}},
        {"name": "brushed gold", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.78, 0.34, 1], "roughnessFactor": 0.25}},
        {"name": "coated", "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 1], "metallicFactor": 0},
         "extensions": {"KHR_materials_specular": {"specularFactor": 0.5, "specularColorFactor": [1, 0.5, 0.25]},
                        "KHR_materials_ior": {"ior": 2.0}}},
        {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}, "emissiveFactor": [1, 0, 0]}
      ]})";
    const std::vector<GltfMaterial> m = parse_gltf_materials(text, "other.gltf");
    ASSERT_EQ(m.size(), 4u);
    for (const GltfMaterial& g : m) EXPECT_FALSE(g.from_shadelab);

    const Material& red = *m[0].preset->material;
    EXPECT_EQ(m[0].preset->name, "red plastic");
    EXPECT_EQ(red.kd, glm::dvec3(0.8, 0.1, 0.1));
    EXPECT_EQ(red.ka, red.kd);
    EXPECT_NEAR(red.ks.g, 0.16, 1e-15);  // F0 0.04 over the lobe scale 8 / (4 * 7.5 + 2)
    EXPECT_DOUBLE_EQ(red.shininess, 7.5);  // (2 / 0.0625 - 2) / 4

    const Material& gold = *m[1].preset->material;  // metallicFactor defaults to 1
    EXPECT_EQ(gold.kd, glm::dvec3(0.0));
    EXPECT_EQ(gold.ks, glm::dvec3(1, 1, 1));  // F0 over the lobe scale 8 / 512 is above 1: clamped
    EXPECT_DOUBLE_EQ(gold.shininess, 127.5);

    // ior 2: F0 = (1/3)^2 = 1/9; F0_d = min(F0 color, 1) * 0.5; roughness defaults to 1: n raised to
    // the minimum 0.001, whose lobe scale is 8 / (0.004 + 2); ks = F0_d over it.
    const Material& coated = *m[2].preset->material;
    EXPECT_NEAR(coated.ks.r, 0.5 / 9.0 * 2.004 / 8, 1e-15);
    EXPECT_NEAR(coated.ks.g, 0.25 / 9.0 * 2.004 / 8, 1e-15);
    EXPECT_NEAR(coated.ks.b, 0.125 / 9.0 * 2.004 / 8, 1e-15);
    EXPECT_EQ(coated.shininess, kMinImportedShininess);

    EXPECT_EQ(m[3].preset->name, "glTF material 3");
    std::string all;
    for (const std::string& w : m[3].warnings) all += w + "\n";
    EXPECT_NE(all.find("materials[3].pbrMetallicRoughness.baseColorTexture: textures have no Phong equivalent"), std::string::npos) << all;
    // emissiveFactor is the emission ke (docs/gltf.md), no longer a warning.
    EXPECT_EQ(all.find("emissiveFactor"), std::string::npos) << all;
    EXPECT_EQ(m[3].preset->material->emission, Color(1, 0, 0));
}

TEST(GltfImport, AMalformedShadelabPresetInExtrasNamesItsField) {
    const std::string text = R"({"asset": {"version": "2.0"}, "materials": [
        {"extras": {"shadelab": 1, "material": {"kd": [0.5, "x", 0.5]}}}]})";
    const std::vector<GltfMaterial> m = parse_gltf_materials(text, "bad.gltf");
    ASSERT_EQ(m.size(), 1u);
    EXPECT_FALSE(m[0].preset);
    EXPECT_EQ(m[0].error, R"(bad.gltf: materials[0].extras: material.kd[1]: expected a number in [0,1], got "x")");
}

TEST(GltfImport, FactorsEditedAfterExportAreNoticed) {
    Preset preset;
    preset.material = Material{};
    Json j = Json::parse(export_gltf(preset, {}).bytes);
    j["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][0] = 0.1;
    const std::vector<GltfMaterial> m = parse_gltf_materials(j.dump(), "edited.gltf");
    ASSERT_TRUE(m.at(0).preset);
    EXPECT_EQ(format_preset(*m[0].preset), format_preset(preset));
    ASSERT_EQ(m[0].warnings.size(), 1u);
    EXPECT_NE(m[0].warnings[0].find("differ from the Shadelab preset"), std::string::npos);
}

// Two triangles' worth of vertices and the document that draws them, for the mesh tests.
const std::string kTriangle = raw<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});

TEST(GltfMesh, NodesTransformsIndexTypesAndModes) {
    // Buffer: 3 positions (36 bytes), then uint8 indices {0, 1, 2} (padded to 4), then 3 normals.
    const std::string buffer = kTriangle + raw<std::uint8_t>({0, 1, 2, 0}) + raw<float>({0, 0, 1, 0, 0, 1, 0, 0, 1});
    const std::string text = R"({
      "asset": {"version": "2.0"}, "scene": 0,
      "scenes": [{"nodes": [0]}],
      "nodes": [{"children": [1, 2], "translation": [10, 0, 0]},
                {"mesh": 0, "scale": [2, 2, 2]},
                {"mesh": 1, "rotation": [0, 0, 1, 0]}],
      "buffers": [{"byteLength": 76, "uri": ")" + data_uri(buffer) + R"("}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 3},
                      {"buffer": 0, "byteOffset": 40, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
                    {"bufferView": 1, "componentType": 5121, "count": 3, "type": "SCALAR"},
                    {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1},
                                 {"attributes": {"POSITION": 0}, "mode": 1}]},
                 {"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 2}}]}]})";
    std::vector<std::string> warnings;
    const Mesh mesh = parse_gltf_mesh(text, "m.gltf", {}, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "m.gltf: meshes[0].primitives[1]: mode 1 (LINES) skipped: only triangles are drawn");
    ASSERT_EQ(mesh.triangle_count(), 2u);
    ASSERT_EQ(mesh.positions.size(), 6u);
    // World space before fitting: mesh 0 at 10 + 2 p -> (10,0,0) (12,0,0) (10,2,0); mesh 1 turned
    // 180 degrees about z -> (10,0,0) (9,0,0) (10,-1,0). Box [9,12] x [-1,2]: centre (10.5, 0.5, 0);
    // the farthest vertex, (12,0,0) or (10,2,0) or (9,0,0)... at sqrt(1.5^2 + 0.5^2) = sqrt(2.5).
    const float r = std::sqrt(2.5f);
    const glm::vec3 expected[6] = {{-0.5f / r, -0.5f / r, 0}, {1.5f / r, -0.5f / r, 0}, {-0.5f / r, 1.5f / r, 0},
                                   {-0.5f / r, -0.5f / r, 0}, {-1.5f / r, -0.5f / r, 0}, {-0.5f / r, -1.5f / r, 0}};
    for (int i = 0; i < 6; ++i)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(mesh.positions[i][c], expected[i][c], 1e-6) << i << " " << c;
    // Mesh 0 has no normals: averaged from its face, +z. Mesh 1's file normals (+z) turned about z stay +z.
    for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6);
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(GltfMesh, MirroringTransformKeepsTrianglesCounterClockwiseAndStripsFansAndShortInts) {
    const std::string buffer = raw<float>({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}) + raw<std::uint16_t>({0, 1, 2, 3});
    const std::string text = R"({
      "asset": {"version": "2.0"},
      "nodes": [{"mesh": 0, "scale": [-1, 1, 1]}],
      "buffers": [{"byteLength": 56, "uri": ")" + data_uri(buffer) + R"("}],
      "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 8}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                    {"bufferView": 1, "componentType": 5123, "count": 4, "type": "SCALAR"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 5}]}]})";
    const Mesh mesh = parse_gltf_mesh(text, "strip.gltf");
    // Strip 0 1 2 3: triangles (0,1,2) and (2,1,3); the mirror swaps the last two of each.
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 2, 1, 2, 3, 1}));
    // The normal of the mirrored surface (inverse transpose of diag(-1, 1, 1)) is still +z,
    // and so is that of the re-wound triangles averaged from the faces.
    for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6);
}

TEST(GltfMesh, AnExportedPreviewMeshLoadsBackAsTheSameSurface) {
    GltfExportOptions options;
    options.binary = true;
    options.mesh = make_torus(12, 24);
    const Mesh back = parse_gltf_mesh(export_gltf(Preset{}, options).bytes, "torus.glb");
    ASSERT_EQ(back.indices, options.mesh->indices);
    // The torus (ring 0.7 + tube 0.3) already fits the unit sphere, but its box is centred: only the scale differs.
    for (std::size_t i = 0; i < back.positions.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(back.positions[i][c], options.mesh->positions[i][c], 1e-5);
            EXPECT_NEAR(back.normals[i][c], options.mesh->normals[i][c], 1e-5);
        }
}

struct Broken {
    const char* name;
    std::string bytes;
    std::string error;  // the whole message, or (ending in "...") its beginning
};

std::string document(const std::string& accessors, const std::string& views, const std::string& buffer,
                     const std::string& extra = "") {
    return R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 0}], )" + extra + R"("buffers": [)" + buffer +
           R"(], "bufferViews": [)" + views + R"(], "accessors": [)" + accessors +
           R"(], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}]})";
}

// `text` (a document()) with other nodes; node 0 is the only root.
std::string with_nodes(std::string text, const std::string& nodes) {
    const std::string plain = R"("nodes": [{"mesh": 0}])";
    text.replace(text.find(plain), plain.size(), R"("scenes": [{"nodes": [0]}], "nodes": [)" + nodes + "]");
    return text;
}

const std::string kBuffer = R"({"byteLength": 44, "uri": ")" + data_uri(kTriangle + raw<std::uint16_t>({0, 1, 2, 0})) + R"("})";
const std::string kViews = R"({"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6})";
const std::string kPositions = R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})";
const std::string kIndices = R"({"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})";

std::string exported_glb() {
    GltfExportOptions options;
    options.binary = true;
    options.mesh = make_cube();
    return export_gltf(Preset{}, options).bytes;
}

std::vector<Broken> broken_files() {
    const std::string glb = exported_glb();
    std::string huge_json_chunk = glb;
    huge_json_chunk[12] = huge_json_chunk[13] = huge_json_chunk[14] = '\xff';
    huge_json_chunk[15] = '\xff';
    std::string version_3 = glb;
    version_3[4] = 3;
    std::string deep = R"({"asset": {"version": "2.0"}, "extras": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
    return {
        {"valid (control)", document(kPositions + "," + kIndices, kViews, kBuffer), ""},
        {"missing buffer file", document(kPositions + "," + kIndices, kViews, R"({"byteLength": 44, "uri": "no-such.bin"})"),
         "broken.gltf: ..."},
        {"accessor beyond its buffer view",
         document(R"({"bufferView": 0, "componentType": 5126, "count": 100, "type": "VEC3"},)" + kIndices, kViews, kBuffer),
         "broken.gltf: accessors[0]: reads bytes [0, 1200) of bufferViews[0], which has 36 bytes"},
        {"buffer view beyond its buffer",
         document(kPositions + "," + kIndices, R"({"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 600})", kBuffer),
         "broken.gltf: bufferViews[1]: bytes [36, 636) lie outside buffers[0], which has 44 bytes"},
        {"positions of the wrong component type",
         document(R"({"bufferView": 0, "componentType": 5123, "count": 3, "type": "VEC3"},)" + kIndices, kViews, kBuffer),
         "broken.gltf: accessors[0] (meshes[0].primitives[0].attributes.POSITION): componentType UNSIGNED_SHORT (5123), "
         "expected FLOAT (5126)"},
        {"float indices",
         document(kPositions + R"(, {"bufferView": 1, "componentType": 5126, "count": 1, "type": "SCALAR"})", kViews, kBuffer),
         "broken.gltf: accessors[1] (meshes[0].primitives[0].indices): componentType FLOAT (5126), expected UNSIGNED_BYTE "
         "(5121) or UNSIGNED_SHORT (5123) or UNSIGNED_INT (5125)"},
        {"positions of the wrong type",
         document(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC2"},)" + kIndices, kViews, kBuffer),
         "broken.gltf: accessors[0] (meshes[0].primitives[0].attributes.POSITION): expected type VEC3, got type code 2"},
        {"index beyond the vertices",
         document(kPositions + "," + kIndices, kViews,
                  R"({"byteLength": 44, "uri": ")" + data_uri(kTriangle + raw<std::uint16_t>({0, 1, 7, 0})) + R"("})"),
         "broken.gltf: meshes[0].primitives[0].indices: index 2 is 7, but there are 3 vertices"},
        {"accessor that does not exist", document(kPositions, kViews, kBuffer),
         "broken.gltf: primitive indices accessor out of bounds"},  // tinygltf's own check
        {"absurd count",
         document(R"({"bufferView": 0, "componentType": 5126, "count": 4000000000, "type": "VEC3"},)" + kIndices, kViews, kBuffer),
         "broken.gltf: accessors[0]: count 4000000000 is more than the 67108864 this reads"},
        {"stride smaller than an element",
         document(kPositions + "," + kIndices, R"({"buffer": 0, "byteLength": 36, "byteStride": 4}, {"buffer": 0, "byteOffset": 36, "byteLength": 6})", kBuffer),
         "broken.gltf: bufferViews[0]: byteStride 4 is smaller than the 12-byte elements of accessors[0]"},
        {"sparse accessor",
         document(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "sparse": {"count": 1,
                  "indices": {"bufferView": 1, "componentType": 5123}, "values": {"bufferView": 0}}},)" + kIndices, kViews, kBuffer),
         "broken.gltf: accessors[0]: sparse accessors are not supported"},
        {"node cycle",
         R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"children": [1]}, {"children": [0]}]})",
         "broken.gltf: nodes[0]: reached twice in the node hierarchy (a cycle or a node with two parents)"},
        {"mesh that does not exist", R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 3}]})",
         "broken.gltf: nodes[0].mesh: refers to meshes[3], but there are 0"},
        {"no triangles",
         R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 0}]}]})",
         "broken.gltf: no triangles to draw (no mesh node with a triangle primitive)"},
        {"non-finite node transform",
         R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 0, "scale": [1, 2]}], "meshes": []})",
         "broken.gltf: nodes[0].scale: expected 3 finite numbers"},
        // Found while fuzzing (fuzz_gltf): transforms that overflow used to end in the
        // misleading "every vertex is at the same point".
        {"transform overflowing to infinity",
         with_nodes(document(kPositions + "," + kIndices, kViews, kBuffer),
                    R"({"children": [1], "scale": [1e200, 1e200, 1e200]}, {"mesh": 0, "scale": [1e200, 1e200, 1e200]})"),
         "broken.gltf: nodes[1]: its transform, with its parents', is not finite (a scale or matrix too large)"},
        {"vertex beyond the range of a float",
         with_nodes(document(kPositions + "," + kIndices, kViews, kBuffer), R"({"mesh": 0, "scale": [1e300, 1, 1]})"),
         "broken.gltf: meshes[0].primitives[0]: the node transforms move vertex 1 beyond the range of a float (check the "
         "scale, matrix and translation of its nodes)"},
        {"not JSON", "this is not a glTF file", "broken.gltf: ..."},
        {"nested absurdly deep", deep, "broken.gltf: the JSON is nested deeper than 128 levels"},
        {"truncated .glb", glb.substr(0, glb.size() / 2),
         "broken.gltf: truncated .glb: the header says " + std::to_string(glb.size()) + " bytes, the file has " +
             std::to_string(glb.size() / 2)},
        {"header only .glb", glb.substr(0, 8), "broken.gltf: truncated .glb: 8 bytes, less than the 12-byte header"},
        {"JSON chunk longer than the file", huge_json_chunk,
         "broken.gltf: truncated .glb: the JSON chunk claims 4294967295 bytes, " + std::to_string(glb.size() - 20) + " remain"},
        {"GLB version 3", version_3, "broken.gltf: GLB container version 3, only version 2 is read"},
    };
}

TEST(GltfMesh, BrokenFilesGetTheirErrorAndNeverCrash) {
    for (const Broken& b : broken_files()) {
        SCOPED_TRACE(b.name);
        if (b.error.empty()) {
            EXPECT_EQ(parse_gltf_mesh(b.bytes, "broken.gltf").triangle_count(), 1u);
            continue;
        }
        try {
            parse_gltf_mesh(b.bytes, "broken.gltf");
            ADD_FAILURE() << "no error";
        } catch (const GltfError& e) {
            const std::string what = e.what();
            if (b.error.size() > 3 && b.error.substr(b.error.size() - 3) == "...") {
                EXPECT_EQ(what.substr(0, b.error.size() - 3), b.error.substr(0, b.error.size() - 3)) << what;
                EXPECT_GT(what.size(), b.error.size()) << "the error says nothing more: " << what;
            } else {
                EXPECT_EQ(what, b.error);
            }
        }
    }
}

TEST(GltfMesh, EveryTruncationOfAGlbIsRefused) {
    const std::string glb = exported_glb();
    for (std::size_t size = 0; size < glb.size(); size += 7) {
        EXPECT_THROW(parse_gltf_mesh(glb.substr(0, size), "cut.glb"), GltfError) << size;
        EXPECT_THROW(parse_gltf_materials(glb.substr(0, size), "cut.glb"), GltfError) << size;
    }
}

TEST(GltfMesh, MissingFileNamesIt) {
    try {
        load_gltf_mesh("/no/such/chair.glb");
        ADD_FAILURE();
    } catch (const GltfError& e) {
        EXPECT_STREQ(e.what(), "/no/such/chair.glb: cannot open the file (missing or unreadable)");
    }
}

TEST(GltfExport, WriteIsAtomicAndFailsCleanly) {
    const fs::path dir = fs::temp_directory_path() / ("shadelab-gltf-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path out = dir / "m.glb";
    GltfExportOptions options;
    options.binary = true;
    write_gltf(out, Preset{}, options);
    EXPECT_EQ(fs::directory_iterator(dir)->path(), out);  // no temporary left beside it
    EXPECT_THROW(write_gltf(dir / "missing-folder" / "m.glb", Preset{}, options), AtomicFileError);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

TEST(GltfMeshPreset, AFileMeshNeedsItsPathAndKeepsIt) {
    const Preset p = parse_preset(R"({"shadelab": 1, "scene": {"mesh": {"shape": "file", "path": "meshes/chair.glb"}}})", "p.json");
    EXPECT_EQ(p.scene->mesh.shape, MeshShape::file);
    EXPECT_EQ(p.scene->mesh.path, "meshes/chair.glb");
    EXPECT_EQ(format_preset(parse_preset(format_preset(p), "q.json")), format_preset(p));
    try {
        parse_preset(R"({"shadelab": 1, "scene": {"mesh": {"shape": "file"}}})", "p.json");
        ADD_FAILURE();
    } catch (const PresetError& e) {
        EXPECT_STREQ(e.what(), R"(p.json: scene.mesh.path: required when the shape is "file" (a .gltf or .glb file))");
    }
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// OpenGL's terms in glTF (docs/gltf.md): a spot light's cone, and an emission above 1.
TEST(GltfExport, SpotLightConeAndEmissiveStrength) {
    Preset preset;
    preset.material = Material{};
    preset.material->emission = {0.5, 2.0, 1.0};
    preset.scene = Scene{};
    Light spot;
    spot.type = LightType::spot;
    spot.spot_direction = {0, -1, 0};
    spot.spot_cutoff = 60;
    spot.spot_exponent = 4;
    preset.scene->lights = {spot};
    GltfExportOptions options;
    options.lights = true;
    const Json j = json_of(export_gltf(preset, options).bytes, false);
    const Json& m = j["materials"][0];
    EXPECT_EQ(m["emissiveFactor"], Json::array({0.25, 1.0, 0.5}));
    EXPECT_EQ(m["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"], 2.0);
    const Json& light = j["extensions"]["KHR_lights_punctual"]["lights"][0];
    EXPECT_EQ(light["type"], "spot");
    EXPECT_NEAR(light["spot"]["outerConeAngle"].get<double>(), M_PI / 3, 1e-12);
    // cos^4 falls to 1/2 at acos(0.5^(1/4)) = 32.765 degrees.
    EXPECT_NEAR(light["spot"]["innerConeAngle"].get<double>(), 32.7654 * M_PI / 180, 1e-5);
    EXPECT_EQ(light["extras"]["spot_cutoff"], 60.0);
    expect_near(rotated(j["nodes"][0]["rotation"], {0, 0, -1}), {0, -1, 0});
    // And back exactly, through the extras.
    const std::vector<GltfMaterial> back = parse_gltf_materials(export_gltf(preset, options).bytes, "spot.gltf", {});
    ASSERT_EQ(back.size(), 1u);
    ASSERT_TRUE(back[0].preset && back[0].preset->scene);
    EXPECT_EQ(back[0].preset->scene->lights[0], spot);
    EXPECT_EQ(back[0].preset->material->emission, preset.material->emission);
}

}  // namespace
}  // namespace shadelab
