// Opening a glTF asset in the editor (Session::open_gltf): every material is
// listed as a preset, the first is the document (unsaved, no file, named after
// the material), and the asset's triangles are the preview mesh. The assets
// are written by hand here, as another tool would write them.
#include "editor/session/session.h"

#include "core/formats/gltf_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace shadelab::editor {
namespace {

namespace fs = std::filesystem;

// Two metallic-roughness materials and one triangle (0,0,0) (1,0,0) (0,1,0),
// its buffer as a data URI (nine little-endian floats, base64).
constexpr const char* kTwoMaterialsAndATriangle = R"({
  "asset": {"version": "2.0"},
  "materials": [
    {"name": "Black_rubber", "pbrMetallicRoughness": {"baseColorFactor": [0.02, 0.02, 0.02, 1], "metallicFactor": 0, "roughnessFactor": 0.9}},
    {"name": "Gold", "pbrMetallicRoughness": {"baseColorFactor": [1.0, 0.77, 0.34, 1], "metallicFactor": 1, "roughnessFactor": 0.3}}
  ],
  "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
  "bufferViews": [{"buffer": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
  "nodes": [{"mesh": 0}],
  "scenes": [{"nodes": [0]}],
  "scene": 0
})";

// Materials only: nothing to draw.
constexpr const char* kMaterialsOnly = R"({
  "asset": {"version": "2.0"},
  "materials": [{"name": "Chalk", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.9, 0.85, 1], "metallicFactor": 0}}]
})";

class GltfOpen : public testing::Test {
protected:
    void SetUp() override {
        root = fs::temp_directory_path() / ("shadelab-gltf-open-" + std::to_string(getpid()) + "-" +
                                            testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root);
        fs::create_directories(root / "shipped");
        fs::create_directories(root / "user");
        session.emplace(PresetLibrary(root / "shipped", root / "user"), Settings{});
    }
    void TearDown() override { fs::remove_all(root); }

    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path path = root / name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
    static std::string read(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }
    std::string log_text() const {
        std::string text;
        for (const Log::Entry& e : session->log().entries()) text += e.text + "\n";
        return text;
    }

    fs::path root;
    std::optional<Session> session;
};

TEST_F(GltfOpen, EveryMaterialIsListedAndTheFirstIsUnsavedWorkOnTheAssetsMesh) {
    const fs::path asset = write("car.gltf", kTwoMaterialsAndATriangle);
    ASSERT_TRUE(session->open(asset)) << log_text();

    ASSERT_EQ(session->gltf_materials().size(), 2u);
    EXPECT_EQ(session->gltf_materials()[0].name, "Black_rubber");
    EXPECT_EQ(session->gltf_materials()[1].name, "Gold");
    EXPECT_EQ(session->gltf_file(), asset);

    const Document& document = session->document();
    EXPECT_EQ(document.name(), "Black_rubber");
    EXPECT_TRUE(document.path().empty()) << "the asset is not the document's file";
    EXPECT_TRUE(document.dirty()) << "imported work is unsaved";
    EXPECT_TRUE(session->library_name().empty());
    // The inverse mapping of docs/gltf.md: a dielectric's kd is its base colour.
    EXPECT_NEAR(document.model().material.kd.r, 0.02, 1e-6);
    // The asset's own triangle is the preview mesh.
    EXPECT_EQ(document.model().scene.mesh.shape, MeshShape::file);
    EXPECT_EQ(fs::path(document.model().scene.mesh.path), fs::absolute(asset).lexically_normal());

    const std::string log = log_text();
    EXPECT_NE(log.find("2 materials (Black_rubber, Gold)"), std::string::npos) << log;

    ASSERT_TRUE(session->open_gltf_material(1));
    EXPECT_EQ(session->document().name(), "Gold");
    EXPECT_EQ(session->document().model().scene.mesh.shape, MeshShape::file);
    EXPECT_FALSE(session->open_gltf_material(2)) << "there is no third material";
    EXPECT_EQ(session->document().name(), "Gold");
}

TEST_F(GltfOpen, AMaterialsOnlyAssetKeepsTheDefaultMesh) {
    ASSERT_TRUE(session->open(write("chalk.glTF", kMaterialsOnly))) << log_text();  // the extension in any case
    EXPECT_EQ(session->document().name(), "Chalk");
    EXPECT_EQ(session->document().model().scene.mesh, MeshSpec{});
}

TEST_F(GltfOpen, AShadelabExportComesBackExactlyOnItsOwnMesh) {
    Preset preset;
    preset.name = "Brass";
    preset.material = Material{};
    preset.material->kd = {0.7, 0.6, 0.2};
    preset.material->ks = {0.9, 0.8, 0.4};
    preset.material->shininess = 27;
    GltfExportOptions options;
    options.binary = true;
    options.mesh = make_torus(8, 16);
    const fs::path asset = root / "brass.glb";
    write_gltf(asset, preset, options);

    ASSERT_TRUE(session->open(asset)) << log_text();
    const Material& m = session->document().model().material;
    EXPECT_EQ(session->document().name(), "Brass");
    EXPECT_EQ(m.kd, (Color{0.7, 0.6, 0.2}));
    EXPECT_EQ(m.ks, (Color{0.9, 0.8, 0.4}));
    EXPECT_EQ(m.shininess, 27);
    EXPECT_EQ(session->document().model().scene.mesh.shape, MeshShape::file);
}

TEST_F(GltfOpen, SavingAsksForANameAndNeverWritesTheAsset) {
    const fs::path asset = write("car.gltf", kTwoMaterialsAndATriangle);
    ASSERT_TRUE(session->open(asset));
    EXPECT_EQ(session->save(), Session::SaveOutcome::needs_name);
    ASSERT_TRUE(session->save_to(root / "rubber.json")) << log_text();
    EXPECT_EQ(read(asset), kTwoMaterialsAndATriangle);
    EXPECT_FALSE(session->document().dirty());
    // The saved preset names the asset as its mesh, relative to the folder they share.
    EXPECT_NE(read(root / "rubber.json").find("\"path\": \"car.gltf\""), std::string::npos) << read(root / "rubber.json");
}

TEST_F(GltfOpen, AnAssetWithoutMaterialsIsRefusedAndTheDocumentStays) {
    const fs::path asset = write("empty.gltf", R"({"asset": {"version": "2.0"}})");
    const fs::path broken = write("broken.glb", "glTF but not really");
    ASSERT_TRUE(session->open(write("car.gltf", kTwoMaterialsAndATriangle)));
    EXPECT_FALSE(session->open(asset));
    EXPECT_EQ(session->log().entries().back().text, asset.string() + ": has no materials");
    EXPECT_FALSE(session->open(broken));
    EXPECT_NE(session->log().entries().back().text.find(broken.string() + ": "), std::string::npos);
    EXPECT_EQ(session->document().name(), "Black_rubber");
}

}  // namespace
}  // namespace shadelab::editor
