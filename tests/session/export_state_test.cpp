// The Export panel's files: each format is checked by reading it back with
// an independent parser (nlohmann for glTF JSON, the GLB header by hand, the
// MTL lines by hand) and against values worked out from the seed's equation.
#include "editor/session/export_state.h"

#include "core/formats/image_io.h"
#include "core/formats/mesh_source.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace shadelab::editor {
namespace {

namespace fs = std::filesystem;

class ExportState : public testing::Test {
protected:
    void SetUp() override {
        folder = fs::temp_directory_path() / ("shadelab-export-" + std::to_string(getpid()) + "-" +
                                              testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(folder);
        preset.name = "Clay";
        Material m;
        m.ka = {0.2, 0.1, 0.0};
        m.kd = {0.3, 0.2, 0.1};
        m.ks = {0.1, 0.1, 0.1};
        m.shininess = 20;
        // One white directional light travelling along the view direction, La = 1:
        // at the sphere's centre N = L = V = R, so I = ka + kd + ks = (0.6, 0.4, 0.2).
        Scene s;
        s.ambient = {1, 1, 1};
        Light light;
        light.type = LightType::directional;
        light.direction = {0, 0, -1};
        s.lights = {light};
        s.render.width = s.render.height = 64;
        preset.material = m;
        preset.scene = s;
        mesh = build_mesh(s.mesh);
    }
    void TearDown() override { fs::remove_all(folder); }

    std::string read(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }

    fs::path folder;
    Preset preset;
    Mesh mesh;
};

TEST_F(ExportState, GltfHoldsKdAsBaseColourAndTheMeshCounts) {
    const fs::path path = folder / "clay.gltf";
    export_state(path, preset, &mesh, {ExportFormat::gltf, true, true});
    const nlohmann::json gltf = nlohmann::json::parse(read(path));
    EXPECT_EQ(gltf["asset"]["version"], "2.0");
    const auto& base = gltf["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"];
    EXPECT_DOUBLE_EQ(base[0].get<double>(), 0.3);
    EXPECT_DOUBLE_EQ(base[1].get<double>(), 0.2);
    EXPECT_DOUBLE_EQ(base[2].get<double>(), 0.1);
    const int position = gltf["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    EXPECT_EQ(gltf["accessors"][position]["count"].get<std::size_t>(), mesh.positions.size());
    EXPECT_EQ(gltf["extensions"]["KHR_lights_punctual"]["lights"].size(), 1u) << "with lights and camera";
    EXPECT_EQ(gltf["cameras"].size(), 1u);
}

TEST_F(ExportState, GlbHasAValidHeaderAndTheMaterialAloneHasNoMesh) {
    const fs::path path = folder / "clay.glb";
    export_state(path, preset, &mesh, {ExportFormat::glb, false, false});
    const std::string bytes = read(path);
    ASSERT_GE(bytes.size(), 20u);
    std::uint32_t magic, version, length, json_length;
    std::memcpy(&magic, bytes.data(), 4);
    std::memcpy(&version, bytes.data() + 4, 4);
    std::memcpy(&length, bytes.data() + 8, 4);
    std::memcpy(&json_length, bytes.data() + 12, 4);
    EXPECT_EQ(magic, 0x46546C67u);  // "glTF"
    EXPECT_EQ(version, 2u);
    EXPECT_EQ(length, bytes.size());
    const nlohmann::json gltf = nlohmann::json::parse(bytes.substr(20, json_length));
    EXPECT_EQ(gltf["materials"].size(), 1u);
    EXPECT_FALSE(gltf.contains("meshes")) << "the material alone";
    EXPECT_FALSE(gltf.contains("cameras"));
}

TEST_F(ExportState, MtlLinesHoldTheCoefficients) {
    const fs::path path = folder / "clay.mtl";
    export_state(path, preset, &mesh, {ExportFormat::mtl, true, false});
    std::istringstream in(read(path));
    std::map<std::string, std::vector<double>> values;
    std::string line, name;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string key;
        words >> key;
        if (key == "newmtl") words >> name;
        for (double v; words >> v;) values[key].push_back(v);
    }
    EXPECT_EQ(name, "Clay");
    EXPECT_EQ(values["Ka"], (std::vector<double>{0.2, 0.1, 0.0}));
    EXPECT_EQ(values["Kd"], (std::vector<double>{0.3, 0.2, 0.1}));
    EXPECT_EQ(values["Ks"], (std::vector<double>{0.1, 0.1, 0.1}));
    EXPECT_EQ(values["Ns"], (std::vector<double>{20}));
}

TEST_F(ExportState, PngIsThePreviewWithThePresetInItsMetadata) {
    const fs::path path = folder / "clay.png";
    export_state(path, preset, &mesh, {ExportFormat::png, true, false});
    const Image image = read_image(path);
    ASSERT_EQ(image.width, 64);
    ASSERT_EQ(image.height, 64);
    const glm::vec3 centre = image.at(32, 32);
    EXPECT_NEAR(centre.r, 0.6, 2.0 / 255);
    EXPECT_NEAR(centre.g, 0.4, 2.0 / 255);
    EXPECT_NEAR(centre.b, 0.2, 2.0 / 255);
    EXPECT_EQ(image.at(0, 0), glm::vec3(0)) << "the background";
    const std::optional<std::string> json = read_preset_metadata(path);
    ASSERT_TRUE(json);
    EXPECT_EQ(*json, format_preset(preset));
}

TEST_F(ExportState, FailuresNameTheFileAndLeaveNothingBehind) {
    const fs::path missing = folder / "no-such-folder" / "clay.glb";
    try {
        export_state(missing, preset, &mesh, {ExportFormat::glb, true, false});
        FAIL() << "exported into a missing folder";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
    }
    try {
        export_state(folder / "clay.png", preset, nullptr, {ExportFormat::png, true, false});
        FAIL() << "rendered without a mesh";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("clay.png"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_empty(folder)) << "no partial or temporary file";
}

}  // namespace
}  // namespace shadelab::editor
