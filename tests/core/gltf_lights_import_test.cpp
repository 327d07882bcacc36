// glTF import of another tool's KHR_lights_punctual lights and camera (docs/gltf.md,
// "The file's lights and camera"): a hand-written file whose lights sit on transformed nodes, checked against
// positions, directions and strengths worked out by hand; and Shadelab's export with its
// preset stripped, whose light strengths come back by the exact inverse of the light units.
#include "core/formats/gltf_io.h"
#include "core/formats/light_units.h"
#include "core/formats/preset_import.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace shadelab {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

void expect_near(const glm::dvec3& a, const glm::dvec3& b) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << i;
}

// A point light under a translated, scaled parent; a spot light under the same parent,
// rotated -90 degrees about x (its -z turns to -y); a directional light whose matrix turns
// -z to -x and scales by 3; a camera at (2, 0, 10) looking down -z.
const char* kHandWritten = R"({
  "asset": {"version": "2.0"},
  "extensionsUsed": ["KHR_lights_punctual"],
  "extensions": {"KHR_lights_punctual": {"lights": [
    {"type": "point", "intensity": 1000, "color": [1, 0.9, 0.8]},
    {"type": "spot", "intensity": 500, "color": [1, 0.5, 0.25],
     "spot": {"innerConeAngle": 0.25, "outerConeAngle": 0.5}, "extras": {"units": "unitless"}},
    {"type": "directional", "intensity": 2}]}},
  "materials": [{"name": "other", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1], "metallicFactor": 0}}],
  "cameras": [{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.1}}],
  "scenes": [{"nodes": [0, 3, 4]}],
  "nodes": [
    {"name": "rig", "translation": [1, 2, 3], "scale": [2, 2, 2], "children": [1, 2]},
    {"translation": [1, 0, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
    {"translation": [0, 1, 0], "rotation": [-0.7071067811865476, 0, 0, 0.7071067811865476],
     "extensions": {"KHR_lights_punctual": {"light": 1}}},
    {"matrix": [0, 0, -3, 0, 0, 3, 0, 0, 3, 0, 0, 0, 5, 5, 5, 1], "extensions": {"KHR_lights_punctual": {"light": 2}}},
    {"translation": [2, 0, 10], "camera": 0}]
})";

TEST(GltfLightsImport, AnotherToolsLightsOnTransformedNodesMatchTheHandWorkedValues) {
    const std::vector<GltfMaterial> m = parse_gltf_materials(kHandWritten, "lights.gltf");
    ASSERT_EQ(m.size(), 1u);
    ASSERT_TRUE(m[0].preset && m[0].preset->scene);
    EXPECT_FALSE(m[0].from_shadelab);
    const Scene& scene = *m[0].preset->scene;

    // The camera: eye at its node, the target where its line of sight passes nearest the origin.
    expect_near(scene.camera.eye, {2, 0, 10});
    expect_near(scene.camera.target, {2, 0, 0});
    expect_near(scene.camera.up, {0, 1, 0});
    EXPECT_NEAR(scene.camera.fov_y, 0.6 * 180 / M_PI, 1e-12);

    ASSERT_EQ(scene.lights.size(), 3u);
    // Point: (1, 2, 3) + 2 (1, 0, 0) = (3, 2, 3); d^2 to (2, 0, 0) = 1 + 4 + 9 = 14;
    // spec units: P = 1000 / (683 pi 14) with c1 = 1.
    const Light& point = scene.lights[0];
    EXPECT_EQ(point.type, LightType::point);
    expect_near(point.position, {3, 2, 3});
    EXPECT_NEAR(point.intensity, 1000.0 / (683.0 * M_PI * 14.0), 1e-15);
    EXPECT_EQ(point.diffuse, Color(1, 0.9, 0.8));
    EXPECT_EQ(point.specular, Color(1, 0.9, 0.8));
    EXPECT_EQ(point.attenuation, Attenuation{});

    // Spot: (1, 2, 3) + 2 (0, 1, 0) = (1, 4, 3), shining down -y; d^2 = 1 + 16 + 9 = 26;
    // unitless (its extras say so): P = 500 / (pi 26). Cutoff 0.5 rad in degrees, and the
    // exponent at which cos^e falls to 1/2 at the inner angle 0.25.
    const Light& spot = scene.lights[1];
    EXPECT_EQ(spot.type, LightType::spot);
    expect_near(spot.position, {1, 4, 3});
    expect_near(spot.spot_direction, {0, -1, 0});
    EXPECT_NEAR(spot.intensity, 500.0 / (M_PI * 26.0), 1e-13);
    EXPECT_NEAR(spot.spot_cutoff, 28.64788975654116, 1e-12);
    EXPECT_NEAR(spot.spot_exponent, 21.948198466492837, 1e-12);  // ln 0.5 / ln cos 0.25, by Python
    EXPECT_NEAR(std::pow(std::cos(0.25), spot.spot_exponent), 0.5, 1e-12);
    EXPECT_EQ(spot.diffuse, Color(1, 0.5, 0.25));

    // Directional: the matrix's third column is (3, 0, 0), so -z goes to -x; P = 2 / (683 pi).
    const Light& sun = scene.lights[2];
    EXPECT_EQ(sun.type, LightType::directional);
    expect_near(sun.direction, {-1, 0, 0});
    EXPECT_NEAR(sun.intensity, 2.0 / (683.0 * M_PI), 1e-15);
    EXPECT_EQ(sun.diffuse, Color(1.0));
}

TEST(GltfLightsImport, WithoutACameraTheTargetIsTheOriginAndExtraLightsAreDroppedWithAWarning) {
    // 65 nodes place one point light of 683 pi 25 cd at (0, 3, 4), 5 from the origin: P = 1 each.
    Json j = Json::parse(R"({"asset": {"version": "2.0"}, "materials": [{}, {"name": "second"}],
        "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 0}]}}})");
    j["extensions"]["KHR_lights_punctual"]["lights"][0]["intensity"] = 683.0 * M_PI * 25.0;
    for (int i = 0; i < kMaxLights + 1; ++i)
        j["nodes"].push_back({{"translation", {0, 3, 4}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    const std::vector<GltfMaterial> m = parse_gltf_materials(j.dump(), "many.gltf");
    ASSERT_TRUE(m.at(0).preset && m[0].preset->scene);
    const Scene& scene = *m[0].preset->scene;
    EXPECT_EQ(scene.camera, Camera{});
    ASSERT_EQ(scene.lights.size(), static_cast<std::size_t>(kMaxLights));
    for (const Light& l : scene.lights) EXPECT_NEAR(l.intensity, 1.0, 1e-15);
    const std::string dropped = "many.gltf: the file places 65 lights; Shadelab keeps the first 64";
    ASSERT_EQ(m.size(), 2u);
    for (const GltfMaterial& each : m) {  // each material takes the lights, and says so
        ASSERT_TRUE(each.preset && each.preset->scene);
        EXPECT_EQ(each.preset->scene->lights.size(), static_cast<std::size_t>(kMaxLights));
        EXPECT_EQ(std::count(each.warnings.begin(), each.warnings.end(), dropped), 1);
    }

    // import_presets (shadelab import, Python's import_file, the editor) says it once.
    const fs::path file = fs::path(::testing::TempDir()) / "many.gltf";
    std::ofstream(file) << j.dump();
    std::vector<std::string> warnings;
    const std::vector<Preset> presets = import_presets(file, &warnings);
    ASSERT_EQ(presets.size(), 2u);
    EXPECT_EQ(presets[1].scene->lights.size(), static_cast<std::size_t>(kMaxLights));
    EXPECT_EQ(std::count(warnings.begin(), warnings.end(), file.string() + dropped.substr(std::string("many.gltf").size())), 1);
    fs::remove(file);
}

TEST(GltfLightsImport, AFileWithoutLightsKeepsNoScene) {
    const std::vector<GltfMaterial> m = parse_gltf_materials(R"({"asset": {"version": "2.0"}, "materials": [{}]})", "x.gltf");
    ASSERT_TRUE(m.at(0).preset);
    EXPECT_FALSE(m[0].preset->scene);
}

// The Phong strength of a light: the peak of Ld * intensity, what the export converts.
double strength(const Light& l) { return l.intensity * std::max({l.diffuse.r, l.diffuse.g, l.diffuse.b}); }

TEST(GltfLightsImport, ExportThenStripThePresetThenImportGivesBackTheStrengths) {
    Preset preset;
    preset.material = Material{};
    preset.scene = Scene{};
    Scene& s = *preset.scene;
    s.camera.eye = {1, 2, 6};  // looking at the origin, so its line of sight passes through it
    Light falling;  // falls off: f_att at the target is part of the conversion
    falling.position = {-4, 1, 2};
    falling.attenuation = {0.5, 0.1, 0.02};
    falling.intensity = 1.7;
    Light spot;
    spot.type = LightType::spot;
    spot.position = {-2, 4, 1};
    spot.spot_direction = {2, -4, -1};
    spot.spot_cutoff = 30;
    spot.spot_exponent = 10;
    spot.intensity = 2.5;
    spot.diffuse = {0.5, 1.0, 0.2};
    s.lights.push_back(falling);
    s.lights.push_back(spot);
    for (const LightUnits units : {LightUnits::spec, LightUnits::unitless}) {
        GltfExportOptions options;
        options.lights = true;
        options.light_units = units;
        Json j = Json::parse(export_gltf(preset, options).bytes);
        j["materials"][0].erase("extras");
        const std::vector<GltfMaterial> back = parse_gltf_materials(j.dump(), "stripped.gltf");
        ASSERT_TRUE(back.at(0).preset && back[0].preset->scene);
        EXPECT_FALSE(back[0].from_shadelab);
        const Scene& b = *back[0].preset->scene;
        expect_near(b.camera.eye, s.camera.eye);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(b.camera.target[i], 0.0, 1e-12);
        ASSERT_EQ(b.lights.size(), s.lights.size());
        for (std::size_t i = 0; i < s.lights.size(); ++i) {
            SCOPED_TRACE(std::to_string(i) + " " + light_units_name(units));
            EXPECT_EQ(b.lights[i].type, s.lights[i].type);
            EXPECT_NEAR(strength(b.lights[i]), strength(s.lights[i]), 1e-9 * strength(s.lights[i]));
        }
        // The default key and fill lights come first, then the two added.
        expect_near(b.lights[0].position, {3, 3, 4});
        EXPECT_EQ(b.lights[2].attenuation, falling.attenuation);  // from the light's extras
        expect_near(b.lights[3].spot_direction, glm::normalize(glm::dvec3(2, -4, -1)));
        EXPECT_NEAR(b.lights[3].spot_cutoff, 30.0, 1e-9);
        EXPECT_NEAR(b.lights[3].spot_exponent, 10.0, 1e-9);
        expect_near(b.lights[3].diffuse, {0.5, 1.0, 0.2});
    }
}

}  // namespace
}  // namespace shadelab
