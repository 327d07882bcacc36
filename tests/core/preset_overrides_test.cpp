// --set PATH=VALUE: parsed, applied to the document, read like the file.
#include "core/formats/preset_overrides.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

const char* kGold = R"({"shadelab": 1, "name": "Gold", "material": {"shininess": 51.2},
  "scene": {"lights": [{"type": "point", "position": [3, 3, 4]},
                       {"type": "directional", "direction": [1, -1, -1]}]}})";

Preset with(std::vector<std::string> sets, const char* text = kGold) {
    PresetEdits edits;
    for (const std::string& s : sets) edits.overrides.push_back(parse_override(s));
    return parse_preset(text, "gold.json", edits);
}

std::string error_of(std::vector<std::string> sets, const char* text = kGold) {
    try {
        with(std::move(sets), text);
    } catch (const PresetError& e) {
        return e.what();
    }
    return "no error";
}

TEST(PresetOverrides, GoodPathsAndValues) {
    EXPECT_EQ(with({"material.shininess=100"}).material->shininess, 100.0);
    EXPECT_EQ(with({"shininess=7"}).material->shininess, 7.0);  // alias
    EXPECT_EQ(with({"scene.lights[0].position=[1,2,3]"}).scene->lights[0].position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(with({"scene.lights[1].diffuse=[4,5,6]"}).scene->lights[1].diffuse, glm::dvec3(4, 5, 6));
    EXPECT_EQ(with({"material.kd[1]=0.25"}).material->kd, glm::dvec3(0.75164, 0.25, 0.22648));
    EXPECT_EQ(with({"scene.render.shading=flat"}).scene->render.shading, Shading::flat);  // bare word
    EXPECT_EQ(with({"shading=\"gouraud\""}).scene->render.shading, Shading::gouraud);     // JSON string
    EXPECT_EQ(with({"specular_model=blinn-phong"}).scene->render.specular_model, SpecularModel::blinn_phong);
    EXPECT_FALSE(with({"perspective_correct=false"}).scene->render.perspective_correct);
    EXPECT_EQ(with({"scene.render.width=64", "scene.render.width=32"}).scene->render.width, 32);  // later wins
    EXPECT_EQ(with({"name=Silver"}).name, "Silver");
    EXPECT_EQ(with({"scene.lights[0].attenuation.c3=0.5"}).scene->lights[0].attenuation.c3, 0.5);
    // [count] appends a light.
    const Preset three = with({R"(scene.lights[2]={"type": "point", "position": [0, 5, 0]})"});
    ASSERT_EQ(three.scene->lights.size(), 3u);
    EXPECT_EQ(three.scene->lights[2].position, glm::dvec3(0, 5, 0));
    // A whole object replaces the one in the file.
    EXPECT_EQ(with({R"(scene.camera={"eye": [0, 0, 9]})"}).scene->camera.eye, glm::dvec3(0, 0, 9));
}

TEST(PresetOverrides, MissingSectionsStartFromTheDefaults) {
    const char* material_only = R"({"shadelab": 1, "material": {"shininess": 3}})";
    const Preset p = with({"scene.lights[0].position=[1,2,3]"}, material_only);
    ASSERT_TRUE(p.scene);
    ASSERT_EQ(p.scene->lights.size(), 2u);  // the default rig, with the key light moved
    EXPECT_EQ(p.scene->lights[0].position, glm::dvec3(1, 2, 3));
    EXPECT_EQ(p.scene->lights[1].type, LightType::directional);
    const Preset q = with({"scene.render.width=10"}, R"({"shadelab": 1})");
    EXPECT_EQ(q.scene->render.width, 10);
    EXPECT_EQ(q.scene->render.height, 512);
    EXPECT_FALSE(q.material);
    EXPECT_EQ(with({"material.kd[0]=0.5"}, R"({"shadelab": 1})").material->kd, glm::dvec3(0.5, 0.60648, 0.22648));
}

struct BadOverride {
    std::vector<std::string> sets;
    std::string message;
};

class PresetOverrideErrors : public testing::TestWithParam<BadOverride> {};

TEST_P(PresetOverrideErrors, NameTheOverrideAndTheField) { EXPECT_EQ(error_of(GetParam().sets), GetParam().message); }

INSTANTIATE_TEST_SUITE_P(
    Table, PresetOverrideErrors,
    testing::Values(
        BadOverride{{"scene.lights[5].position=[1,2,3]"}, "gold.json: --set scene.lights[5].position: no light 5 (the preset has 2)"},
        BadOverride{{"material.kd[4]=1"}, "gold.json: --set material.kd[4]: no element 4 (material.kd has 3)"},
        BadOverride{{"material.shininess=-1"}, "gold.json: --set material.shininess: expected a number in (0, 1000000], got -1"},
        BadOverride{{"material.shininess=abc"}, R"(gold.json: --set material.shininess: expected a number in (0, 1000000], got "abc")"},
        BadOverride{{"material.kd=[1,2]"}, "gold.json: --set material.kd: expected an array of 3 numbers in [0,1], got [1,2]"},
        BadOverride{{"material.kd[1]=2"}, "gold.json: --set material.kd[1]: expected a number in [0,1], got 2"},
        BadOverride{{"material.kd[3]=1"}, "gold.json: --set material.kd: expected an array of 3 numbers in [0,1], got [0.75164,0.60648,0.22648,1]"},
        BadOverride{{"scene.render.shading=smooth"}, R"(gold.json: --set scene.render.shading: expected one of "flat", "gouraud", "phong", got "smooth")"},
        BadOverride{{"scene.render.width=0"}, "gold.json: --set scene.render.width: expected an integer in [1, 8192], got 0"},
        BadOverride{{"scene.render.perspective_correct=yes"}, R"(gold.json: --set scene.render.perspective_correct: expected true or false, got "yes")"},
        BadOverride{{"material.shinyness=5"}, "gold.json: --set material.shinyness: no such field in the preset format"},
        BadOverride{{"scene.lights[0].colour=[1,1,1]"}, "gold.json: --set scene.lights[0].colour: no such field in the preset format"},
        BadOverride{{"material.kd.x=1"}, "gold.json: --set material.kd.x: material.kd is an array of 3, not an object"},
        BadOverride{{"material[0]=1"}, "gold.json: --set material[0]: material is an object, not an array"},
        BadOverride{{"scene.lights[1].type=area"}, R"(gold.json: --set scene.lights[1].type: expected one of "point", "directional", "spot", got "area")"},
        BadOverride{{"shadelab=2"}, "gold.json: --set shadelab: format version 2 is newer than this Shadelab reads (1); update Shadelab to open it"}));

struct BadSyntax {
    std::string text;
    std::string message;
};

class OverrideSyntaxErrors : public testing::TestWithParam<BadSyntax> {};

TEST_P(OverrideSyntaxErrors, AreRefusedBeforeAnyFile) {
    try {
        parse_override(GetParam().text);
        FAIL() << "accepted " << GetParam().text;
    } catch (const PresetError& e) {
        EXPECT_EQ(std::string(e.what()), GetParam().message);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Table, OverrideSyntaxErrors,
    testing::Values(BadSyntax{"material.shininess", "--set material.shininess: expected PATH=VALUE, e.g. material.shininess=100"},
                    BadSyntax{"material.shininess=", "--set material.shininess=: no value after '='"},
                    BadSyntax{"=5", "--set : empty field path"},
                    BadSyntax{"material..kd=1", "--set material..kd: empty field name"},
                    BadSyntax{"material.=1", "--set material.: empty field name at the end"},
                    BadSyntax{"scene.lights[x].position=1", "--set scene.lights[x].position: expected an index in brackets, got [x]"},
                    BadSyntax{"scene.lights[0.position=1", "--set scene.lights[0.position: '[' without a closing ']'"},
                    BadSyntax{"[0]=1", "--set [0]: a path starts with a field name, not an index"},
                    BadSyntax{"material kd=1", "--set material kd: field names are letters, digits, '_' and '-', got ' '"},
                    BadSyntax{"material.kd=[1,2", "--set material.kd=[1,2: the value is not valid JSON: unexpected end of input; expected ']'"},
                    BadSyntax{"name=caf\xe9", "--set name=caf\xe9: the value is not valid UTF-8 text"},  // found by fuzz_override
                    BadSyntax{"mesh=t\xd1rus", "--set mesh=t\xd1rus: the value is not valid UTF-8 text"},
                    BadSyntax{"material.shininess=1e", "--set material.shininess=1e: the value is not valid JSON: invalid number; expected '+', '-', or digit after exponent; last read: '1e'"}));

TEST(PresetOverrides, SceneFromARigComesFirstThenTheOverrides) {
    Scene rig;
    rig.ambient = {0.5, 0.5, 0.5};
    rig.lights.resize(1);
    rig.render.shading = Shading::flat;
    PresetEdits edits;
    edits.scene = rig;
    edits.overrides.push_back(parse_override("scene.render.width=20"));
    const Preset p = parse_preset(kGold, "gold.json", edits);
    EXPECT_EQ(p.material->shininess, 51.2);  // the material stays
    EXPECT_EQ(p.scene->ambient, glm::dvec3(0.5));
    EXPECT_EQ(p.scene->lights.size(), 1u);
    EXPECT_EQ(p.scene->render.shading, Shading::flat);
    EXPECT_EQ(p.scene->render.width, 20);
}

TEST(PresetOverrides, SplitTopLevelKeepsListsWhole) {
    EXPECT_EQ(split_top_level("flat,gouraud,phong"), (std::vector<std::string>{"flat", "gouraud", "phong"}));
    EXPECT_EQ(split_top_level("[1,2,3],[4,5,6]"), (std::vector<std::string>{"[1,2,3]", "[4,5,6]"}));
    EXPECT_EQ(split_top_level(R"("a,b",c)"), (std::vector<std::string>{R"("a,b")", "c"}));
    EXPECT_EQ(split_top_level(R"({"c1": 1, "c2": 0},x)"), (std::vector<std::string>{R"({"c1": 1, "c2": 0})", "x"}));
}

TEST(PresetOverrides, AliasesExpand) {
    EXPECT_EQ(expand_field_alias("shading"), "scene.render.shading");
    EXPECT_EQ(expand_field_alias("shape"), "scene.mesh.shape");
    EXPECT_EQ(expand_field_alias("kd"), "material.kd");
    EXPECT_EQ(expand_field_alias("material.kd"), "material.kd");
    EXPECT_EQ(expand_field_alias("name"), "name");
}

}  // namespace
}  // namespace shadelab
