// Each term of docs/model.md's equation against values worked out by hand.
#include "core/shading/illumination.h"
#include "core/shading/illumination_batch.h"

#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace shadelab {
namespace {

constexpr float kEps = 1e-5f;

Scene scene_without_lights() {
    Scene scene;
    scene.lights.clear();
    return scene;
}

Light directional(Vec3 direction, Color diffuse, Color specular) {
    Light light;
    light.type = LightType::directional;
    light.direction = direction;
    light.diffuse = diffuse;
    light.specular = specular;
    return light;
}

TEST(Illumination, AmbientOnlyIsLaTimesKa) {
    Scene scene = scene_without_lights();
    scene.ambient = {0.2, 0.4, 1.0};
    Material m;
    m.ka = {0.5, 0.25, 0.3};
    const glm::vec3 i = illuminate(prepare_shading(m, scene), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1));
    EXPECT_NEAR(i.r, 0.1f, kEps);
    EXPECT_NEAR(i.g, 0.1f, kEps);
    EXPECT_NEAR(i.b, 0.3f, kEps);
}

TEST(Illumination, LambertDiffuseAtKnownAngles) {
    Material m;
    m.ka = {0, 0, 0};
    m.kd = {0.8, 0.5, 1.0};
    m.ks = {0, 0, 0};
    // theta = 0, 60 and 90 degrees between N = +z and L: cos = 1, 0.5, 0.
    const double angles[] = {0.0, 60.0, 90.0};
    const double expected_cos[] = {1.0, 0.5, 0.0};
    for (int k = 0; k < 3; ++k) {
        const double t = angles[k] * M_PI / 180.0;
        Scene scene = scene_without_lights();
        scene.lights.push_back(directional({-std::sin(t), 0, -std::cos(t)}, {1, 1, 1}, {0, 0, 0}));
        const glm::vec3 i = illuminate(prepare_shading(m, scene), glm::vec3(0), glm::vec3(0, 0, 1));
        EXPECT_NEAR(i.r, 0.8 * expected_cos[k], kEps) << angles[k];
        EXPECT_NEAR(i.g, 0.5 * expected_cos[k], kEps) << angles[k];
        EXPECT_NEAR(i.b, 1.0 * expected_cos[k], kEps) << angles[k];
    }
}

TEST(Illumination, AttenuationFormula) {
    // min(1 / (c1 + c2 d + c3 d^2), 1)
    EXPECT_NEAR(attenuation(1, 0.5f, 0.25f, 2), 1.0f / 3.0f, kEps);  // 1 + 1 + 1
    EXPECT_NEAR(attenuation(0, 0, 1, 4), 1.0f / 16.0f, kEps);        // inverse square
    EXPECT_NEAR(attenuation(0, 0.1f, 0, 5), 1.0f, kEps);             // 1/0.5 = 2, clamped at 1
    EXPECT_NEAR(attenuation(0.5f, 0, 0, 100), 1.0f, kEps);           // 1/0.5 clamped at 1
    EXPECT_NEAR(attenuation(2, 0, 0, 7), 0.5f, kEps);                // constant
    EXPECT_EQ(attenuation(0, 0, 0, 3), 1.0f);                        // all zero: 1, not a division by zero
    EXPECT_EQ(attenuation(0, 0, 0, 0), 1.0f);
    EXPECT_EQ(attenuation(0, 1, 1, 0), 1.0f);                        // d = 0
}

TEST(Illumination, AttenuationAppliesToPointLights) {
    Material m;
    m.ka = {0, 0, 0};
    m.kd = {1, 1, 1};
    m.ks = {0, 0, 0};
    Scene scene = scene_without_lights();
    Light light;
    light.position = {0, 0, 2};  // d = 2 straight above P
    light.attenuation = {1, 0.5, 0.25};
    scene.lights.push_back(light);
    const glm::vec3 i = illuminate(prepare_shading(m, scene), glm::vec3(0), glm::vec3(0, 0, 1));
    EXPECT_NEAR(i.r, 1.0f / 3.0f, kEps);
}

TEST(Illumination, PhongAndBlinnPhongAt45Degrees) {
    // N = +z, L at 45 degrees in the xz plane, V = +z.
    const glm::vec3 n(0, 0, 1), l = glm::normalize(glm::vec3(1, 0, 1)), v(0, 0, 1);
    // R = 2 (N.L) N - L = (-sqrt2/2, 0, sqrt2/2): R.V = cos 45.
    const glm::vec3 r = reflect(n, l);
    EXPECT_NEAR(r.x, -std::sqrt(0.5f), kEps);
    EXPECT_NEAR(r.z, std::sqrt(0.5f), kEps);
    EXPECT_NEAR(specular_phong(n, l, v, 2.0f), 0.5f, kEps);  // cos^2 45
    // H = (L + V)/|L + V| bisects them: N.H = cos 22.5.
    const float cos225 = std::cos(22.5f * float(M_PI) / 180.0f);
    EXPECT_NEAR(glm::dot(n, halfway(l, v)), cos225, kEps);
    EXPECT_NEAR(specular_blinn_phong(n, l, v, 2.0f), cos225 * cos225, kEps);
    EXPECT_NEAR(specular_blinn_phong(n, l, v, 10.0f), std::pow(cos225, 10.0f), 1e-5f);
}

TEST(Illumination, SpecularTermInTheFullEquation) {
    Material m;
    m.ka = {0, 0, 0};
    m.kd = {0, 0, 0};
    m.ks = {0.5, 0.5, 0.5};
    m.shininess = 2;
    Scene scene = scene_without_lights();
    scene.render.viewer = Viewer::infinite;  // V = +z for the default camera on the z axis
    scene.lights.push_back(directional({-1, 0, -1}, {0, 0, 0}, {1, 1, 1}));
    const glm::vec3 phong = illuminate(prepare_shading(m, scene), glm::vec3(0), glm::vec3(0, 0, 1));
    EXPECT_NEAR(phong.r, 0.5f * 0.5f, kEps);
    scene.render.specular_model = SpecularModel::blinn_phong;
    const float cos225 = std::cos(22.5f * float(M_PI) / 180.0f);
    const glm::vec3 blinn = illuminate(prepare_shading(m, scene), glm::vec3(0), glm::vec3(0, 0, 1));
    EXPECT_NEAR(blinn.r, 0.5f * cos225 * cos225, kEps);
}

TEST(Illumination, TwoLightsSum) {
    Material m;
    m.ka = {0.1, 0.1, 0.1};
    m.kd = {1, 1, 1};
    m.ks = {0, 0, 0};
    Scene scene = scene_without_lights();
    scene.ambient = {1, 1, 1};
    scene.lights.push_back(directional({0, 0, -1}, {0.3, 0.2, 0.1}, {0, 0, 0}));      // N.L = 1
    scene.lights.push_back(directional({0, -1, -1}, {0.5, 0.5, 0.5}, {0, 0, 0}));     // N.L = cos 45
    const glm::vec3 i = illuminate(prepare_shading(m, scene), glm::vec3(0), glm::vec3(0, 0, 1));
    EXPECT_NEAR(i.r, 0.1f + 0.3f + 0.5f * std::sqrt(0.5f), kEps);
    EXPECT_NEAR(i.g, 0.1f + 0.2f + 0.5f * std::sqrt(0.5f), kEps);
    EXPECT_NEAR(i.b, 0.1f + 0.1f + 0.5f * std::sqrt(0.5f), kEps);
}

TEST(Illumination, NoSpecularWhenTheLightIsBehindTheSurface) {
    // L slightly below the surface while R.V would be positive.
    const glm::vec3 n(0, 0, 1), l = glm::normalize(glm::vec3(1, 0, -0.1f)), v = glm::normalize(glm::vec3(-1, 0, 0.05f));
    EXPECT_GT(glm::dot(reflect(n, l), v), 0.0f);
    EXPECT_EQ(specular_phong(n, l, v, 1.0f), 0.0f);
    EXPECT_EQ(specular_blinn_phong(n, l, v, 1.0f), 0.0f);
    Material m;
    m.ka = {0, 0, 0};
    Scene scene = scene_without_lights();
    scene.lights.push_back(directional(-l, {1, 1, 1}, {1, 1, 1}));
    const glm::vec3 i = illuminate(prepare_shading(m, scene), glm::vec3(0), n);
    EXPECT_EQ(i, glm::vec3(0.0f));
}

TEST(Illumination, HalfwayOfOppositeVectorsIsZeroNotNaN) {
    const glm::vec3 h = halfway(glm::vec3(0, 0, 1), glm::vec3(0, 0, -1));
    EXPECT_EQ(h, glm::vec3(0.0f));
    EXPECT_EQ(specular_blinn_phong(glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), 5.0f), 0.0f);
}

TEST(Illumination, DisabledLightsAndIntensity) {
    Material m;
    m.ka = {0, 0, 0};
    m.kd = {0.5, 0.5, 0.5};
    m.ks = {0, 0, 0};
    Scene scene = scene_without_lights();
    Light a = directional({0, 0, -1}, {1, 1, 1}, {0, 0, 0});
    a.intensity = 1.5;
    Light b = a;
    b.enabled = false;
    scene.lights = {a, b};
    const glm::vec3 i = illuminate(prepare_shading(m, scene), glm::vec3(0), glm::vec3(0, 0, 1));
    EXPECT_NEAR(i.r, 0.75f, kEps);
}

TEST(Illumination, PointLightAtTheShadedPointIsFinite) {
    Material m;
    Scene scene = scene_without_lights();
    Light light;
    light.position = {0, 0, 0};
    light.attenuation = {0, 0, 0};
    scene.lights.push_back(light);
    const glm::vec3 i = illuminate(prepare_shading(m, scene), glm::vec3(0), glm::vec3(0, 0, 1));
    EXPECT_TRUE(std::isfinite(i.r) && std::isfinite(i.g) && std::isfinite(i.b));
}

}  // namespace
}  // namespace shadelab

// OpenGL's terms (docs/model.md, "OpenGL's lighting model"), against hand values.
namespace shadelab {
namespace {

TEST(OpenGLTerms, AttenuationWithAndWithoutTheCap) {
    // c1 + c2 d + c3 d^2 = 0.25 + 0.5 + 0.25 = 1 at d = 1; 0.25 at d = 0; 4.25 at d = 2... with c3 = 0.25: 0.25 + 1 + 1 = 2.25.
    EXPECT_FLOAT_EQ(attenuation(0.25f, 0.5f, 0.25f, 0.0f, true), 1.0f);
    EXPECT_FLOAT_EQ(attenuation(0.25f, 0.5f, 0.25f, 0.0f, false), 4.0f);
    EXPECT_FLOAT_EQ(attenuation(0.25f, 0.5f, 0.25f, 2.0f, true), 1.0f / 2.25f);
    EXPECT_FLOAT_EQ(attenuation(0.25f, 0.5f, 0.25f, 2.0f, false), 1.0f / 2.25f);
    EXPECT_FLOAT_EQ(attenuation(0.0f, 0.0f, 0.0f, 3.0f, false), 1.0f);  // a zero denominator gives 1
}

TEST(OpenGLTerms, SpotFactorInsideAndOutsideTheCone) {
    const glm::vec3 axis(0, -1, 0);
    // L points up to a light straight above: -L.D = 1.
    EXPECT_FLOAT_EQ(spot_factor({0, 1, 0}, axis, std::cos(glm::radians(30.0f)), 8.0f), 1.0f);
    // 20 degrees off the axis: cos(20)^8, inside a 30 degree cone, outside a 15 degree one.
    const glm::vec3 l(std::sin(glm::radians(20.0f)), std::cos(glm::radians(20.0f)), 0);
    EXPECT_NEAR(spot_factor(l, axis, std::cos(glm::radians(30.0f)), 8.0f), std::pow(0.9396926f, 8.0f), 1e-5f);
    EXPECT_EQ(spot_factor(l, axis, std::cos(glm::radians(15.0f)), 8.0f), 0.0f);
}

TEST(OpenGLTerms, EmissionAndALightsAmbientAddToTheSum) {
    Material m;
    m.ka = {0.5, 0.5, 0.5};
    m.emission = {0.1, 0.2, 0.3};
    Scene s;
    s.ambient = {0, 0, 0};
    Light l;
    l.type = LightType::spot;
    l.position = {0, 2, 0};
    l.spot_direction = {0, -1, 0};
    l.spot_cutoff = 45;
    l.ambient = {0.4, 0.4, 0.4};
    l.diffuse = l.specular = {0, 0, 0};
    l.attenuation = {2, 0, 0};  // f_att = 1/2
    s.lights = {l};
    const ShadingContext ctx = prepare_shading(m, s);
    // Below the light: ke + f_att spot La,i ka = (0.1, 0.2, 0.3) + 0.5 * 1 * 0.2.
    const glm::vec3 below = illuminate(ctx, {0, 0, 0}, {0, 0, 1});
    EXPECT_NEAR(below.r, 0.2f, 1e-6f);
    EXPECT_NEAR(below.b, 0.4f, 1e-6f);
    // Outside the cone the light's ambient is gone; emission stays.
    const glm::vec3 outside = illuminate(ctx, {5, 0, 0}, {0, 0, 1});
    EXPECT_NEAR(outside.g, 0.2f, 1e-6f);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// The batch's spot and ambient loop is the scalar equation's (docs/model.md).
TEST(OpenGLTerms, BatchAgreesWithTheScalarEquationForSpotLights) {
    Material m;
    m.emission = {0.05, 0.1, 0.0};
    Scene s;
    s.render.attenuation_limit = false;
    Light spot;
    spot.type = LightType::spot;
    spot.position = {0.5, 2, 2};
    spot.spot_direction = {-0.2, -1, -1};
    spot.spot_cutoff = 12;  // narrower than the unit sphere seen from the light
    spot.spot_exponent = 12;
    spot.ambient = {0.2, 0.1, 0.3};
    spot.attenuation = {0.2, 0.1, 0.05};
    Light sun;
    sun.type = LightType::directional;
    sun.ambient = {0.1, 0.1, 0.1};
    s.lights = {spot, sun};
    const ShadingContext ctx = prepare_shading(m, s);
    ShadingBatch batch;
    for (int i = 0; i < 200; ++i) {
        const float t = 0.0314159f * float(i), u = 0.0271f * float(i);
        const glm::vec3 p(std::sin(t) * std::cos(u), std::cos(t), std::sin(t) * std::sin(u));
        batch.push(p, p);
    }
    illuminate_batch(ctx, batch);
    int inside = 0;
    for (int i = 0; i < batch.count; ++i) {
        const glm::vec3 p(batch.px[i], batch.py[i], batch.pz[i]);
        const glm::vec3 expected = illuminate(ctx, p, p);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(batch.radiance(i)[c], expected[c], 2e-5f * (1.0f + expected[c])) << i;
        inside += light_terms(ctx, ctx.lights[0], p, p, view_direction(ctx, p)).spot > 0.0f;
    }
    EXPECT_GT(inside, 10);
    EXPECT_LT(inside, 190);
}

}  // namespace
}  // namespace shadelab
