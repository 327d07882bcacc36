// Each shading model's policy (core/render/flat_shading.h, gouraud_shading.h,
// phong_shading.h) against its definition in docs/model.md, evaluated with the scalar
// equation of core/shading/illumination.cpp rather than the renderer's batches: at
// sampled pixels, the visible triangle and its barycentrics (from the pixel inspector's
// geometry), then
//   flat:    I(centroid, face normal)
//   Gouraud: sum of b_k I(P_k, N_k) over the triangle's vertices
//   Phong:   I(sum of b_k P_k, normalize(sum of b_k N_k))
// over both specular models, both viewers, both interpolations and both light types.
#include "core/model/mesh.h"
#include "core/render/probe.h"
#include "core/render/renderer.h"
#include "core/shading/illumination.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace shadelab {
namespace {

glm::vec3 expected_radiance(const ShadingContext& ctx, Shading shading, const Mesh& mesh, std::uint32_t triangle,
                            glm::vec3 bary) {
    const std::uint32_t* vertex = &mesh.indices[3 * triangle];
    const glm::vec3 p[3] = {mesh.positions[vertex[0]], mesh.positions[vertex[1]], mesh.positions[vertex[2]]};
    const glm::vec3 n[3] = {mesh.normals[vertex[0]], mesh.normals[vertex[1]], mesh.normals[vertex[2]]};
    switch (shading) {
    case Shading::flat:
        return illuminate(ctx, (p[0] + p[1] + p[2]) / 3.0f, glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0])));
    case Shading::gouraud:
        return bary.x * illuminate(ctx, p[0], n[0]) + bary.y * illuminate(ctx, p[1], n[1]) +
               bary.z * illuminate(ctx, p[2], n[2]);
    case Shading::phong:
        break;
    }
    return illuminate(ctx, bary.x * p[0] + bary.y * p[1] + bary.z * p[2],
                      glm::normalize(bary.x * n[0] + bary.y * n[1] + bary.z * n[2]));
}

struct Variant {
    Shading shading;
    SpecularModel specular_model;
    Viewer viewer;
    bool perspective_correct;
};

class ShadingModels : public testing::TestWithParam<Variant> {};

TEST_P(ShadingModels, SampledPixelsMatchTheScalarEquation) {
    const Variant variant = GetParam();
    Scene scene;
    scene.render.width = 96;
    scene.render.height = 80;
    scene.render.shading = variant.shading;
    scene.render.specular_model = variant.specular_model;
    scene.render.viewer = variant.viewer;
    scene.render.perspective_correct = variant.perspective_correct;
    scene.camera.eye = {0.4, 0.5, 2.6};
    Light point;
    point.position = {2, 1.5, 3};
    point.attenuation = {1, 0.05, 0.01};
    Light directional;
    directional.type = LightType::directional;
    directional.direction = {0.5, -0.3, -1};
    directional.intensity = 0.6;
    scene.lights = {point, directional};
    scene.ambient = {0.1, 0.1, 0.1};
    Material material;
    material.shininess = 20;
    const Mesh mesh = make_torus(12, 24);
    const ShadingContext ctx = prepare_shading(material, scene);

    Renderer renderer;
    const Image& image = renderer.render(material, scene, mesh);
    int checked = 0;
    for (int y = 1; y < scene.render.height; y += 3)
        for (int x = 2; x < scene.render.width; x += 5) {
            const PixelProbe probe = probe_pixel(material, scene, mesh, x, y);
            if (!probe.hit) continue;
            const glm::vec3 want = expected_radiance(ctx, variant.shading, mesh, probe.triangle, probe.barycentric);
            const glm::vec3 got = image.at(x, y);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(got[c], want[c], 2e-4f * std::max(1.0f, want[c])) << x << "," << y << " channel " << c;
            ++checked;
        }
    EXPECT_GT(checked, 100);
}

INSTANTIATE_TEST_SUITE_P(
    AllModels, ShadingModels,
    testing::Values(Variant{Shading::flat, SpecularModel::phong, Viewer::local, true},
                    Variant{Shading::flat, SpecularModel::blinn_phong, Viewer::infinite, false},
                    Variant{Shading::gouraud, SpecularModel::phong, Viewer::local, true},
                    Variant{Shading::gouraud, SpecularModel::phong, Viewer::local, false},
                    Variant{Shading::gouraud, SpecularModel::blinn_phong, Viewer::infinite, true},
                    Variant{Shading::phong, SpecularModel::phong, Viewer::local, true},
                    Variant{Shading::phong, SpecularModel::phong, Viewer::local, false},
                    Variant{Shading::phong, SpecularModel::blinn_phong, Viewer::infinite, true},
                    Variant{Shading::phong, SpecularModel::blinn_phong, Viewer::local, false}));

}  // namespace
}  // namespace shadelab
