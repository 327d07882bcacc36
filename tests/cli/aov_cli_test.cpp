// shadelab render --aov: the terms as one multi-channel EXR or one PNG per term.
// The EXR's channels are pulled out by name with OpenImageIO's own oiiotool
// (openimageio-tools), not through Shadelab's writer, and read back as RGB.
#include "cli/run.h"

#include "core/formats/image_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/common.hpp>

#include <cmath>

namespace shadelab {
namespace {

// A sphere under a spot light with an ambient of its own and a directional light, with
// emission: every term of ambient + diffuse + specular + emission is nonzero somewhere.
const std::string kPreset = R"({"shadelab": 1, "name": "aov test",
  "material": {"ka": [0.3, 0.2, 0.1], "kd": [0.6, 0.5, 0.4], "ks": [0.9, 0.9, 0.9], "shininess": 20,
               "emission": [0.2, 0.4, 0.6]},
  "scene": {"ambient": [0.2, 0.2, 0.2],
    "lights": [{"type": "spot", "position": [-2, 2, 3], "ambient": [0.3, 0.3, 0.3], "diffuse": [1.5, 1.5, 1.5],
                "specular": [1, 1, 1], "spot_direction": [2, -2, -3], "spot_cutoff": 30, "spot_exponent": 4,
                "attenuation": {"c1": 1, "c2": 0.05, "c3": 0}},
               {"type": "directional", "direction": [-1, -0.5, -1], "diffuse": [0.5, 0.4, 0.3], "specular": [0.5, 0.5, 0.5]}],
    "render": {"width": 48, "height": 40, "background": [0.25, 0.5, 0.75], "shading": "phong"}}})";

// A PNG's value as the byte it was read from.
glm::vec3 bytes(const glm::vec3& v) { return glm::round(v * 255.0f); }

// The three channels `names` of an EXR, by name, through oiiotool.
Image exr_channels(const TempDir& dir, const std::string& exr, const std::string& r, const std::string& g, const std::string& b) {
    const std::string out = dir.path("pulled-" + r + ".exr");
    const std::string command = "oiiotool '" + exr + "' --ch 'R=" + r + ",G=" + g + ",B=" + b + "' -o '" + out + "' 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return read_image(out);
}

TEST(AovCli, ExrTermsAddUpToTheCombinedExactlyAndItMatchesAPlainRender) {
    TempDir dir;
    const std::string preset = dir.write("p.json", kPreset);
    const std::string exr = dir.path("terms.exr"), plain = dir.path("plain.exr");
    const CommandResult terms =
        run_shadelab({"render", preset, "-o", exr, "--aov", "ambient,diffuse,specular,emission,n_dot_l0,normal", "--json"});
    ASSERT_EQ(terms.exit_code, 0) << terms.err;
    const nlohmann::json line = nlohmann::json::parse(terms.out);
    EXPECT_EQ(line["files"], nlohmann::json::array({exr}));
    ASSERT_EQ(run_shadelab({"render", preset, "-o", plain}).exit_code, 0);

    const Image combined = exr_channels(dir, exr, "R", "G", "B");
    const Image ambient = exr_channels(dir, exr, "ambient.R", "ambient.G", "ambient.B");
    const Image diffuse = exr_channels(dir, exr, "diffuse.R", "diffuse.G", "diffuse.B");
    const Image specular = exr_channels(dir, exr, "specular.R", "specular.G", "specular.B");
    const Image emission = exr_channels(dir, exr, "emission.R", "emission.G", "emission.B");
    const Image n_dot_l = exr_channels(dir, exr, "n_dot_l0.Y", "n_dot_l0.Y", "n_dot_l0.Y");
    const Image normal = exr_channels(dir, exr, "normal.X", "normal.Y", "normal.Z");
    const Image reference = read_image(plain);
    ASSERT_EQ(combined.width, 48);
    ASSERT_EQ(combined.height, 40);

    int covered = 0, lit = 0;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 48; ++x) {
            for (int c = 0; c < 3; ++c) {
                const float want = reference.at(x, y)[c];
                EXPECT_LE(std::abs(combined.at(x, y)[c] - want), 1e-5f * std::max(std::abs(want), 1e-3f)) << x << "," << y;
            }
            // The background: every term is 0 there, the combined is the background colour.
            if (combined.at(x, y) == glm::vec3(0.25f, 0.5f, 0.75f) && emission.at(x, y) == glm::vec3(0.0f)) continue;
            ++covered;
            // Unit normals, and the emission the material has, where a surface is.
            EXPECT_NEAR(std::sqrt(normal.at(x, y).x * normal.at(x, y).x + normal.at(x, y).y * normal.at(x, y).y +
                                  normal.at(x, y).z * normal.at(x, y).z), 1.0f, 1e-4f);
            EXPECT_EQ(emission.at(x, y), glm::vec3(0.2f, 0.4f, 0.6f));
            EXPECT_GE(n_dot_l.at(x, y).x, -1.0f);
            EXPECT_LE(n_dot_l.at(x, y).x, 1.0f);
            if (diffuse.at(x, y).r > 0.0f && specular.at(x, y).r > 0.0f) ++lit;
            for (int c = 0; c < 3; ++c) {
                // docs/model.md's order, in float: ((emission + ambient) + diffuse) + specular.
                const float sum = ((emission.at(x, y)[c] + ambient.at(x, y)[c]) + diffuse.at(x, y)[c]) + specular.at(x, y)[c];
                EXPECT_EQ(sum, combined.at(x, y)[c]) << x << "," << y << " channel " << c;
            }
        }
    EXPECT_GT(covered, 400);
    EXPECT_GT(lit, 20);
    // The file remembers the preset, as a plain EXR does.
    const std::optional<std::string> remembered = read_preset_metadata(exr);
    ASSERT_TRUE(remembered);
    EXPECT_NE(remembered->find("aov test"), std::string::npos);
}

TEST(AovCli, PngTermsAreOneFilePerTermThroughTheAovPlaceholder) {
    TempDir dir;
    const std::string preset = dir.write("p.json", kPreset);
    const std::string pattern = dir.path("out/{name}_{aov}.png");
    const CommandResult r = run_shadelab({"render", preset, "-o", pattern, "--aov", "emission,diffuse,n_dot_l1", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json line = nlohmann::json::parse(r.out);
    EXPECT_EQ(line["files"], nlohmann::json::array({dir.path("out/p_combined.png"), dir.path("out/p_emission.png"),
                                                    dir.path("out/p_diffuse.png"), dir.path("out/p_n_dot_l1.png")}));
    for (const auto& name : line["files"]) EXPECT_TRUE(std::filesystem::is_regular_file(name.get<std::string>())) << name;

    // The emission by hand: round(255 * [0.2, 0.4, 0.6]) = 51, 102, 153 on the sphere (the
    // centre pixel), 0 on the background (the corner).
    const Image emission = read_image(dir.path("out/p_emission.png"));
    EXPECT_EQ(bytes(emission.at(24, 20)), glm::vec3(51, 102, 153));
    EXPECT_EQ(emission.at(0, 0), glm::vec3(0.0f));
    // The combined PNG is the plain render's PNG, byte for byte in its pixels; the background is
    // round(255 * [0.25, 0.5, 0.75]) = 64, 128, 191.
    ASSERT_EQ(run_shadelab({"render", preset, "-o", dir.path("plain.png")}).exit_code, 0);
    const Image combined = read_image(dir.path("out/p_combined.png")), plain = read_image(dir.path("plain.png"));
    EXPECT_EQ(bytes(combined.at(0, 0)), glm::vec3(64, 128, 191));
    int differ = 0;
    // The combined is the plain render's up to ~6e-6 relative: a byte may round the other way.
    for (std::size_t i = 0; i < plain.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) differ += std::abs(combined.pixels[i][c] - plain.pixels[i][c]) > 1.5f / 255;
    EXPECT_EQ(differ, 0);
    // The directional light 1 travels along -(1, 0.5, 1): at the sphere's centre N is about the view
    // axis (0, 0, 1), N.L = 1 / 1.5 = 0.667, stored as (1 + N.L) / 2 = 0.833: byte 212 or so.
    const Image n_dot_l = read_image(dir.path("out/p_n_dot_l1.png"));
    EXPECT_NEAR(n_dot_l.at(24, 20).r * 255.0f, 212.5f, 3.0f);
    EXPECT_EQ(n_dot_l.at(24, 20).r, n_dot_l.at(24, 20).g);
    EXPECT_EQ(n_dot_l.at(0, 0), glm::vec3(0.0f));
}

TEST(AovCli, BadNamesLightsAndOutputsExit2WithTheFix) {
    TempDir dir;
    const std::string preset = dir.write("p.json", kPreset);
    const CommandResult typo = run_shadelab({"render", preset, "-o", dir.path("x.exr"), "--aov", "ambient,difuse"});
    EXPECT_EQ(typo.exit_code, 2);
    EXPECT_NE(typo.err.find("no term named 'difuse'; did you mean diffuse?"), std::string::npos) << typo.err;
    const CommandResult light = run_shadelab({"render", preset, "-o", dir.path("x.exr"), "--aov", "n_dot_l2"});
    EXPECT_EQ(light.exit_code, 2);
    EXPECT_NE(light.err.find("--aov n_dot_l2: the scene has 2 lights"), std::string::npos) << light.err;
    const CommandResult index = run_shadelab({"render", preset, "-o", dir.path("x.exr"), "--aov", "spec_cos"});
    EXPECT_EQ(index.exit_code, 2);
    EXPECT_NE(index.err.find("did you mean spec_cos0?"), std::string::npos) << index.err;
    const CommandResult png = run_shadelab({"render", preset, "-o", dir.path("x.png"), "--aov", "diffuse"});
    EXPECT_EQ(png.exit_code, 2);
    EXPECT_NE(png.err.find("write -o " + dir.path("x_{aov}.png")), std::string::npos) << png.err;
    const CommandResult placeholder = run_shadelab({"render", preset, "-o", dir.path("x_{aov}.png")});
    EXPECT_EQ(placeholder.exit_code, 2);
    EXPECT_NE(placeholder.err.find("give --aov TERMS"), std::string::npos) << placeholder.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path("x.exr")));
    EXPECT_FALSE(std::filesystem::exists(dir.path("x.png")));
}

TEST(AovCli, TheTermRenderIsHeldToTheMemoryBudget) {
    TempDir dir;
    // 512 x 512 with a coarse sphere: a plain render needs about 10 MiB (the image, the
    // depth buffer, the scratch), the term render 15 more floats and the visibility
    // results per pixel besides (docs/reliability.md): about 31 MiB.
    const std::string preset = dir.write(
        "p.json", R"({"shadelab": 1, "scene": {"mesh": {"shape": "sphere", "stacks": 4, "slices": 8}, "render": {"width": 512, "height": 512}}})");
    EXPECT_EQ(run_shadelab({"render", preset, "-o", dir.path("plain.exr"), "--max-memory", "20M", "-j", "1"}).exit_code, 0);
    const CommandResult r = run_shadelab({"render", preset, "-o", dir.path("x.exr"), "--aov", "ambient,diffuse,specular,emission",
                                          "--max-memory", "20M", "-j", "1"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("more than the --max-memory budget of 20.0 MiB"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path("x.exr")));
}

TEST(AovCli, TurntableFramesEachGetTheirFiles) {
    TempDir dir;
    const std::string preset = dir.write("p.json", kPreset);
    const CommandResult r = run_shadelab({"render", preset, "-o", dir.path("spin/{frame}.exr"), "--aov", "diffuse", "--turntable", "2", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.path("spin/000.exr")));
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.path("spin/001.exr")));
}

}  // namespace
}  // namespace shadelab
