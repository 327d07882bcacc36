// The presets Shadelab ships: canonical bytes, and the values of their sources.
#include "core/formats/preset_io.h"
#include "core/library/preset_library.h"
#include "core/model/mesh.h"
#include "core/render/renderer.h"

#include "test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using test::slurp;

const fs::path kShipped = fs::path(SHADELAB_SOURCE_DIR) / "presets";

std::vector<fs::path> shipped_files() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(kShipped))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(ShippedPresets, AreCanonicalAndRoundTripByteForByte) {
    const auto files = shipped_files();
    // 24 materials, 7 rigs (3 of them the OpenGL examples), 6 artifacts.
    ASSERT_EQ(files.size(), 24u + 7u + 6u);
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        const std::string bytes = slurp(file);
        std::vector<std::string> warnings;
        const Preset preset = load_preset(file, &warnings);
        EXPECT_TRUE(warnings.empty()) << warnings.front();
        EXPECT_FALSE(preset.name.empty());
        EXPECT_FALSE(preset.description.empty());
        // save -> load -> save: the same bytes, and the same bytes as the shipped file.
        const std::string saved = format_preset(preset);
        EXPECT_EQ(saved, bytes);
        EXPECT_EQ(format_preset(parse_preset(saved, file.string())), saved);
        // File names are lower-case with hyphens.
        const std::string stem = file.stem().string();
        EXPECT_EQ(stem.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-"), std::string::npos);
    }
}

TEST(ShippedPresets, EveryNameResolvesToOneFile) {
    PresetLibrary library(kShipped, fs::temp_directory_path() / "shadelab-no-user-library");
    std::set<std::string> seen;
    for (const fs::path& file : shipped_files()) {
        EXPECT_TRUE(seen.insert(file.stem().string()).second) << "two shipped presets named " << file.stem();
        const auto entry = library.find(file.stem().string());
        ASSERT_TRUE(entry);
        EXPECT_EQ(entry->path, file);
    }
}

// The 24 rows of the classic OpenGL table (tools/classic-opengl-materials.csv),
// read here independently of the generator: n = shininess fraction x 128.
TEST(ShippedPresets, MaterialsAreTheClassicOpenGlTable) {
    std::istringstream csv(slurp(fs::path(SHADELAB_SOURCE_DIR) / "tools" / "classic-opengl-materials.csv"));
    std::string line;
    int rows = 0;
    while (std::getline(csv, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("name,", 0) == 0) continue;
        std::vector<std::string> cells;
        std::stringstream s(line);
        for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
        ASSERT_EQ(cells.size(), 11u) << line;
        std::string file = cells[0];
        std::replace(file.begin(), file.end(), ' ', '-');
        SCOPED_TRACE(file);
        const Preset p = load_preset(kShipped / "materials" / (file + ".json"));
        ASSERT_TRUE(p.material);
        EXPECT_FALSE(p.scene);  // material-only: loading it keeps the current scene
        const Material& m = *p.material;
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(m.ka[c], std::stod(cells[1 + c]));
            EXPECT_EQ(m.kd[c], std::stod(cells[4 + c]));
            EXPECT_EQ(m.ks[c], std::stod(cells[7 + c]));
        }
        EXPECT_EQ(m.shininess, std::stod(cells[10]) * 128);
        EXPECT_NE(p.description.find("teapots.c"), std::string::npos);
        EXPECT_NE(p.description.find("OpenGL Programming Guide"), std::string::npos);
        ++rows;
    }
    EXPECT_EQ(rows, 24);
    EXPECT_EQ(load_preset(kShipped / "materials" / "gold.json").material->shininess, 51.2);
    EXPECT_EQ(load_preset(kShipped / "materials" / "black-plastic.json").material->shininess, 32);
}

TEST(ShippedPresets, TheTeapotsRigIsTheBooksLighting) {
    const Preset p = load_preset(kShipped / "rigs" / "teapots.json");
    ASSERT_TRUE(p.scene);
    EXPECT_FALSE(p.material);  // a rig keeps the current material
    const Scene& s = *p.scene;
    EXPECT_EQ(s.ambient, glm::dvec3(0.2));
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].type, LightType::directional);
    EXPECT_EQ(s.lights[0].direction, glm::dvec3(0, -3, -3));  // from (0, 3, 3) towards the origin
    EXPECT_EQ(s.lights[0].diffuse, glm::dvec3(1));
    EXPECT_EQ(s.lights[0].specular, glm::dvec3(1));
    EXPECT_EQ(s.render.viewer, Viewer::infinite);
}

// The OpenGL examples (docs/presets.md): the spot light of the OpenGL Programming Guide,
// and two-sided lighting, which draws a plane seen from behind that one-sided culls.
TEST(ShippedPresets, OpenGlRigsAreTheClassicExamples) {
    const Scene spot = *load_preset(kShipped / "rigs" / "opengl-spot-light.json").scene;
    ASSERT_EQ(spot.lights.size(), 1u);
    EXPECT_EQ(spot.lights[0].type, LightType::spot);
    EXPECT_EQ(spot.lights[0].spot_cutoff, 45);
    EXPECT_EQ(spot.lights[0].spot_exponent, 2);
    EXPECT_FALSE(spot.render.attenuation_limit);

    Scene two = *load_preset(kShipped / "rigs" / "opengl-two-sided.json").scene;
    EXPECT_TRUE(two.render.two_sided);
    two.render.width = two.render.height = 64;
    const Mesh plane = make_plane(two.mesh.stacks, two.mesh.slices);
    Renderer renderer;
    const auto covered = [&] {
        renderer.render(Material{}, two, plane);
        return std::count_if(renderer.depth().begin(), renderer.depth().end(), [](float d) { return d > 0; });
    };
    EXPECT_GT(covered(), 64 * 64 / 4);
    two.render.two_sided = false;
    EXPECT_EQ(covered(), 0);
}

TEST(ShippedPresets, RigsHoldOnlyScenes) {
    for (const auto& entry : fs::directory_iterator(kShipped / "rigs")) {
        const Preset p = load_preset(entry.path());
        EXPECT_TRUE(p.scene) << entry.path();
        EXPECT_FALSE(p.material) << entry.path();
    }
}

}  // namespace
}  // namespace shadelab
