// The renderer's fast path (span rasteriser, visibility pass, SoA shading
// batches, fast_pow) against a straightforward scalar renderer written here:
// every pixel centre of every triangle's bounding box tested with exact edge
// functions, and the equation of docs/model.md evaluated in double precision with std::pow.
// Every pixel of several scenes must agree within 1/255 after clamping.
#include "core/model/camera.h"
#include "core/model/mesh.h"
#include "core/render/raster.h"
#include "core/render/renderer.h"
#include "core/render/thread_pool.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

namespace shadelab {
namespace {

using D3 = glm::dvec3;

// The equation of docs/model.md, in doubles (any lights, both specular models and viewers).
D3 equation(const Material& m, const Scene& s, D3 p, D3 n) {
    n = glm::normalize(n);
    const D3 to_eye = s.camera.eye - p;
    const D3 v = s.render.viewer == Viewer::local && glm::length(to_eye) > 0 ? glm::normalize(to_eye)
                                                                             : glm::normalize(s.camera.eye - s.camera.target);
    D3 sum = s.ambient * m.ka;
    for (const Light& light : s.lights) {
        if (!light.enabled) continue;
        D3 l = -glm::normalize(light.direction);
        double f = 1.0;
        if (light.type == LightType::point) {
            const double d = glm::length(light.position - p);
            l = d > 0 ? (light.position - p) / d : n;
            const double denominator = light.attenuation.c1 + light.attenuation.c2 * d + light.attenuation.c3 * d * d;
            f = denominator > 0 ? std::min(1.0 / denominator, 1.0) : 1.0;
        }
        const double nl = glm::dot(n, l);
        if (nl <= 0) continue;
        double spec_cos;
        if (s.render.specular_model == SpecularModel::phong) {
            spec_cos = glm::dot(2.0 * nl * n - l, v);
        } else {
            const D3 h = l + v;
            spec_cos = glm::length(h) > 0 ? glm::dot(n, glm::normalize(h)) : 0.0;
        }
        const double spec = spec_cos > 0 ? std::pow(spec_cos, m.shininess) : 0.0;
        sum += f * light.intensity * (light.diffuse * m.kd * nl + light.specular * m.ks * spec);
    }
    return sum;
}

// A scalar renderer: the z-buffer over a per-pixel coverage test of each triangle.
struct Reference {
    std::vector<D3> radiance;
    std::vector<float> depth;
};

Reference reference_render(const Material& m, const Scene& scene, const Mesh& mesh) {
    const int width = scene.render.width, height = scene.render.height;
    Reference out{std::vector<D3>(std::size_t(width) * height, scene.render.background),
                  std::vector<float>(std::size_t(width) * height, 0.0f)};
    const Projection projection = make_projection(scene.camera, width, height);
    std::vector<D3> vertex_radiance;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        vertex_radiance.push_back(equation(m, scene, mesh.positions[v], mesh.normals[v]));
    for (std::size_t tri = 0; tri < mesh.triangle_count(); ++tri) {
        const std::uint32_t* index = &mesh.indices[3 * tri];
        const glm::vec4 clip[3] = {projection.to_clip(mesh.positions[index[0]]), projection.to_clip(mesh.positions[index[1]]),
                                   projection.to_clip(mesh.positions[index[2]])};
        std::vector<ScreenTriangle> pieces;
        setup_triangle(clip, std::uint32_t(tri), width, height, pieces);
        const D3 a = mesh.positions[index[0]], b = mesh.positions[index[1]], c = mesh.positions[index[2]];
        for (const ScreenTriangle& t : pieces) {
            for (int y = t.y_min; y <= t.y_max; ++y)
                for (int x = t.x_min; x <= t.x_max; ++x) {
                    // Exact edge functions at the pixel centre, top-left rule.
                    const std::int64_t px = std::int64_t(x) * kSubpixel + kSubpixel / 2, py = std::int64_t(y) * kSubpixel + kSubpixel / 2;
                    std::int64_t w[3];
                    for (int i = 0; i < 3; ++i) {
                        const int j = (i + 1) % 3, k = (i + 2) % 3;
                        const std::int64_t ea = t.y[j] - t.y[k], eb = t.x[k] - t.x[j];
                        const bool top_left = ea > 0 || (ea == 0 && eb > 0);
                        w[i] = ea * (px - t.x[j]) + eb * (py - t.y[j]) - (top_left ? 0 : 1);
                    }
                    if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
                    const double area = double(w[0]) + double(w[1]) + double(w[2]);
                    const D3 l(w[0] / area, w[1] / area, w[2] / area);
                    const double inv_w = l.x * t.inv_w[0] + l.y * t.inv_w[1] + l.z * t.inv_w[2];
                    float& depth = out.depth[std::size_t(y) * width + x];
                    if (!(float(inv_w) > depth)) continue;
                    depth = float(inv_w);
                    D3 weights = l;
                    if (scene.render.perspective_correct) weights = l * D3(t.inv_w[0], t.inv_w[1], t.inv_w[2]) / inv_w;
                    const D3 bary = weights.x * D3(t.source_bary[0]) + weights.y * D3(t.source_bary[1]) +
                                    weights.z * D3(t.source_bary[2]);
                    D3& pixel = out.radiance[std::size_t(y) * width + x];
                    if (scene.render.shading == Shading::flat) {
                        pixel = equation(m, scene, (a + b + c) / 3.0, glm::cross(b - a, c - a));
                    } else if (scene.render.shading == Shading::gouraud) {
                        pixel = bary.x * vertex_radiance[index[0]] + bary.y * vertex_radiance[index[1]] +
                                bary.z * vertex_radiance[index[2]];
                    } else {
                        const D3 p = bary.x * a + bary.y * b + bary.z * c;
                        const D3 n = bary.x * D3(mesh.normals[index[0]]) + bary.y * D3(mesh.normals[index[1]]) +
                                     bary.z * D3(mesh.normals[index[2]]);
                        pixel = equation(m, scene, p, n);
                    }
                }
        }
    }
    return out;
}

struct Case {
    const char* name;
    Scene scene;
    Material material;
    Mesh mesh;
};

std::vector<Case> cases() {
    std::vector<Case> all;
    const Mesh sphere = make_uv_sphere(48, 96);
    Scene base;
    base.render.width = base.render.height = 160;
    Light a, b, c, d;
    a.position = {3, 3, 4};
    b.position = {-2, 1, 3};
    b.attenuation = {0.5, 0.1, 0.05};
    b.diffuse = {1.5, 0.5, 0.2};
    c.position = {0.5, -2, 2};
    c.specular = {2, 2, 2};
    c.attenuation = {0, 0, 0.2};
    d.type = LightType::directional;
    d.direction = {-1, -0.5, -1};
    d.diffuse = {0.4, 0.4, 0.6};
    base.lights = {a, b, c, d};

    all.push_back({"default preset", Scene{}, Material{}, sphere});
    all.back().scene.render.width = all.back().scene.render.height = 200;
    all.push_back({"4 lights, phong", base, Material{}, sphere});
    Case blinn{"blinn-phong, infinite viewer, n = 1000", base, Material{}, sphere};
    blinn.scene.render.specular_model = SpecularModel::blinn_phong;
    blinn.scene.render.viewer = Viewer::infinite;
    blinn.material.shininess = 1000;
    all.push_back(blinn);
    Case gouraud{"gouraud", base, Material{}, make_uv_sphere(12, 24)};
    gouraud.scene.render.shading = Shading::gouraud;
    all.push_back(gouraud);
    Case flat{"flat", base, Material{}, make_uv_sphere(12, 24)};
    flat.scene.render.shading = Shading::flat;
    all.push_back(flat);
    Case torus{"torus, screen-space interpolation, n = 2", base, Material{}, make_torus(24, 48)};
    torus.scene.camera.eye = {0, 2.5, 2};
    torus.scene.render.perspective_correct = false;
    torus.scene.render.width = 191;
    torus.scene.render.height = 97;
    torus.material.shininess = 2;
    all.push_back(torus);
    Case cube{"cube, close eye", base, Material{}, make_cube()};
    cube.scene.camera.eye = {1.2, 1.1, 1.4};
    cube.scene.render.background = {0.1, 0.2, 0.3};
    all.push_back(cube);
    return all;
}

TEST(RendererFastPath, EveryPixelMatchesAScalarEvaluationOfTheEquation) {
    ThreadPool pool(2);
    double worst_overall = 0.0;
    for (const Case& c : cases()) {
        for (ThreadPool* p : {static_cast<ThreadPool*>(nullptr), &pool}) {
            Renderer renderer(p);
            const Image& image = renderer.render(c.material, c.scene, c.mesh);
            const Reference expected = reference_render(c.material, c.scene, c.mesh);
            double worst = 0.0;
            std::size_t covered = 0;
            for (std::size_t i = 0; i < image.pixels.size(); ++i) {
                // Same visibility: the same pixels covered, the same nearest surface.
                ASSERT_EQ(renderer.depth()[i] > 0.0f, expected.depth[i] > 0.0f) << c.name << " pixel " << i;
                ASSERT_NEAR(renderer.depth()[i], expected.depth[i], 1e-5f * expected.depth[i]) << c.name << " pixel " << i;
                covered += expected.depth[i] > 0.0f;
                for (int ch = 0; ch < 3; ++ch) {
                    const double got = std::clamp(double(image.pixels[i][ch]), 0.0, 1.0);
                    const double want = std::clamp(expected.radiance[i][ch], 0.0, 1.0);
                    worst = std::max(worst, std::abs(got - want));
                }
            }
            EXPECT_GT(covered, image.pixels.size() / 20) << c.name;
            EXPECT_LE(worst, 1.0 / 255.0) << c.name;
            worst_overall = std::max(worst_overall, worst);
            if (p) std::printf("%-45s max |fast - scalar| = %.2e (%.4f / 255)\n", c.name, worst, worst * 255.0);
        }
    }
    std::printf("all scenes: max |fast - scalar| = %.2e (%.4f / 255)\n", worst_overall, worst_overall * 255.0);
}

}  // namespace
}  // namespace shadelab
