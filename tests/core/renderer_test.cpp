// Rendered images checked against the equation evaluated independently here,
// in double precision, from the formulas of docs/model.md.
#include "core/model/mesh.h"
#include "core/render/renderer.h"

#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#include <cmath>
#include <random>
#include <set>
#include <tuple>

namespace shadelab {
namespace {

using D3 = glm::dvec3;

// The equation of docs/model.md, written out again in doubles for one point light or
// directional light, local viewer, Phong specular.
D3 reference_radiance(const Material& m, const Scene& s, D3 p, D3 n) {
    n = glm::normalize(n);
    const D3 v = glm::normalize(s.camera.eye - p);
    D3 sum = s.ambient * m.ka;
    for (const Light& light : s.lights) {
        D3 l;
        double f = 1.0;
        if (light.type == LightType::directional) {
            l = -glm::normalize(light.direction);
        } else {
            const double d = glm::length(light.position - p);
            l = (light.position - p) / d;
            const Attenuation& a = light.attenuation;
            const double denominator = a.c1 + a.c2 * d + a.c3 * d * d;
            f = denominator > 0 ? std::min(1.0 / denominator, 1.0) : 1.0;
        }
        const double nl = glm::dot(n, l);
        if (nl <= 0) continue;
        const D3 r = 2.0 * nl * n - l;
        const double spec = s.render.specular_model == SpecularModel::phong
                                ? std::pow(std::max(glm::dot(r, v), 0.0), m.shininess)
                                : std::pow(std::max(glm::dot(n, glm::normalize(l + v)), 0.0), m.shininess);
        sum += f * light.intensity * (light.diffuse * m.kd * nl + light.specular * m.ks * spec);
    }
    return sum;
}

Scene small_scene(int size) {
    Scene scene;
    scene.render.width = scene.render.height = size;
    return scene;
}

TEST(Renderer, CentrePixelOfASphereLitHeadOnMatchesTheEquation) {
    Scene scene = small_scene(101);  // odd, so the centre pixel's centre is on the view axis
    scene.ambient = {0.2, 0.3, 0.1};
    Light light;
    light.position = {2, 2, 4};
    light.attenuation = {0.8, 0.05, 0.01};
    scene.lights = {light};
    Material m;
    m.shininess = 20;
    const Mesh mesh = make_uv_sphere(48, 96);
    for (Shading shading : {Shading::phong, Shading::gouraud}) {
        scene.render.shading = shading;
        Renderer renderer;
        const Image& image = renderer.render(m, scene, mesh);
        // The ray through the centre pixel meets the sphere at (0,0,1), a vertex of the
        // 48x96 sphere (theta = pi/2, phi = 0), where the normal is exactly +z.
        const D3 expected = glm::clamp(reference_radiance(m, scene, {0, 0, 1}, {0, 0, 1}), 0.0, 1.0);
        const glm::vec3 got = image.at(50, 50);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1.0 / 255.0) << "channel " << c;
    }
}

TEST(Renderer, PhongShadingMatchesTheEquationAtEveryPixelOfAPlane) {
    // On a plane every interpolated position and normal is exact, so each pixel's
    // radiance must be the equation at the point where its ray meets the plane.
    Scene scene = small_scene(64);
    scene.camera.eye = {0, 0, 3};
    Light light;
    light.position = {0.3, 0.2, 1};
    light.attenuation = {0.5, 0.2, 0.1};
    scene.lights = {light};
    Material m;
    m.shininess = 30;
    const Mesh mesh = make_plane(3, 3);
    Renderer renderer;
    const Image& image = renderer.render(m, scene, mesh);
    const double tan_half = std::tan(glm::radians(scene.camera.fov_y) / 2);
    int checked = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const double ndc_x = (x + 0.5) / 32 - 1, ndc_y = 1 - (y + 0.5) / 32;
            const D3 p(ndc_x * tan_half * 3, ndc_y * tan_half * 3, 0);  // ray from (0,0,3) to z = 0
            if (std::abs(p.x) > 0.99 || std::abs(p.y) > 0.99) continue;
            const D3 expected = reference_radiance(m, scene, p, {0, 0, 1});
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(image.at(x, y)[c], expected[c], 2e-3) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 2000);
}

TEST(Renderer, FlatShadingGivesOneColourPerTriangle) {
    Scene scene = small_scene(96);
    scene.render.shading = Shading::flat;
    Material m;
    const Mesh mesh = make_uv_sphere(6, 8);
    // Each face's colour: the equation at its centroid with its face normal.
    std::vector<D3> face_colours;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const D3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                 c = mesh.positions[mesh.indices[3 * t + 2]];
        face_colours.push_back(reference_radiance(m, scene, (a + b + c) / 3.0, glm::cross(b - a, c - a)));
    }
    Renderer renderer;
    const Image& image = renderer.render(m, scene, mesh);
    std::set<std::tuple<float, float, float>> distinct;
    for (const glm::vec3& p : image.pixels) {
        if (p == glm::vec3(0.0f)) continue;  // background
        distinct.insert({p.r, p.g, p.b});
        double best = 1e9;
        for (const D3& f : face_colours) best = std::min(best, glm::length(D3(p) - f));
        ASSERT_LT(best, 1e-4);
    }
    EXPECT_LE(distinct.size(), mesh.triangle_count());
    EXPECT_GT(distinct.size(), 10u);
}

TEST(Renderer, GouraudMissesTheHighlightInTheMiddleOfABigPolygonThatPhongShows) {
    // Gouraud shading's known weakness (docs/model.md): a light right in front of the middle of a large quad made
    // of two triangles, and a tight highlight that no vertex sees.
    Scene scene = small_scene(65);
    scene.camera.eye = {0, 0, 3};
    Light light;
    light.position = {0, 0, 2};
    scene.lights = {light};
    scene.ambient = {0, 0, 0};
    Material m;
    m.kd = {0.1, 0.1, 0.1};
    m.ks = {1, 1, 1};
    m.shininess = 100;
    const Mesh quad = make_plane(1, 1);
    Renderer renderer;
    scene.render.shading = Shading::phong;
    const float phong_centre = renderer.render(m, scene, quad).at(32, 32).g;
    scene.render.shading = Shading::gouraud;
    const float gouraud_centre = renderer.render(m, scene, quad).at(32, 32).g;
    EXPECT_GT(phong_centre, 0.9f);
    EXPECT_LT(gouraud_centre, 0.1f);
}

TEST(Renderer, ZBufferKeepsTheNearerOfTwoOverlappingObjects) {
    // A small bright square at z = 0.5 in front of a large dark one at z = -0.5,
    // in both drawing orders.
    Mesh near_quad = make_plane(1, 1), far_quad = make_plane(1, 1);
    for (auto& p : near_quad.positions) p = p * 0.5f + glm::vec3(0, 0, 0.5f);
    for (auto& p : far_quad.positions) p = p * 1.5f + glm::vec3(0, 0, -0.5f);
    for (auto& n : far_quad.normals) n = {0, 1, 0};  // N.L = 0: ambient only
    const auto combine = [](const Mesh& a, const Mesh& b) {
        Mesh m = a;
        const auto offset = static_cast<std::uint32_t>(a.positions.size());
        m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
        m.normals.insert(m.normals.end(), b.normals.begin(), b.normals.end());
        for (std::uint32_t i : b.indices) m.indices.push_back(i + offset);
        return m;
    };
    Scene scene = small_scene(41);
    Light light;
    light.type = LightType::directional;
    light.direction = {0, 0, -1};
    scene.lights = {light};
    Material m;
    for (const Mesh& mesh : {combine(near_quad, far_quad), combine(far_quad, near_quad)}) {
        Renderer renderer;
        const Image& image = renderer.render(m, scene, mesh);
        const D3 lit = reference_radiance(m, scene, {0, 0, 0.5}, {0, 0, 1});
        EXPECT_NEAR(image.at(20, 20).r, lit.r, 1e-4);
        EXPECT_NEAR(renderer.depth()[20 * 41 + 20], 1.0f / 3.5f, 1e-5f);  // w = 4 - 0.5
        // Near a corner of the image only the far square is there.
        EXPECT_NEAR(image.at(8, 8).r, scene.ambient.r * m.ka.r, 1e-5);
    }
}

TEST(Renderer, BackFacesAreCulled) {
    Mesh quad = make_plane(1, 1);
    for (std::size_t t = 0; t < quad.indices.size(); t += 3) std::swap(quad.indices[t + 1], quad.indices[t + 2]);
    Scene scene = small_scene(16);
    Renderer renderer;
    for (const glm::vec3& p : renderer.render(Material{}, scene, quad).pixels) EXPECT_EQ(p, glm::vec3(0.0f));
}

TEST(Renderer, OverflowClampAndNormalize) {
    Image radiance(3, 1);
    radiance.pixels = {{2, 1, 0.5f}, {0.25f, 0, 4}, {0, 0, 0}};
    const Image clamped = apply_overflow(radiance, Overflow::clamp);
    EXPECT_EQ(clamped.pixels[0], glm::vec3(1, 1, 0.5f));
    EXPECT_EQ(clamped.pixels[1], glm::vec3(0.25f, 0, 1));
    const Image normalized = apply_overflow(radiance, Overflow::normalize);  // largest channel: 4
    EXPECT_EQ(normalized.pixels[0], glm::vec3(0.5f, 0.25f, 0.125f));
    EXPECT_EQ(normalized.pixels[1], glm::vec3(0.0625f, 0, 1));
    EXPECT_EQ(normalized.pixels[2], glm::vec3(0.0f));
}

TEST(Renderer, OverflowInPlaceGivesTheSameValues) {
    Image clamped(3, 1), normalized(3, 1);
    clamped.pixels = normalized.pixels = {{2, 1, 0.5f}, {0.25f, 0, 4}, {0, 0, 0}};
    apply_overflow_in_place(clamped, Overflow::clamp);
    EXPECT_EQ(clamped.pixels[0], glm::vec3(1, 1, 0.5f));
    EXPECT_EQ(clamped.pixels[1], glm::vec3(0.25f, 0, 1));
    apply_overflow_in_place(normalized, Overflow::normalize);  // largest channel: 4
    EXPECT_EQ(normalized.pixels[0], glm::vec3(0.5f, 0.25f, 0.125f));
    EXPECT_EQ(normalized.pixels[1], glm::vec3(0.0625f, 0, 1));
}

TEST(Renderer, TakenImageIsTheRenderAndTheNextRenderStillWorks) {
    const Scene scene = small_scene(16);
    const Mesh sphere = make_uv_sphere(12, 24);
    Renderer renderer;
    const Image copy = renderer.render(Material{}, scene, sphere);
    const Image taken = renderer.take_image();
    EXPECT_EQ(taken.width, 16);
    EXPECT_EQ(taken.pixels, copy.pixels);
    EXPECT_EQ(renderer.render(Material{}, scene, sphere).pixels, copy.pixels);  // a new image of the same size
}

TEST(Renderer, ASmallerFrameKeepsTheLargerBuffersAndGivesTheSameImage) {
    const Mesh sphere = make_uv_sphere(12, 24);
    Renderer renderer, fresh;
    renderer.render(Material{}, small_scene(64), sphere);
    const Image& small = renderer.render(Material{}, small_scene(16), sphere);
    EXPECT_EQ(small.width, 16);
    EXPECT_EQ(small.pixels.size(), 256u);
    EXPECT_GE(small.pixels.capacity(), 64u * 64u) << "the 64 x 64 buffer is kept, not given back";
    EXPECT_EQ(small.pixels, fresh.render(Material{}, small_scene(16), sphere).pixels);
    EXPECT_EQ(renderer.depth(), fresh.depth());
    EXPECT_EQ(renderer.render(Material{}, small_scene(64), sphere).pixels, fresh.render(Material{}, small_scene(64), sphere).pixels);
}

TEST(Renderer, DisplayValueIsRound255I) {
    EXPECT_EQ(to_display_byte(0.0f), 0);
    EXPECT_EQ(to_display_byte(1.0f), 255);
    EXPECT_EQ(to_display_byte(0.5f), 128);  // 127.5 rounds up
    EXPECT_EQ(to_display_byte(0.2f), 51);
    EXPECT_EQ(to_display_byte(std::nanf("")), 0);
}

TEST(Renderer, NoNaNForRandomValidInputs) {
    std::mt19937 random(1234);
    std::uniform_real_distribution<double> unit(0, 1), wide(-5, 5);
    const Mesh meshes[] = {make_uv_sphere(8, 12), make_cube(), make_torus(6, 10), make_plane(2, 2)};
    Renderer renderer;
    for (int trial = 0; trial < 60; ++trial) {
        Material m;
        m.ka = {unit(random), unit(random), unit(random)};
        m.kd = {unit(random), unit(random), unit(random)};
        m.ks = {unit(random), unit(random), unit(random)};
        m.shininess = std::pow(10.0, 6 * unit(random));
        Scene scene = small_scene(24);
        scene.camera.eye = {wide(random), wide(random), wide(random)};
        scene.render.shading = static_cast<Shading>(trial % 3);
        scene.render.specular_model = static_cast<SpecularModel>(trial % 2);
        scene.render.viewer = static_cast<Viewer>((trial / 2) % 2);
        scene.render.perspective_correct = trial % 5 != 0;
        for (Light& l : scene.lights) {
            l.position = {wide(random), wide(random), wide(random)};
            l.attenuation = {unit(random) * (trial % 4), unit(random), unit(random)};
        }
        const Image& image = renderer.render(m, scene, meshes[trial % 4]);
        for (const glm::vec3& p : image.pixels)
            ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && p.r >= 0) << trial;
    }
}

TEST(Renderer, EyeInsideTheSphereIsClippedNotGarbage) {
    Scene scene = small_scene(32);
    scene.camera.eye = {0, 0, 0.5};
    Mesh inside = make_uv_sphere(12, 24);
    for (std::size_t t = 0; t < inside.indices.size(); t += 3) std::swap(inside.indices[t + 1], inside.indices[t + 2]);
    for (auto& n : inside.normals) n = -n;
    Renderer renderer;
    const Image& image = renderer.render(Material{}, scene, inside);
    for (const glm::vec3& p : image.pixels) ASSERT_TRUE(std::isfinite(p.r) && p != glm::vec3(0.0f));  // every pixel sees the wall
}

}  // namespace
}  // namespace shadelab
