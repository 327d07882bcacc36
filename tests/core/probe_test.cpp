// The pixel inspector's breakdown: the visible surface and every term, as rendered.
#include "core/formats/mesh_source.h"
#include "core/render/probe.h"

#include "core/render/renderer.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

Scene small_scene(Shading shading) {
    Scene scene;
    scene.render.width = 48;
    scene.render.height = 40;
    scene.render.shading = shading;
    scene.mesh.stacks = 10;
    scene.mesh.slices = 16;
    return scene;
}

class ProbeMatchesRenderer : public testing::TestWithParam<Shading> {};

// At every pixel: the probe hits exactly where the renderer drew a surface,
// and its terms sum to the renderer's radiance there.
TEST_P(ProbeMatchesRenderer, AtEveryPixel) {
    const Scene scene = small_scene(GetParam());
    const Material material;
    const Mesh mesh = build_mesh(scene.mesh);
    Renderer renderer;
    const Image& image = renderer.render(material, scene, mesh);
    int hits = 0;
    for (int y = 0; y < scene.render.height; ++y)
        for (int x = 0; x < scene.render.width; ++x) {
            const PixelProbe p = probe_pixel(material, scene, mesh, x, y);
            const bool drawn = renderer.depth()[std::size_t(y) * scene.render.width + x] > 0.0f;
            ASSERT_EQ(p.hit, drawn) << x << "," << y;
            if (!p.hit) continue;
            ++hits;
            glm::vec3 sum = p.ambient;
            for (const LightContribution& c : p.lights) sum += c.diffuse + c.specular;
            for (int ch = 0; ch < 3; ++ch) {
                EXPECT_FLOAT_EQ(sum[ch], p.radiance[ch]);
                EXPECT_NEAR(p.radiance[ch], image.at(x, y)[ch], 1e-5f) << x << "," << y;
            }
        }
    EXPECT_GT(hits, 300);
}

INSTANTIATE_TEST_SUITE_P(Shadings, ProbeMatchesRenderer, testing::Values(Shading::flat, Shading::gouraud, Shading::phong));

// The centre of a sphere seen and lit head-on, by hand: P = N = V = L = R = (0,0,1),
// N.L = R.V = 1, d = 9 from a light at z = 10, f_att = 1 / (1 + 0.01 * 81).
TEST(Probe, HeadOnValuesByHand) {
    Scene scene = small_scene(Shading::phong);
    scene.render.width = scene.render.height = 201;  // odd: the centre pixel sits on the axis
    scene.mesh.stacks = 200;
    scene.mesh.slices = 400;
    Light light;
    light.position = {0, 0, 10};
    light.attenuation = {1, 0, 0.01};
    scene.lights = {light};
    scene.ambient = {0.1, 0.2, 0.3};
    Material material;
    material.ka = {0.5, 0.5, 0.5};
    material.kd = {0.4, 0.4, 0.4};
    material.ks = {0.2, 0.2, 0.2};
    const PixelProbe p = probe_pixel(material, scene, build_mesh(scene.mesh), 100, 100);
    ASSERT_TRUE(p.hit);
    const float tol = 2e-3f;
    EXPECT_NEAR(p.position.z, 1.0f, tol);
    EXPECT_NEAR(p.normal.z, 1.0f, tol);
    EXPECT_NEAR(p.view.z, 1.0f, tol);
    ASSERT_EQ(p.lights.size(), 1u);
    const LightTerms& t = p.lights[0].terms;
    EXPECT_NEAR(t.l.z, 1.0f, tol);
    EXPECT_NEAR(t.r_or_h.z, 1.0f, tol);
    EXPECT_NEAR(t.n_dot_l, 1.0f, tol);
    EXPECT_NEAR(t.spec_cos, 1.0f, tol);
    EXPECT_NEAR(t.distance, 9.0f, tol);
    const float f_att = 1.0f / 1.81f;
    EXPECT_NEAR(t.f_att, f_att, 1e-3f);
    EXPECT_NEAR(p.ambient.y, 0.2f * 0.5f, 1e-6f);
    EXPECT_NEAR(p.lights[0].diffuse.x, f_att * 0.4f, 2e-3f);
    EXPECT_NEAR(p.lights[0].specular.x, f_att * 0.2f, 2e-2f);  // (R.V)^51.2 is steep near 1
}

TEST(Probe, DisabledLightsAreSkippedAndIndicesNameTheSceneLight) {
    Scene scene = small_scene(Shading::phong);
    scene.lights[0].enabled = false;
    const PixelProbe p = probe_pixel(Material{}, scene, build_mesh(scene.mesh), 24, 20);
    ASSERT_TRUE(p.hit);
    ASSERT_EQ(p.lights.size(), 1u);
    EXPECT_EQ(p.lights[0].light, 1u);
}

TEST(Probe, OutsideTheImageIsAMiss) {
    const Scene scene = small_scene(Shading::phong);
    const Mesh mesh = build_mesh(scene.mesh);
    EXPECT_FALSE(probe_pixel(Material{}, scene, mesh, -1, 3).hit);
    EXPECT_FALSE(probe_pixel(Material{}, scene, mesh, 48, 3).hit);
    EXPECT_FALSE(probe_pixel(Material{}, scene, mesh, 0, 0).hit);  // a corner shows the background
}

}  // namespace
}  // namespace shadelab
