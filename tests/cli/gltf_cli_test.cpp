// shadelab export / import, run as a user runs them, and every exported asset
// checked by the Khronos glTF-Validator under Node (tests/gltf/validate.mjs).
#include "cli/run.h"

#include "core/formats/gltf_io.h"
#include "core/formats/mesh_source.h"
#include "core/formats/preset_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = SHADELAB_SOURCE_DIR;
const std::string kGold = (kSource / "presets" / "materials" / "gold.json").string();

std::vector<fs::path> shipped_presets() {
    std::vector<fs::path> presets;
    for (const auto& entry : fs::recursive_directory_iterator(kSource / "presets"))
        if (entry.is_regular_file() && entry.path().extension() == ".json") presets.push_back(entry.path());
    std::sort(presets.begin(), presets.end());
    return presets;
}

struct Output {
    int exit_code;
    std::string text;
};

// Runs the validator on `files`; its exit code is 0 only with no error and no warning.
Output validate(const std::vector<std::string>& files) {
    std::string command = "node '" + (kSource / "tests" / "gltf" / "validate.mjs").string() + "'";
    for (const std::string& f : files) command += " '" + f + "'";
    command += " 2>&1";
    Output out{-1, ""};
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return out;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.text.append(buffer, n);
    const int status = pclose(pipe);
    out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

bool validator_installed() { return fs::exists(kSource / "tests" / "gltf" / "node_modules" / "gltf-validator"); }

TEST(GltfValidator, EveryShippedPresetExportsWithNoErrorAndNoWarning) {
    if (!validator_installed()) {
        if (std::getenv("SHADELAB_REQUIRE_NODE_TOOLS")) FAIL() << "tests/gltf/node_modules is missing: run make test";
        GTEST_SKIP() << "the Khronos validator is not installed (make test installs it into tests/gltf)";
    }
    TempDir dir;
    std::vector<std::string> files;
    const auto export_to = [&](const std::string& preset, const std::string& name, std::vector<std::string> extra) {
        std::vector<std::string> args = {"export", preset, "-o", dir.path(name)};
        args.insert(args.end(), extra.begin(), extra.end());
        const CommandResult r = run_shadelab(args);
        ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
        files.push_back(dir.path(name));
    };
    // Every shipped preset on its own mesh, through the library (one process per
    // file would cost more than the validation); the command is checked below.
    const std::vector<fs::path> presets = shipped_presets();
    ASSERT_FALSE(presets.empty());
    for (std::size_t i = 0; i < presets.size(); ++i) {
        const Preset preset = load_preset(presets[i]);
        const std::string stem = dir.path(std::to_string(i) + "-" + presets[i].stem().string());
        for (bool binary : {false, true}) {
            GltfExportOptions options;
            options.binary = binary;
            options.lights = binary;
            options.mesh = build_mesh(preset.scene.value_or(Scene{}).mesh, presets[i].parent_path());
            const std::vector<std::string> warnings = write_gltf(stem + (binary ? ".glb" : ".gltf"), preset, options);
            for (const std::string& w : warnings) EXPECT_NE(w.find("disabled"), std::string::npos) << presets[i] << ": " << w;
            files.push_back(stem + (binary ? ".glb" : ".gltf"));
        }
    }
    // Every option of the command, on one preset.
    export_to(kGold, "lights.gltf", {"--lights"});
    export_to(kGold, "material-only.gltf", {"--no-mesh"});
    export_to(kGold, "material-only.glb", {"--no-mesh", "--lights"});
    export_to(kGold, "cube.glb", {"--mesh", "cube"});
    export_to(kGold, "torus.gltf", {"--mesh", "torus"});
    export_to(kGold, "plane.glb", {"--mesh", "plane"});
    export_to(kGold, "metal.glb", {"--metallic", "1"});
    export_to(kGold, "half-metal.gltf", {"--metallic", "0.5"});
    export_to(kGold, "remeshed.glb", {"--mesh", dir.path("torus.gltf")});
    const Output out = validate(files);
    EXPECT_EQ(out.exit_code, 0) << out.text;
    // The report names each file once, each with no error and no warning.
    for (const std::string& f : files) EXPECT_NE(out.text.find("ok " + f + ": 0 errors, 0 warnings"), std::string::npos) << f;
}

TEST(GltfValidator, CatchesAnInvalidAsset) {
    // The check above is only as good as the validator: it must fail a broken file.
    if (!validator_installed()) GTEST_SKIP() << "the Khronos validator is not installed";
    TempDir dir;
    const std::string bad = dir.write("bad.gltf", R"({"asset": {"version": "2.0"}, "materials": [
        {"pbrMetallicRoughness": {"roughnessFactor": 2}, "extensions": {"KHR_materials_specular": {}}}]})");
    const Output out = validate({bad});
    EXPECT_EQ(out.exit_code, 1) << out.text;
    EXPECT_NE(out.text.find("VALUE_NOT_IN_RANGE"), std::string::npos) << out.text;
    EXPECT_NE(out.text.find("UNDECLARED_EXTENSION"), std::string::npos) << out.text;
}

TEST(GltfCommands, ExportThenImportGivesThePresetBack) {
    TempDir dir;
    for (const char* name : {"gold.gltf", "gold.glb"}) {
        const CommandResult e = run_shadelab({"export", kGold, "-o", dir.path(name), "--lights"});
        ASSERT_EQ(e.exit_code, 0) << e.err;
        EXPECT_EQ(e.out, "");  // a status line, not a result: it goes to standard error
        EXPECT_EQ(e.err, "shadelab export: wrote " + dir.path(name) +
                             ": material \"Gold\" on 9024 triangles, with the lights and the camera\n");
        const CommandResult i = run_shadelab({"import", dir.path(name), "-o", dir.path("back.json")});
        ASSERT_EQ(i.exit_code, 0) << i.err;
        EXPECT_EQ(read_file(dir.path("back.json")), format_preset(load_preset(kGold)));
    }
}

// The first light's glTF intensity (the default rig's point light): the first "intensity"
// after its extras' "units" (tinygltf writes keys in order: color, extras, intensity).
double first_light_intensity(const std::string& gltf) {
    const std::size_t units = gltf.find("\"units\"", gltf.find("\"KHR_lights_punctual\""));
    const std::size_t at = gltf.find("\"intensity\"", units);
    return std::strtod(gltf.c_str() + gltf.find(':', at) + 1, nullptr);
}

TEST(GltfCommands, LightUnitsSpecOrUnitless) {
    TempDir dir;
    // The default point light: strength 1, c1 = 1, d^2 = 34 to the target: 683 pi 34 cd, or pi 34.
    ASSERT_EQ(run_shadelab({"export", kGold, "-o", dir.path("spec.gltf"), "--lights"}).exit_code, 0);
    EXPECT_NEAR(first_light_intensity(read_file(dir.path("spec.gltf"))), 72954.0646, 1e-3);
    const CommandResult unitless =
        run_shadelab({"export", kGold, "-o", dir.path("unitless.gltf"), "--lights", "--light-units", "unitless"});
    ASSERT_EQ(unitless.exit_code, 0) << unitless.err;
    EXPECT_NEAR(first_light_intensity(read_file(dir.path("unitless.gltf"))), 106.814150, 1e-5);
    const CommandResult bad = run_shadelab({"export", kGold, "-o", dir.path("w.gltf"), "--light-units", "watts"});
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("--light-units"), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path("w.gltf")));
}

TEST(GltfCommands, ImportListsTheMaterialsWhenTheChoiceIsAmbiguous) {
    TempDir dir;
    const std::string file = dir.write("two.gltf", R"({"asset": {"version": "2.0"}, "materials": [
        {"name": "Red", "pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 1], "metallicFactor": 0, "roughnessFactor": 0.5}},
        {"name": "Blue", "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 1, 1], "metallicFactor": 0, "roughnessFactor": 0.5}}]})");
    const CommandResult r = run_shadelab({"import", file, "-o", dir.path("out.json")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "shadelab import: " + file + ": 2 materials; choose one with --material NAME|INDEX:\n"
                     "  0  \"Red\"  (glTF material, inverse mapping)\n"
                     "  1  \"Blue\"  (glTF material, inverse mapping)\n");
    EXPECT_FALSE(fs::exists(dir.path("out.json")));

    const CommandResult by_index = run_shadelab({"import", file, "--material", "1", "-o", dir.path("blue.json")});
    ASSERT_EQ(by_index.exit_code, 0) << by_index.err;
    const Preset blue = load_preset(dir.path("blue.json"));
    EXPECT_EQ(blue.name, "Blue");
    EXPECT_EQ(blue.material->kd, glm::dvec3(0, 0, 1));
    EXPECT_DOUBLE_EQ(blue.material->shininess, 7.5);

    const CommandResult by_name = run_shadelab({"import", file, "--material", "Red", "-o", dir.path("red.json")});
    ASSERT_EQ(by_name.exit_code, 0) << by_name.err;
    EXPECT_EQ(load_preset(dir.path("red.json")).material->kd, glm::dvec3(1, 0, 0));

    const CommandResult missing = run_shadelab({"import", file, "--material", "Green", "-o", dir.path("g.json")});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("no material is named \"Green\""), std::string::npos) << missing.err;
    const CommandResult beyond = run_shadelab({"import", file, "--material", "2", "-o", dir.path("g.json")});
    EXPECT_EQ(beyond.exit_code, 2);
    EXPECT_NE(beyond.err.find("no material 2; there are 2"), std::string::npos) << beyond.err;
}

TEST(GltfCommands, BadInputExitsTwoAndNamesTheFile) {
    TempDir dir;
    const CommandResult extension = run_shadelab({"export", kGold, "-o", dir.path("gold.obj")});
    EXPECT_EQ(extension.exit_code, 2);
    EXPECT_EQ(extension.err, "shadelab export: " + dir.path("gold.obj") + ": the output must end in .gltf or .glb\n");

    const std::string broken = dir.write("broken.glb", std::string("glTF\x02\0\0\0\xff\0\0\0", 12));
    const CommandResult import = run_shadelab({"import", broken, "-o", dir.path("x.json")});
    EXPECT_EQ(import.exit_code, 2);
    EXPECT_EQ(import.err, "shadelab import: " + broken + ": truncated .glb: the header says 255 bytes, the file has 12\n");
    EXPECT_FALSE(fs::exists(dir.path("x.json")));

    const CommandResult mesh = run_shadelab({"export", kGold, "-o", dir.path("m.glb"), "--mesh", broken});
    EXPECT_EQ(mesh.exit_code, 2);
    EXPECT_EQ(mesh.err, "shadelab export: " + broken + ": truncated .glb: the header says 255 bytes, the file has 12\n");
    EXPECT_FALSE(fs::exists(dir.path("m.glb")));

    const CommandResult no_output = run_shadelab({"import", broken});
    EXPECT_EQ(no_output.exit_code, 2);
    EXPECT_EQ(no_output.err, "shadelab import: " + broken + ": -o PRESET.json is required for a glTF import\n");

    const CommandResult unknown = run_shadelab({"import", dir.write("x.fbx", "x"), "-o", dir.path("x.json")});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("cannot import \".fbx\" files"), std::string::npos) << unknown.err;

    const CommandResult both = run_shadelab({"export", kGold, "-o", dir.path("b.glb"), "--mesh", "cube", "--no-mesh"});
    EXPECT_EQ(both.exit_code, 2);
}

TEST(GltfCommands, UnwritableOutputExitsOneAndLeavesNothing) {
    TempDir dir;
    const CommandResult r = run_shadelab({"export", kGold, "-o", dir.path("no-such-folder/gold.glb")});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("shadelab export: " + dir.path("no-such-folder/gold.glb") + ": "), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path("no-such-folder")));
}

// An offset tinygltf would read as absent (tests/fuzz/regressions/gltf): exit 2, the file and the field named.
TEST(GltfCommands, AnOffsetThatIsNoUnsignedIntegerExitsTwoNamingTheField) {
    TempDir dir;
    const std::string gltf = std::string(SHADELAB_SOURCE_DIR) + "/tests/fuzz/regressions/gltf/offsets-that-are-no-unsigned-integer.gltf";
    fs::copy_file(gltf, dir.path("bad.gltf"));
    const std::string preset = dir.write("p.json", R"({"shadelab": 1, "scene": {"mesh": {"shape": "file", "path": "bad.gltf"},
        "render": {"width": 16, "height": 16}}})");
    const CommandResult r = run_shadelab({"render", preset, "-o", dir.path("p.png")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find((fs::path(dir.path("")) / "bad.gltf").string() +
                         ": bufferViews[0].byteOffset: expected an unsigned integer, got -1"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir.path("p.png")));
    const CommandResult e = run_shadelab({"export", kGold, "-o", dir.path("m.glb"), "--mesh", dir.path("bad.gltf")});
    EXPECT_EQ(e.exit_code, 2);
    EXPECT_NE(e.err.find("bufferViews[0].byteOffset"), std::string::npos) << e.err;
}

TEST(GltfCommands, APresetCanPreviewAGltfMeshRelativeToItsFolder) {
    TempDir dir;
    ASSERT_EQ(run_shadelab({"export", kGold, "-o", dir.path("torus.glb"), "--mesh", "torus"}).exit_code, 0);
    const std::string preset = dir.write("p.json", R"({"shadelab": 1, "scene": {"mesh": {"shape": "file", "path": "torus.glb"},
        "render": {"width": 32, "height": 32}}})");
    const CommandResult r = run_shadelab({"render", preset, "-o", dir.path("p.png"), "--stats"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"triangles\":" + std::to_string(2 * 48 * 96) + ","), std::string::npos) << r.out;

    const std::string missing = dir.write("q.json", R"({"shadelab": 1, "scene": {"mesh": {"shape": "file", "path": "chair.glb"}}})");
    const CommandResult m = run_shadelab({"render", missing, "-o", dir.path("q.png")});
    // A missing mesh is a bad input, like a bad field: exit 2.
    EXPECT_EQ(m.exit_code, 2);
    EXPECT_NE(m.err.find((fs::path(dir.path("")) / "chair.glb").string() + ": cannot open the file (missing or unreadable)"),
              std::string::npos) << m.err;
    EXPECT_FALSE(fs::exists(dir.path("q.png")));

    // In a batch the good preset is still rendered, and the run exits 2.
    const CommandResult batch = run_shadelab({"render", preset, missing, "--out-dir", dir.path("out")});
    EXPECT_EQ(batch.exit_code, 2) << batch.err;
    EXPECT_TRUE(fs::exists(dir.path("out/p.png")));
    EXPECT_FALSE(fs::exists(dir.path("out/q.png")));
}

}  // namespace
}  // namespace shadelab
