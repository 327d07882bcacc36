#include "core/formats/preset_io.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

TEST(Preset, ReadsTheDocumentedExample) {
    const char* text = R"({
      "shadelab": 1, "name": "Gold",
      "material": { "ka": [0.24725, 0.1995, 0.0745], "kd": [0.75164, 0.60648, 0.22648],
                    "ks": [0.628281, 0.555802, 0.366065], "shininess": 51.2 },
      "scene": { "ambient": [0.1, 0.2, 0.3],
                 "lights": [ { "type": "directional", "direction": [0, -3, -3], "diffuse": [2, 2, 2] } ],
                 "render": { "width": 64, "shading": "gouraud", "specular_model": "blinn-phong" } } })";
    const Preset p = parse_preset(text, "gold.json");
    EXPECT_EQ(p.name, "Gold");
    ASSERT_TRUE(p.material && p.scene);
    EXPECT_EQ(p.material->kd.y, 0.60648);
    EXPECT_EQ(p.material->shininess, 51.2);
    EXPECT_EQ(p.scene->ambient, glm::dvec3(0.1, 0.2, 0.3));
    ASSERT_EQ(p.scene->lights.size(), 1u);
    EXPECT_EQ(p.scene->lights[0].type, LightType::directional);
    EXPECT_EQ(p.scene->lights[0].diffuse, glm::dvec3(2, 2, 2));
    EXPECT_EQ(p.scene->lights[0].specular, glm::dvec3(1, 1, 1));  // default
    EXPECT_EQ(p.scene->render.width, 64);
    EXPECT_EQ(p.scene->render.height, 512);  // default
    EXPECT_EQ(p.scene->render.shading, Shading::gouraud);
    EXPECT_EQ(p.scene->render.specular_model, SpecularModel::blinn_phong);
    EXPECT_EQ(p.scene->camera.eye, glm::dvec3(0, 0, 4));  // default
}

TEST(Preset, ProblemsListsEveryBadFieldInOrderAndNothingForAGoodFile) {
    EXPECT_TRUE(preset_problems(R"({"shadelab": 1, "material": {"shininess": 3}})", "g.json").empty());
    const std::vector<PresetError> problems = preset_problems(
        R"({"shadelab": 1, "material": {"kd": [0, "x", 0], "ks": [0, 0]}, "scene": {"camera": {"fov_y": 180}}})", "b.json");
    ASSERT_EQ(problems.size(), 3u);
    EXPECT_EQ(problems[0].field(), "material.kd[1]");
    EXPECT_EQ(problems[1].field(), "material.ks");
    EXPECT_EQ(problems[2].field(), "scene.camera.fov_y");
    EXPECT_EQ(problems[0].source(), "b.json");
    // parse_preset throws exactly the first of them.
    try {
        parse_preset(R"({"shadelab": 1, "material": {"kd": [0, "x", 0], "ks": [0, 0]}})", "b.json");
        FAIL();
    } catch (const PresetError& e) {
        EXPECT_EQ(std::string(e.what()), problems[0].what());
    }
    // No JSON, or no version: that one problem.
    EXPECT_EQ(preset_problems("{", "s.json").size(), 1u);
    ASSERT_EQ(preset_problems(R"({"material": {"kd": 5}})", "v.json").size(), 1u);
    EXPECT_EQ(preset_problems(R"({"material": {"kd": 5}})", "v.json")[0].field(), "shadelab");
}

TEST(Preset, MaterialOnlyHasNoScene) {
    const Preset p = parse_preset(R"({"shadelab": 1, "material": {"shininess": 3}})", "m.json");
    EXPECT_TRUE(p.material);
    EXPECT_FALSE(p.scene);
}

TEST(Preset, FormatThenParseThenFormatIsIdentical) {
    Preset p;
    p.name = "Odd numbers";
    p.material = Material{};
    p.material->kd = {0.1, 1.0 / 3.0, 0.7000000000000001};
    p.material->shininess = 12.345678901234567;
    p.scene = Scene{};
    p.scene->lights[0].attenuation.c3 = 1e-7;
    const std::string once = format_preset(p);
    const Preset back = parse_preset(once, "x.json");
    EXPECT_EQ(back.material->kd, p.material->kd);
    EXPECT_EQ(back.material->shininess, p.material->shininess);
    EXPECT_EQ(format_preset(back), once);
}

TEST(Preset, UnknownFieldsAreKeptAndWarned) {
    std::vector<std::string> warnings;
    const Preset p = parse_preset(R"({"shadelab": 1, "future": {"a": [1, 2]}, "material": {"shininess": 3, "sheen": 0.5}})",
                                  "u.json", &warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0], "u.json: future: unknown field, kept as it is");
    EXPECT_EQ(warnings[1], "u.json: material.sheen: unknown field, kept as it is");
    const std::string text = format_preset(p);
    EXPECT_NE(text.find("\"future\": {"), std::string::npos);
    EXPECT_NE(text.find("\"sheen\": 0.5"), std::string::npos);
}

struct BadPreset {
    const char* text;
    const char* message;
};

class PresetErrors : public testing::TestWithParam<BadPreset> {};

TEST_P(PresetErrors, NameTheFileAndTheField) {
    try {
        parse_preset(GetParam().text, "bad.json");
        FAIL() << "accepted " << GetParam().text;
    } catch (const PresetError& e) {
        EXPECT_EQ(std::string(e.what()), GetParam().message);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Table, PresetErrors,
    testing::Values(
        BadPreset{R"({"shadelab": 1, "material": {"kd": [0.5, "x", 0.5]}})",
                  R"(bad.json: material.kd[1]: expected a number in [0,1], got "x")"},
        BadPreset{R"({"shadelab": 1, "material": {"ka": [0.5, 1.5, 0.5]}})",
                  R"(bad.json: material.ka[1]: expected a number in [0,1], got 1.5)"},
        BadPreset{R"({"shadelab": 1, "material": {"ks": [0.5, 0.5]}})",
                  R"(bad.json: material.ks: expected an array of 3 numbers in [0,1], got [0.5,0.5])"},
        BadPreset{R"({"shadelab": 1, "material": {"shininess": 0}})",
                  R"(bad.json: material.shininess: expected a number in (0, 1000000], got 0)"},
        BadPreset{R"({"shadelab": 1, "material": {"shininess": -3}})",
                  R"(bad.json: material.shininess: expected a number in (0, 1000000], got -3)"},
        BadPreset{R"({"material": {}})", R"(bad.json: shadelab: required field missing (the format version, 1))"},
        BadPreset{R"({"shadelab": 2})",
                  R"(bad.json: shadelab: format version 2 is newer than this Shadelab reads (1); update Shadelab to open it)"},
        BadPreset{R"({"shadelab": "1"})", R"(bad.json: shadelab: expected the format version 1, got "1")"},
        BadPreset{R"([1, 2])", R"(bad.json: expected an object, got [1,2])"},
        BadPreset{"{\"shadelab\": 1,\n \"material\": {", R"(bad.json: line 2, column 15: invalid JSON: unexpected end of input; expected string literal)"},
        BadPreset{R"({"shadelab": 1, "scene": {"lights": [{"position": [1, 2, 3]}]}})",
                  R"(bad.json: scene.lights[0].type: required field missing ("point", "directional" or "spot"))"},
        BadPreset{R"({"shadelab": 1, "scene": {"lights": [{"type": "area"}]}})",
                  R"(bad.json: scene.lights[0].type: expected one of "point", "directional", "spot", got "area")"},
        BadPreset{R"({"shadelab": 1, "scene": {"lights": [{"type": "point", "attenuation": {"c2": -1}}]}})",
                  R"(bad.json: scene.lights[0].attenuation.c2: expected a number >= 0, got -1)"},
        BadPreset{R"({"shadelab": 1, "scene": {"lights": [{"type": "directional", "direction": [0, 0, 0]}]}})",
                  R"(bad.json: scene.lights[0].direction: must not be [0, 0, 0])"},
        BadPreset{R"({"shadelab": 1, "scene": {"render": {"shading": "smooth"}}})",
                  R"(bad.json: scene.render.shading: expected one of "flat", "gouraud", "phong", got "smooth")"},
        BadPreset{R"({"shadelab": 1, "scene": {"render": {"width": 0}}})",
                  R"(bad.json: scene.render.width: expected an integer in [1, 8192], got 0)"},
        BadPreset{R"({"shadelab": 1, "scene": {"render": {"height": 10.5}}})",
                  R"(bad.json: scene.render.height: expected an integer in [1, 8192], got 10.5)"},
        BadPreset{R"({"shadelab": 1, "scene": {"render": {"perspective_correct": 1}}})",
                  R"(bad.json: scene.render.perspective_correct: expected true or false, got 1)"},
        BadPreset{R"({"shadelab": 1, "scene": {"camera": {"fov_y": 180}}})",
                  R"(bad.json: scene.camera.fov_y: expected a number in (0, 179.9] degrees, got 180)"},
        BadPreset{R"({"shadelab": 1, "scene": {"camera": {"eye": [0, 0, 0], "target": [0, 0, 0]}}})",
                  R"(bad.json: scene.camera.target: must differ from scene.camera.eye)"},
        BadPreset{R"({"shadelab": 1, "scene": {"mesh": {"shape": "sphere", "stacks": 1}}})",
                  R"(bad.json: scene.mesh.stacks: expected an integer in [2, 2048], got 1)"},
        BadPreset{R"({"shadelab": 1, "scene": {"ambient": [0, 1e999, 0]}})",
                  R"(bad.json: invalid JSON: number overflow parsing '1e999')"}));

TEST(Preset, MissingFileIsAnError) {
    try {
        load_preset("/nonexistent/dir/p.json");
        FAIL();
    } catch (const PresetError& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/p.json: cannot open the file (missing or unreadable)");
    }
}

}  // namespace
}  // namespace shadelab
