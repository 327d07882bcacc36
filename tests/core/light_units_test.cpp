// Phong light strength <-> glTF candela and lux (docs/gltf.md, "Light units"), against
// values worked out by hand from E_glTF = pi * phong * f_att.
#include "core/formats/light_units.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadelab {
namespace {

Scene scene_with(const Light& light) {
    Scene scene;
    scene.lights = {light};
    scene.camera.target = {1, 2, 3};
    return scene;
}

TEST(LightUnits, PointLightInCandelaFromTheDistanceAndAttenuationAtTheTarget) {
    Light light;
    light.position = {1 + 3, 2, 3 + 4};  // 5 from the target: a 3-4-5 triangle
    light.attenuation = {1.0, 0.2, 0.04};  // f_att = 1 / (1 + 0.2*5 + 0.04*25) = 1/3
    const LightAtTarget at = light_at_target(light, scene_with(light));
    EXPECT_DOUBLE_EQ(at.distance, 5.0);
    EXPECT_NEAR(at.attenuation, 1.0 / 3.0, 1e-7);  // the renderer computes f_att in float
    // A strength of 2: candela = 683 pi 25 (1/3) 2 = 35761.7964
    const LightAtTarget exact{5.0, 1.0 / 3.0};
    EXPECT_NEAR(gltf_light_intensity(2.0, LightType::point, exact, LightUnits::spec), 35761.79637, 1e-4);
    EXPECT_NEAR(gltf_light_intensity(2.0, LightType::spot, exact, LightUnits::spec), 35761.79637, 1e-4);
    // Without the 683: pi 50/3 = 52.35987756.
    EXPECT_NEAR(gltf_light_intensity(2.0, LightType::point, exact, LightUnits::unitless), 52.35987756, 1e-8);
    // Import reverses it.
    EXPECT_NEAR(phong_light_strength(35761.79637, LightType::point, exact, LightUnits::spec), 2.0, 1e-9);
    EXPECT_NEAR(phong_light_strength(52.35987756, LightType::point, exact, LightUnits::unitless), 2.0, 1e-9);
}

TEST(LightUnits, DirectionalLightInLuxWhateverTheDistance) {
    Light light;
    light.type = LightType::directional;
    light.position = {100, 0, 0};  // ignored
    const LightAtTarget at = light_at_target(light, scene_with(light));
    EXPECT_EQ(at.distance, 1.0);
    EXPECT_EQ(at.attenuation, 1.0);
    // 0.3 of Phong strength: 0.3 * 683 pi = 643.7123348 lux; unitless 0.3 pi = 0.9424777961.
    EXPECT_NEAR(gltf_light_intensity(0.3, LightType::directional, at, LightUnits::spec), 643.7123348, 1e-6);
    EXPECT_NEAR(gltf_light_intensity(0.3, LightType::directional, at, LightUnits::unitless), 0.9424777961, 1e-9);
    EXPECT_NEAR(phong_light_strength(643.7123348, LightType::directional, at, LightUnits::spec), 0.3, 1e-10);
}

TEST(LightUnits, TheCappedAttenuationAndALightAtTheTarget) {
    Light light;
    light.position = {1, 2, 3 + 2};  // 2 from the target
    light.attenuation = {0.5, 0.0, 0.0};
    Scene scene = scene_with(light);
    EXPECT_EQ(light_at_target(light, scene).attenuation, 1.0);  // min(1 / 0.5, 1)
    scene.render.attenuation_limit = false;
    EXPECT_EQ(light_at_target(light, scene).attenuation, 2.0);  // OpenGL's uncapped 1 / 0.5
    // 683 pi 4 2 = 17165.66226 candela per unit of strength.
    EXPECT_NEAR(gltf_light_intensity(1.0, LightType::point, light_at_target(light, scene), LightUnits::spec),
                17165.66226, 1e-4);
    light.position = scene.camera.target;
    EXPECT_EQ(light_at_target(light, scene).distance, 1.0);
}

TEST(LightUnits, Names) {
    EXPECT_EQ(parse_light_units("spec"), LightUnits::spec);
    EXPECT_EQ(parse_light_units("unitless"), LightUnits::unitless);
    EXPECT_FALSE(parse_light_units("watts"));
    EXPECT_STREQ(light_units_name(LightUnits::unitless), "unitless");
}

}  // namespace
}  // namespace shadelab
