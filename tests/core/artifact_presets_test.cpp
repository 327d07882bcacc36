// Each shipped artifact preset really shows its problem, measured on its render.
#include "core/model/camera.h"
#include "core/formats/mesh_source.h"
#include "core/formats/preset_io.h"
#include "core/render/renderer.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

namespace shadelab {
namespace {

const std::filesystem::path kArtifacts = std::filesystem::path(SHADELAB_SOURCE_DIR) / "presets" / "artifacts";

struct Rendered {
    Scene scene;
    Image image;
    // The brightness (mean of the channels) where the world point p lands.
    float at(glm::vec3 p) const {
        const Projection proj = make_projection(scene.camera, scene.render.width, scene.render.height);
        const glm::vec4 clip = proj.to_clip(p);
        const int x = static_cast<int>((clip.x / clip.w + 1.0f) * 0.5f * image.width);
        const int y = static_cast<int>((1.0f - clip.y / clip.w) * 0.5f * image.height);
        const glm::vec3 c = image.at(std::clamp(x, 0, image.width - 1), std::clamp(y, 0, image.height - 1));
        return (c.r + c.g + c.b) / 3.0f;
    }
};

// Renders the artifact preset `name` at a small size, with `edit` applied to its scene.
template <class F>
Rendered render(const std::string& name, F&& edit) {
    const Preset p = load_preset(kArtifacts / (name + ".json"));
    EXPECT_TRUE(p.material && p.scene) << name << " must hold the material and the scene it shows";
    Rendered r{*p.scene, {}};
    r.scene.render.width = r.scene.render.width / 4;
    r.scene.render.height = r.scene.render.height / 4;
    edit(r.scene);
    Renderer renderer;
    r.image = apply_overflow(renderer.render(*p.material, r.scene, build_mesh(r.scene.mesh)), Overflow::clamp);
    return r;
}
Rendered render(const std::string& name) {
    return render(name, [](Scene&) {});
}

TEST(ArtifactPresets, GouraudMissesTheHighlightThatPhongShows) {
    const Rendered gouraud = render("gouraud-missed-highlight");
    const Rendered phong = render("gouraud-missed-highlight", [](Scene& s) { s.render.shading = Shading::phong; });
    EXPECT_EQ(gouraud.scene.render.shading, Shading::gouraud);
    EXPECT_GT(phong.at({0, 0, 0}), 0.9f);                       // the highlight in the middle
    EXPECT_LT(gouraud.at({0, 0, 0}), 0.4f);                     // missed
    EXPECT_NEAR(gouraud.at({0, 0, 0}), gouraud.at({-0.8f, 0.8f, 0}), 0.05f);  // evenly dim
}

TEST(ArtifactPresets, PerspectiveDistortionMovesTheHighlight) {
    const Rendered wrong = render("perspective-distortion");
    const Rendered right = render("perspective-distortion", [](Scene& s) { s.render.perspective_correct = true; });
    EXPECT_FALSE(wrong.scene.render.perspective_correct);
    // The highlight (the centroid of the near-white pixels) moves by more than 8% of the image.
    const auto highlight = [](const Image& image) {
        glm::vec2 sum(0.0f);
        int count = 0;
        for (int i = 0; i < int(image.pixels.size()); ++i)
            if (image.pixels[i].r + image.pixels[i].g + image.pixels[i].b > 2.7f) {
                sum += glm::vec2(i % image.width, i / image.width);
                ++count;
            }
        EXPECT_GT(count, 4);
        return sum / float(std::max(count, 1));
    };
    EXPECT_GT(glm::length(highlight(wrong.image) - highlight(right.image)), 0.08f * wrong.image.width);
}

TEST(ArtifactPresets, OrientationChangesTheColourOfTheSameSquare) {
    const Rendered r = render("orientation-dependence");
    // The centres of the two identical squares (x = -0.55 and 0.55) differ, and so do
    // the points a quarter of the way along the other diagonal.
    EXPECT_GT(std::abs(r.at({-0.55f, 0, 0}) - r.at({0.55f, 0, 0})), 0.1f);
    EXPECT_GT(std::abs(r.at({-0.3f, -0.25f, 0}) - r.at({0.8f, -0.25f, 0})), 0.1f);
    // The bright corners are equally bright.
    EXPECT_NEAR(r.at({-1.0f, 0.45f, 0}), r.at({0.1f, 0.45f, 0}), 0.02f);
}

TEST(ArtifactPresets, TJunctionShowsAJumpAcrossTheSharedEdge) {
    const Rendered r = render("shared-vertex-discontinuity");
    EXPECT_GT(r.at({0.03f, 0.0f, 0}) - r.at({-0.03f, 0.0f, 0}), 0.3f);
    // Far from C (near the corners of the edge) both sides agree.
    EXPECT_NEAR(r.at({0.03f, 0.95f, 0}), r.at({-0.03f, 0.95f, 0}), 0.05f);
}

TEST(ArtifactPresets, AveragedNormalsHideTheRidges) {
    const Rendered gouraud = render("unrepresentative-normals");
    const Rendered flat = render("unrepresentative-normals", [](Scene& s) { s.render.shading = Shading::flat; });
    // Halfway up a ridge's left face and halfway down its right face (x in one period of 1/3).
    const glm::vec3 left_face(-1.0f / 3 - 1.0f / 12, 0, 0.125f), right_face(-1.0f / 3 + 1.0f / 12, 0, 0.125f);
    EXPECT_GT(std::abs(flat.at(left_face) - flat.at(right_face)), 0.2f);        // the ridge is there
    EXPECT_NEAR(gouraud.at(left_face), gouraud.at(right_face), 1.0f / 255);     // and Gouraud does not show it
}

TEST(ArtifactPresets, SilhouetteIsAPolygon) {
    const Rendered r = render("polygonal-silhouette");
    EXPECT_LE(r.scene.mesh.stacks * r.scene.mesh.slices, 100);  // coarse on purpose
    // On the true sphere's outline at the equator's right (x = 1, seen from z = 4 it is at about
    // x = 0.97 in the image plane through the origin), the coarse sphere's edge has cut the
    // corner: a point just inside the round outline, between two silhouette vertices, is background.
    int background = 0, total = 0;
    for (int k = 0; k < 36; ++k) {
        const float a = 2.0f * 3.14159265f * k / 36;
        const float radius = 0.95f;  // just inside the outline of the round sphere (about 0.968)
        const float v = r.at({radius * std::cos(a), radius * std::sin(a), 0});
        background += v < 0.06f;
        ++total;
    }
    EXPECT_GT(background, 0) << "the outline should cut inside the round silhouette somewhere";
    EXPECT_LT(background, total);
}

}  // namespace
}  // namespace shadelab
