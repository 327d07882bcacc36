// The model's laws over many random valid scenes, and the named extreme cases:
// no input in the valid ranges may produce NaN, Inf or values outside [0,1].
#include "core/shading/illumination.h"
#include "core/model/mesh.h"
#include "core/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace shadelab {
namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b); }

void expect_displayable(const Image& radiance, const char* what) {
    for (const glm::vec3& p : radiance.pixels) ASSERT_TRUE(finite(p) && p.r >= 0 && p.g >= 0 && p.b >= 0) << what;
    for (Overflow overflow : {Overflow::clamp, Overflow::normalize})
        for (const glm::vec3& p : apply_overflow(radiance, overflow).pixels)
            ASSERT_TRUE(p.r >= 0 && p.r <= 1 && p.g >= 0 && p.g <= 1 && p.b >= 0 && p.b <= 1) << what;
}

// A random scene within the documented ranges of format version 1.
struct RandomScenes {
    std::mt19937 random{20261213};
    double unit() { return std::uniform_real_distribution<double>(0, 1)(random); }
    double range(double lo, double hi) { return lo + (hi - lo) * unit(); }
    Color colour(double hi) { return {range(0, hi), range(0, hi), range(0, hi)}; }
    Vec3 point(double r) { return {range(-r, r), range(-r, r), range(-r, r)}; }

    Material material() {
        Material m;
        m.ka = colour(1);
        m.kd = colour(1);
        m.ks = colour(1);
        m.shininess = std::pow(10.0, range(-2, 6));  // 0.01 .. 10^6
        return m;
    }
    Scene scene(int size) {
        Scene s;
        s.ambient = colour(2);
        s.lights.clear();
        const int count = static_cast<int>(range(0, 6));
        for (int i = 0; i < count; ++i) {
            Light l;
            l.type = unit() < 0.5 ? LightType::point : LightType::directional;
            l.position = point(6);
            l.direction = point(1) + Vec3(0, 0, 1e-3);
            l.diffuse = colour(3);
            l.specular = colour(3);
            l.attenuation = {unit() < 0.2 ? 0.0 : range(0, 2), range(0, 1), range(0, 1)};
            l.intensity = range(0, 2);
            l.enabled = unit() < 0.9;
            s.lights.push_back(l);
        }
        s.camera.eye = point(6) + Vec3(0, 0, 0.01);
        s.camera.fov_y = range(1, 170);
        s.render.width = size;
        s.render.height = size;
        s.render.shading = static_cast<Shading>(static_cast<int>(range(0, 3)));
        s.render.specular_model = unit() < 0.5 ? SpecularModel::phong : SpecularModel::blinn_phong;
        s.render.viewer = unit() < 0.5 ? Viewer::local : Viewer::infinite;
        s.render.perspective_correct = unit() < 0.7;
        return s;
    }
};

TEST(Properties, RandomValidScenesGiveFiniteDisplayableImages) {
    RandomScenes gen;
    const Mesh meshes[] = {make_uv_sphere(10, 20), make_cube(), make_torus(8, 12), make_plane(3, 3)};
    Renderer renderer;
    for (int trial = 0; trial < 150; ++trial) {
        const Material m = gen.material();
        const Scene s = gen.scene(20);
        expect_displayable(renderer.render(m, s, meshes[trial % 4]), "random scene");
    }
}

TEST(Properties, AttenuationNeverExceedsOne) {
    RandomScenes gen;
    for (int i = 0; i < 100000; ++i) {
        const float f = attenuation(float(gen.range(0, 3)), float(gen.range(0, 3)), float(gen.range(0, 3)),
                                    float(gen.range(0, 100)));
        ASSERT_TRUE(f > 0.0f && f <= 1.0f) << f;
    }
    EXPECT_EQ(attenuation(0, 0, 0, 0), 1.0f);
}

// Raising any coefficient or light colour never darkens any pixel (under clamp).
TEST(Properties, RaisingACoefficientOrALightColourNeverDarkens) {
    RandomScenes gen;
    const Mesh sphere = make_uv_sphere(8, 16);
    Renderer before_renderer, after_renderer;
    using Raise = std::function<void(Material&, Scene&, double)>;
    const std::vector<Raise> raises = {
        [](Material& m, Scene&, double t) { m.ka = glm::min(m.ka + t, 1.0); },
        [](Material& m, Scene&, double t) { m.kd = glm::min(m.kd + t, 1.0); },
        [](Material& m, Scene&, double t) { m.ks = glm::min(m.ks + t, 1.0); },
        [](Material&, Scene& s, double t) { s.ambient += t; },
        [](Material&, Scene& s, double t) { for (Light& l : s.lights) l.diffuse += t; },
        [](Material&, Scene& s, double t) { for (Light& l : s.lights) l.specular += t; },
        [](Material&, Scene& s, double t) { for (Light& l : s.lights) l.intensity += t; },
    };
    for (int trial = 0; trial < 70; ++trial) {
        Material m = gen.material();
        Scene s = gen.scene(16);
        s.render.overflow = Overflow::clamp;
        const Image before = apply_overflow(before_renderer.render(m, s, sphere), Overflow::clamp);
        raises[trial % raises.size()](m, s, gen.range(0.01, 0.5));
        const Image& after = apply_overflow(after_renderer.render(m, s, sphere), Overflow::clamp);
        for (std::size_t i = 0; i < before.pixels.size(); ++i)
            for (int c = 0; c < 3; ++c) ASSERT_GE(after.pixels[i][c], before.pixels[i][c] - 1e-6f) << trial;
    }
}

// The named extreme cases of the reliability issue, each rendered in every shading model.
struct Extreme {
    const char* name;
    std::function<void(Material&, Scene&)> setup;
};

Scene lit_scene() {
    Scene s;
    s.render.width = s.render.height = 24;
    return s;
}

TEST(ExtremeValues, NamedCasesRenderFiniteImages) {
    const std::vector<Extreme> cases = {
        {"n = 1", [](Material& m, Scene&) { m.shininess = 1; }},
        {"n = 10^6", [](Material& m, Scene&) { m.shininess = 1e6; }},
        {"tiny n", [](Material& m, Scene&) { m.shininess = 1e-6; }},
        {"c1 = c2 = c3 = 0", [](Material&, Scene& s) { for (Light& l : s.lights) l.attenuation = {0, 0, 0}; }},
        {"light at the shaded point", [](Material&, Scene& s) {
             s.lights[0].position = {0, 0, 1};  // the sphere's front pole, seen by the centre pixel
             s.lights[0].attenuation = {0, 1, 1};
         }},
        {"light inside the object", [](Material&, Scene& s) { s.lights[0].position = {0, 0, 0}; }},
        {"eye inside the sphere", [](Material&, Scene& s) { s.camera.eye = {0, 0, 0.3}; }},
        {"eye on the sphere", [](Material&, Scene& s) { s.camera.eye = {0, 0, 1}; }},
        {"L + V = 0", [](Material&, Scene& s) {
             s.render.viewer = Viewer::infinite;
             s.render.specular_model = SpecularModel::blinn_phong;
             s.lights = {Light{}};
             s.lights[0].type = LightType::directional;
             s.lights[0].direction = {0, 0, 1};  // L = -z, V = +z
         }},
        {"up parallel to the view", [](Material&, Scene& s) { s.camera.up = {0, 0, -1}; }},
        {"up anti-parallel to the view", [](Material&, Scene& s) { s.camera.up = {0, 0, 1}; }},
        {"field of view near 0", [](Material&, Scene& s) { s.camera.fov_y = 1e-4; }},
        {"field of view near 180", [](Material&, Scene& s) { s.camera.fov_y = 179.9; }},
        {"1 x 1 image", [](Material&, Scene& s) { s.render.width = s.render.height = 1; }},
        {"very wide image", [](Material&, Scene& s) { s.render.width = 4000; s.render.height = 1; }},
        {"huge light colours", [](Material&, Scene& s) { for (Light& l : s.lights) l.diffuse = l.specular = {1e30, 1e30, 1e30}; }},
        {"far away eye", [](Material&, Scene& s) { s.camera.eye = {0, 0, 1e6}; }},
        {"no lights", [](Material&, Scene& s) { s.lights.clear(); }},
        {"white everything", [](Material& m, Scene& s) {
             m.ka = m.kd = m.ks = {1, 1, 1};
             s.ambient = {1, 1, 1};
         }},
    };
    const Mesh sphere = make_uv_sphere(16, 32);
    Renderer renderer;
    for (const Extreme& c : cases)
        for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong})
            for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn_phong}) {
                Material m;
                Scene s = lit_scene();
                s.render.specular_model = model;
                c.setup(m, s);
                s.render.shading = shading;
                expect_displayable(renderer.render(m, s, sphere), c.name);
            }
}

TEST(ExtremeValues, DegenerateAndZeroAreaTriangles) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0},           // a point
                      {-1, 0, 0}, {0, 0, 0}, {1, 0, 0},          // a line
                      {-1, -1, 0}, {1, -1, 0}, {-1, -1, 0},      // two equal corners
                      {-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0, 0.5f, 0}};  // a real one
    mesh.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    average_face_normals(mesh);  // zero-area faces contribute no normal
    for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    Renderer renderer;
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        Scene s = lit_scene();
        s.render.shading = shading;
        const Image& image = renderer.render(Material{}, s, mesh);
        expect_displayable(image, "degenerate triangles");
        EXPECT_NE(image.at(12, 12), glm::vec3(0.0f));  // the real triangle is drawn
    }
}

TEST(ExtremeValues, LargestAllowedImageRenders) {
    Scene s = lit_scene();
    s.render.width = s.render.height = kMaxImageSide;
    s.render.shading = Shading::flat;
    Renderer renderer;
    const Image& image = renderer.render(Material{}, s, make_uv_sphere(4, 8));
    ASSERT_EQ(image.pixels.size(), std::size_t(kMaxImageSide) * kMaxImageSide);
    EXPECT_TRUE(finite(image.at(kMaxImageSide / 2, kMaxImageSide / 2)));
}

}  // namespace
}  // namespace shadelab
