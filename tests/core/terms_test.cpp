// The terms as images (core/render/terms.h): the sums that define the combined image, the
// agreement with Renderer::render, and values by hand from docs/model.md's equations.
#include "core/formats/mesh_source.h"
#include "core/render/memory_budget.h"
#include "core/render/renderer.h"
#include "core/render/terms.h"
#include "core/render/thread_pool.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <tuple>

namespace shadelab {
namespace {

TermRequest request_of(std::initializer_list<const char*> names) {
    TermRequest request;
    for (const char* name : names) {
        const std::optional<TermSpec> spec = parse_term(name);
        EXPECT_TRUE(spec) << name;
        if (spec) request.terms.push_back(*spec);
    }
    return request;
}

const TermImage& image_named(const TermRender& r, const std::string& name) {
    for (const TermImage& image : r.terms)
        if (image.name == name) return image;
    ADD_FAILURE() << "no term image " << name;
    return r.terms.front();
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A scene with every term non-zero: emission, global and per-light ambient, a light of the
// parameter's type and a second, point light; a background that is not black.
Scene rich_scene(Shading shading, LightType type, SpecularModel specular) {
    Scene scene;
    scene.render.width = 64;
    scene.render.height = 56;
    scene.render.shading = shading;
    scene.render.specular_model = specular;
    scene.render.background = {0.1, 0.2, 0.3};
    scene.mesh.stacks = 12;
    scene.mesh.slices = 20;
    scene.ambient = {0.2, 0.15, 0.1};
    Light first;
    first.type = type;
    first.position = {1.5, 2, 3};
    first.direction = {-1, -1, -1};
    first.spot_direction = {-0.4, -0.5, -0.75};
    first.spot_cutoff = type == LightType::spot ? 30.0 : kSpotCutoffOff;
    first.spot_exponent = 4;
    first.ambient = {0.3, 0.2, 0.1};
    first.attenuation = {1, 0.05, 0.02};
    Light second;
    second.position = {-3, 1, 2};
    second.diffuse = {0.5, 0.7, 0.9};
    second.ambient = {0.05, 0.1, 0.05};
    scene.lights = {first, second};
    return scene;
}

Material rich_material() {
    Material m;
    m.emission = {0.05, 0.02, 0.0};
    m.shininess = 20;
    return m;
}

using Case = std::tuple<Shading, LightType, SpecularModel>;
class TermSums : public testing::TestWithParam<Case> {};

// combined = ((emission + ambient) + diffuse) + specular bit for bit; agrees with
// Renderer::render; the lights alone plus La ka plus ke give it too; background: terms 0.
TEST_P(TermSums, AddUpToTheCombinedAndTheRender) {
    const auto [shading, type, specular] = GetParam();
    const Scene scene = rich_scene(shading, type, specular);
    const Material material = rich_material();
    const Mesh mesh = build_mesh(scene.mesh);
    Renderer renderer;
    const Image rendered = renderer.render(material, scene, mesh);
    const std::vector<float> rendered_depth = renderer.depth();
    const TermRender r = render_terms(renderer, material, scene, mesh,
                                      request_of({"emission", "ambient", "diffuse", "specular", "global_ambient", "light0", "light1"}));
    ASSERT_EQ(r.width, 64);
    ASSERT_EQ(r.height, 56);
    ASSERT_EQ(r.terms.size(), 7u);
    const TermImage &e = r.terms[0], &a = r.terms[1], &d = r.terms[2], &s = r.terms[3], &g = r.terms[4], &l0 = r.terms[5],
                    &l1 = r.terms[6];
    int covered = 0;
    float worst = 0.0f;
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const std::size_t k = std::size_t(y) * r.width + x;
            ASSERT_EQ(r.covered[k] == 1, rendered_depth[k] > 0.0f) << x << "," << y;
            for (int c = 0; c < 3; ++c) {
                const float combined = r.combined.at(x, y)[c];
                if (!r.covered[k]) {
                    EXPECT_EQ(combined, float(scene.render.background[c]));
                    for (const TermImage& t : r.terms) EXPECT_EQ(t.at(x, y, c, r.width), 0.0f) << t.name;
                    continue;
                }
                const float sum = ((e.at(x, y, c, r.width) + a.at(x, y, c, r.width)) + d.at(x, y, c, r.width)) + s.at(x, y, c, r.width);
                ASSERT_TRUE(same_bits(sum, combined)) << x << "," << y << " " << sum << " " << combined;
                const float expected = rendered.at(x, y)[c];
                EXPECT_NEAR(combined, expected, 1e-5f * std::fabs(expected) + 1e-6f) << x << "," << y;
                worst = std::max(worst, std::fabs(combined - expected) / std::max(std::fabs(expected), 1e-6f));
                const float by_light =
                    e.at(x, y, c, r.width) + g.at(x, y, c, r.width) + l0.at(x, y, c, r.width) + l1.at(x, y, c, r.width);
                EXPECT_NEAR(by_light, combined, 1e-5f * std::fabs(combined) + 1e-6f) << x << "," << y;
            }
            covered += r.covered[k];
        }
    EXPECT_GT(covered, 800);
    RecordProperty("worst_relative_difference", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(ModelsAndLights, TermSums,
                         testing::Combine(testing::Values(Shading::flat, Shading::gouraud, Shading::phong),
                                          testing::Values(LightType::point, LightType::directional, LightType::spot),
                                          testing::Values(SpecularModel::phong, SpecularModel::blinn_phong)));

TEST(TermSums, TwoSidedOpenMesh) {
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        Scene scene = rich_scene(shading, LightType::spot, SpecularModel::blinn_phong);
        scene.mesh.shape = MeshShape::plane;
        scene.mesh.stacks = scene.mesh.slices = 4;
        scene.camera.eye = {0.5, -0.5, -4};  // sees the plane's back
        scene.render.two_sided = true;
        scene.lights[0].position = {0.5, 0.5, -3};
        scene.lights[0].spot_direction = {0, 0, 1};
        scene.lights[0].spot_cutoff = 90;  // the whole plane inside the cone
        const Material material = rich_material();
        const Mesh mesh = build_mesh(scene.mesh);
        Renderer renderer;
        const Image rendered = renderer.render(material, scene, mesh);
        const TermRender r = render_terms(renderer, material, scene, mesh, request_of({"diffuse"}));
        int covered = 0;
        for (std::size_t k = 0; k < r.covered.size(); ++k) {
            if (!r.covered[k]) continue;
            ++covered;
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(r.combined.pixels[k][c], rendered.pixels[k][c], 1e-5f * std::fabs(rendered.pixels[k][c]) + 1e-6f);
            EXPECT_GT(r.terms[0].pixels[3 * k], 0.0f);  // lit from behind: the flipped normal faces the light
        }
        EXPECT_GT(covered, 500) << int(shading);
    }
}

// The centre of a unit sphere seen head-on: P = N = V = (0,0,1). A directional light
// travelling along -z gives L = (0,0,1), N.L = 1, R = N, R.V = 1, f_att = spot = 1, so
// diffuse = Ld kd, specular = Ls ks, ambient = La ka + La,i ka (docs/model.md).
TEST(TermsByHand, DirectionalLightAtTheSphereCentre) {
    Scene scene;
    scene.render.width = scene.render.height = 201;  // odd: the centre pixel sits on the axis
    scene.render.shading = Shading::phong;
    scene.mesh.stacks = 200;
    scene.mesh.slices = 400;
    scene.ambient = {0.1, 0.2, 0.3};
    Light light;
    light.type = LightType::directional;
    light.direction = {0, 0, -1};
    light.ambient = {0.4, 0.4, 0.4};
    light.diffuse = {1.0, 0.5, 0.25};
    light.specular = {1, 1, 1};
    scene.lights = {light};
    Material material;
    material.ka = {0.5, 0.5, 0.5};
    material.kd = {0.4, 0.6, 0.8};
    material.ks = {0.2, 0.2, 0.2};
    material.emission = {0.01, 0.02, 0.03};
    material.shininess = 10;
    Renderer renderer;
    const TermRender r = render_terms(renderer, material, scene, build_mesh(scene.mesh),
                                      request_of({"emission", "ambient", "diffuse", "specular", "n_dot_l0", "spec_cos0", "f_att0",
                                                  "spot0", "normal", "light0"}));
    const int w = r.width, x = 100, y = 100;
    ASSERT_TRUE(r.covered[std::size_t(y) * w + x]);
    const float tol = 2e-3f;
    const float ka = 0.5f, kd[3] = {0.4f, 0.6f, 0.8f}, ld[3] = {1.0f, 0.5f, 0.25f}, la[3] = {0.1f, 0.2f, 0.3f};
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(image_named(r, "emission").at(x, y, c, w), 0.01f * (c + 1), 1e-7f);
        EXPECT_NEAR(image_named(r, "ambient").at(x, y, c, w), la[c] * ka + 0.4f * ka, 1e-6f);
        EXPECT_NEAR(image_named(r, "diffuse").at(x, y, c, w), ld[c] * kd[c], tol);
        EXPECT_NEAR(image_named(r, "specular").at(x, y, c, w), 0.2f, 0.2f * 10 * tol);  // (R.V)^10 near 1
        EXPECT_NEAR(image_named(r, "light0").at(x, y, c, w), 0.4f * ka + ld[c] * kd[c] + 0.2f, 0.2f * 10 * tol + tol);
    }
    EXPECT_NEAR(image_named(r, "n_dot_l0").at(x, y, 0, w), 1.0f, tol);
    EXPECT_NEAR(image_named(r, "spec_cos0").at(x, y, 0, w), 1.0f, tol);
    EXPECT_EQ(image_named(r, "f_att0").at(x, y, 0, w), 1.0f);
    EXPECT_EQ(image_named(r, "spot0").at(x, y, 0, w), 1.0f);
    EXPECT_NEAR(image_named(r, "normal").at(x, y, 2, w), 1.0f, tol);
    EXPECT_NEAR(image_named(r, "normal").at(x, y, 0, w), 0.0f, tol);
    // A corner shows the background: every term 0.
    EXPECT_EQ(image_named(r, "n_dot_l0").at(0, 0, 0, w), 0.0f);
    EXPECT_EQ(image_named(r, "f_att0").at(0, 0, 0, w), 0.0f);
}

// A spot light on the axis at z = 10 whose cone axis leans 20 degrees from -z: at the
// sphere's centre (d = 9), -L.D = cos 20, spot = cos(20)^2, f_att = 1 / (1 + 0.01 * 81).
TEST(TermsByHand, SpotLightAtTheSphereCentre) {
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        Scene scene;
        scene.render.width = scene.render.height = 201;
        scene.render.shading = shading;
        scene.mesh.stacks = 200;
        scene.mesh.slices = 400;
        scene.ambient = {0, 0, 0};
        Light light;
        light.type = LightType::spot;
        light.position = {0, 0, 10};
        const double angle = 20.0 * M_PI / 180.0;
        light.spot_direction = {0, std::sin(angle), -std::cos(angle)};
        light.spot_cutoff = 45;
        light.spot_exponent = 2;
        light.attenuation = {1, 0, 0.01};
        light.ambient = {1, 1, 1};
        scene.lights = {light};
        Material material;
        material.ka = {0.5, 0.5, 0.5};
        material.kd = {0.4, 0.4, 0.4};
        Renderer renderer;
        const TermRender r =
            render_terms(renderer, material, scene, build_mesh(scene.mesh), request_of({"ambient", "diffuse", "f_att0", "spot0"}));
        const int w = r.width, x = 100, y = 100;
        const float f_att = 1.0f / 1.81f, spot = float(std::cos(angle) * std::cos(angle));
        const float tol = 3e-3f;
        EXPECT_NEAR(image_named(r, "f_att0").at(x, y, 0, w), f_att, tol) << int(shading);
        EXPECT_NEAR(image_named(r, "spot0").at(x, y, 0, w), spot, tol) << int(shading);
        EXPECT_NEAR(image_named(r, "ambient").at(x, y, 1, w), f_att * spot * 0.5f, tol) << int(shading);
        EXPECT_NEAR(image_named(r, "diffuse").at(x, y, 1, w), f_att * spot * 0.4f, tol) << int(shading);
    }
}

// The square [-1,1]^2 facing +z as two triangles, a point light at height h above its
// centre. N.L at a point (x, y, 0) is h / sqrt(x^2 + y^2 + h^2). Flat: at the faces'
// centroids (+-1/3, -+1/3): h / sqrt(2/9 + h^2) everywhere. Gouraud: the same value
// h / sqrt(2 + h^2) at the four corners, so that everywhere. Phong: per pixel, at pixel
// (53, 53) of 101 (3 pixels off the axis both ways) the point x = -y = 3 / 50.5 * 4 tan(17.5
// degrees), seen from the default camera at z = 4 with a 35 degree field of view.
TEST(TermsByHand, EachShadingModelsRuleOnAPlane) {
    const float h = 1.0f;
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        Scene scene;
        scene.render.width = scene.render.height = 101;
        scene.render.shading = shading;
        scene.mesh.shape = MeshShape::plane;
        scene.mesh.stacks = scene.mesh.slices = 1;
        Light light;
        light.position = {0, 0, h};
        scene.lights = {light};
        Renderer renderer;
        const TermRender r = render_terms(renderer, Material{}, scene, build_mesh(scene.mesh), request_of({"n_dot_l0"}));
        const float expected = shading == Shading::flat      ? h / std::sqrt(2.0f / 9.0f + h * h)
                               : shading == Shading::gouraud ? h / std::sqrt(2.0f + h * h)
                                                             : h / std::sqrt(2 * std::pow(3.0f / 50.5f * 4.0f * std::tan(17.5f * float(M_PI) / 180.0f), 2.0f) + h * h);
        EXPECT_NEAR(r.terms[0].at(53, 53, 0, r.width), expected, 2e-3f) << int(shading);
        EXPECT_NEAR(r.terms[0].at(47, 53, 0, r.width), expected, 2e-3f) << int(shading);
        if (shading != Shading::phong) {
            int covered = 0;
            for (std::size_t k = 0; k < r.covered.size(); ++k)
                if (r.covered[k]) {
                    ++covered;
                    EXPECT_NEAR(r.terms[0].pixels[k], expected, 1e-5f);
                }
            EXPECT_GT(covered, 1000);
        }
    }
}

// On threads, each pixel's terms are the same floats as on one thread.
TEST(TermThreads, ThePoolChangesNoBit) {
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        const Scene scene = rich_scene(shading, LightType::spot, SpecularModel::phong);
        const Mesh mesh = build_mesh(scene.mesh);
        const TermRequest request = request_of({"diffuse", "specular", "n_dot_l1", "normal"});
        Renderer alone;
        ThreadPool pool(3);
        Renderer threaded(&pool);
        const TermRender a = render_terms(alone, rich_material(), scene, mesh, request);
        const TermRender b = render_terms(threaded, rich_material(), scene, mesh, request);
        EXPECT_EQ(a.covered, b.covered);
        EXPECT_TRUE(std::memcmp(a.combined.pixels.data(), b.combined.pixels.data(), a.combined.pixels.size() * sizeof(glm::vec3)) == 0);
        for (std::size_t i = 0; i < a.terms.size(); ++i) EXPECT_EQ(a.terms[i].pixels, b.terms[i].pixels) << a.terms[i].name;
    }
}

TEST(TermNames, RoundTripAndRejects) {
    for (const char* name : {"emission", "ambient", "diffuse", "specular", "global_ambient", "normal", "light0", "light12",
                             "n_dot_l3", "spec_cos0", "f_att1", "spot2"}) {
        const std::optional<TermSpec> spec = parse_term(name);
        ASSERT_TRUE(spec) << name;
        EXPECT_EQ(term_name(*spec), name);
    }
    EXPECT_EQ(parse_term("spot2")->kind, TermKind::spot);
    EXPECT_EQ(parse_term("spot2")->light, 2u);
    for (const char* bad : {"", "light", "light01", "lightx", "Diffuse", "diffuse0", "n_dot_l-1", "combined"})
        EXPECT_FALSE(parse_term(bad)) << bad;
    EXPECT_EQ(term_channels(TermKind::f_att), 1);
    EXPECT_EQ(term_channels(TermKind::normal), 3);
    EXPECT_EQ(term_channels(TermKind::light), 3);
}

TEST(TermRequests, ALightOutOfRangeIsAnErrorNamingTheTerm) {
    Scene scene;
    scene.render.width = scene.render.height = 8;
    Renderer renderer;
    const Mesh mesh = build_mesh(scene.mesh);
    try {
        render_terms(renderer, Material{}, scene, mesh, request_of({"spot5"}));
        FAIL() << "no error";
    } catch (const TermRequestError& e) {
        EXPECT_NE(std::string(e.what()).find("spot5"), std::string::npos) << e.what();
    }
}

TEST(TermRequests, ADisabledLightsImagesAreZero) {
    Scene scene = rich_scene(Shading::phong, LightType::point, SpecularModel::phong);
    scene.lights[0].enabled = false;
    Renderer renderer;
    const TermRender r =
        render_terms(renderer, rich_material(), scene, build_mesh(scene.mesh), request_of({"light0", "f_att0", "light1"}));
    float light1 = 0.0f;
    for (std::size_t k = 0; k < r.covered.size(); ++k) {
        EXPECT_EQ(r.terms[0].pixels[3 * k], 0.0f);
        EXPECT_EQ(r.terms[1].pixels[k], 0.0f);
        light1 = std::max(light1, r.terms[2].pixels[3 * k + 1]);
    }
    EXPECT_GT(light1, 0.1f);
}

// The estimate counts the images before they exist: at least what the result holds.
TEST(TermMemory, TheEstimateCountsTheTermImages) {
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        Scene scene = rich_scene(shading, LightType::spot, SpecularModel::phong);
        const TermRequest request = request_of({"ambient", "diffuse", "light1", "n_dot_l0", "normal"});
        const RenderMemory plain = estimate_render_memory(scene, 1);
        const RenderMemory with_terms = estimate_term_render_memory(scene, request, 1);
        EXPECT_EQ(with_terms.total(), plain.total() + with_terms.terms);
        Renderer renderer;
        const TermRender r = render_terms(renderer, rich_material(), scene, build_mesh(scene.mesh), request);
        std::uint64_t held = r.combined.pixels.capacity() * sizeof(glm::vec3) + r.covered.capacity();
        for (const TermImage& t : r.terms) held += t.pixels.capacity() * sizeof(float);
        // Four RGB images, one scalar, the combined RGB and the coverage: 4 (4*3+1+3) + 1 bytes a pixel.
        EXPECT_EQ(held, std::uint64_t(64 * 56) * 65);
        EXPECT_GE(with_terms.terms, held + std::uint64_t(64 * 56) * 4 * 6);  // and the visibility results
        EXPECT_LE(renderer.allocated_bytes(), with_terms.total());
    }
}

}  // namespace
}  // namespace shadelab
