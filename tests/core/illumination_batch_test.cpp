// The batch evaluation of the equation (the renderer's fast path) against the
// scalar illuminate(), which the hand-computed tests of illumination_test.cpp check.
#include "core/shading/illumination_batch.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <random>

namespace shadelab {
namespace {

TEST(IlluminationBatch, AgreesWithTheScalarEquationForRandomScenes) {
    std::mt19937 random(5);
    std::uniform_real_distribution<double> unit(0, 1), wide(-4, 4);
    double worst = 0.0;
    for (int trial = 0; trial < 200; ++trial) {
        Material m;
        m.ka = {unit(random), unit(random), unit(random)};
        m.kd = {unit(random), unit(random), unit(random)};
        m.ks = {unit(random), unit(random), unit(random)};
        m.shininess = std::pow(10.0, 4 * unit(random));
        Scene scene;
        scene.render.specular_model = static_cast<SpecularModel>(trial % 2);
        scene.render.viewer = static_cast<Viewer>((trial / 2) % 2);
        scene.camera.eye = {wide(random), wide(random), wide(random) + 5};
        scene.lights.clear();
        for (int k = 0; k < 1 + trial % 6; ++k) {
            Light light;
            light.type = k % 3 == 2 ? LightType::directional : LightType::point;
            light.position = {wide(random), wide(random), wide(random)};
            light.direction = {wide(random), wide(random), wide(random)};
            light.diffuse = {2 * unit(random), unit(random), unit(random)};
            light.specular = {unit(random), 2 * unit(random), unit(random)};
            light.attenuation = {unit(random) * (k % 2), unit(random), unit(random) * 0.3};
            light.intensity = 0.5 + unit(random);
            scene.lights.push_back(light);
        }
        const ShadingContext ctx = prepare_shading(m, scene);
        const int count = 1 + trial % ShadingBatch::kCapacity;
        glm::vec3 p[ShadingBatch::kCapacity], n[ShadingBatch::kCapacity];
        for (int i = 0; i < count; ++i) {
            p[i] = glm::vec3(wide(random), wide(random), wide(random));
            n[i] = glm::normalize(glm::vec3(wide(random), wide(random), wide(random)));
            if (i == 0 && !scene.lights.empty()) p[i] = ctx.lights[0].position;  // a light exactly at the point
        }
        ShadingBatch batch;
        for (int i = 0; i < count; ++i) batch.push(p[i], n[i] * float(1 + i % 3));  // any length of N
        illuminate_batch(ctx, batch);
        for (int i = 0; i < batch.count; ++i) {
            const glm::vec3 expected = illuminate(ctx, p[i], n[i]);
            const glm::vec3 got = batch.radiance(i);
            for (int c = 0; c < 3; ++c) {
                const double error = std::abs(double(got[c]) - expected[c]) / (1.0 + std::abs(expected[c]));
                ASSERT_LT(error, 2e-5) << "trial " << trial << " point " << i << " channel " << c << ": " << got[c]
                                       << " vs " << expected[c];
                worst = std::max(worst, error);
            }
        }
    }
    std::printf("illuminate_batch vs illuminate: worst |difference| / (1 + |I|) = %.3g\n", worst);
}

TEST(IlluminationBatch, NoLightsIsAmbientOnly) {
    Scene scene;
    scene.lights.clear();
    scene.ambient = {0.5, 0.25, 1.0};
    Material m;
    const ShadingContext ctx = prepare_shading(m, scene);
    ShadingBatch batch;
    batch.push(glm::vec3(0), glm::vec3(0, 0, 1));
    illuminate_batch(ctx, batch);
    EXPECT_FLOAT_EQ(batch.r[0], float(0.5 * m.ka.r));
    EXPECT_FLOAT_EQ(batch.g[0], float(0.25 * m.ka.g));
    EXPECT_FLOAT_EQ(batch.b[0], float(1.0 * m.ka.b));
}

}  // namespace
}  // namespace shadelab
