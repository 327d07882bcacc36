// The worker renders the view a request asks for: the combined image by
// Renderer::render alone, a term view by render_terms, through the display rule.
#include "editor/session/render_worker.h"

#include "core/formats/mesh_source.h"
#include "core/render/renderer.h"
#include "core/render/terms.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace shadelab::editor {
namespace {

// Bright enough that the specular and the image exceed 1.
Model bright_model() {
    Model m;
    m.scene.render.width = 48;
    m.scene.render.height = 40;
    m.scene.mesh.stacks = 12;
    m.scene.mesh.slices = 24;
    m.material.kd = {0.9, 0.6, 0.3};
    m.material.ks = {1.0, 1.0, 1.0};
    m.scene.lights.at(0).diffuse = {1.5, 1.5, 1.5};
    m.scene.lights.at(0).specular = {2.0, 2.0, 2.0};
    return m;
}

RenderResult render(const Model& m, ViewSpec view, bool histogram = false) {
    RenderWorker worker({}, 0, 1e9);
    RenderRequest request{m, std::nullopt, 0.5f, false, view, histogram};
    worker.submit(request);
    worker.wait_idle();
    std::optional<RenderResult> result = worker.take();
    EXPECT_TRUE(result);
    EXPECT_TRUE(result->error.empty()) << result->error;
    EXPECT_FALSE(result->coarse);
    return *result;
}

TermRender headless_terms(const Model& m, TermSpec spec) {
    Renderer renderer;
    return render_terms(renderer, m.material, m.scene, build_mesh(m.scene.mesh), TermRequest{{spec}});
}

TEST(ViewRender, TheCombinedViewIsThePreviewWithNoLegendAndNoHistogram) {
    const Model m = bright_model();
    const RenderResult result = render(m, {});
    Renderer renderer;
    const Image& radiance = renderer.render(m.material, m.scene, build_mesh(m.scene.mesh));
    EXPECT_EQ(result.rgb, to_display_bytes(apply_overflow(radiance, m.scene.render.overflow)));
    EXPECT_FALSE(result.legend);
    EXPECT_FALSE(result.histogram);
}

TEST(ViewRender, TheDiffuseViewIsTheDiffuseTermThroughTheClamp) {
    const Model m = bright_model();
    const RenderResult result = render(m, {ViewKind::term, {TermKind::diffuse, 0}});
    const TermRender terms = headless_terms(m, {TermKind::diffuse, 0});
    const TermImage& diffuse = terms.terms.front();
    ASSERT_EQ(result.rgb.size(), diffuse.pixels.size());
    int clamped = 0;
    for (std::size_t i = 0; i < diffuse.pixels.size(); ++i) {
        const float v = diffuse.pixels[i];
        const int want = v >= 1.0f ? 255 : v <= 0.0f ? 0 : int(v * 255.0f + 0.5f);  // clamp, then round(255 v)
        clamped += v > 1.0f;
        ASSERT_EQ(int(result.rgb[i]), want) << "value " << i;
    }
    EXPECT_GT(clamped, 0) << "the scene is bright enough to test the clamp";
    EXPECT_FALSE(result.legend);
}

TEST(ViewRender, UnderNormaliseATermIsOnTheCombinedImagesScale) {
    Model m = bright_model();
    m.scene.render.overflow = Overflow::normalize;
    const RenderResult result = render(m, {ViewKind::term, {TermKind::specular, 0}});
    const TermRender terms = headless_terms(m, {TermKind::specular, 0});
    float largest = 0.0f;
    for (std::size_t i = 0; i < terms.covered.size(); ++i)
        if (terms.covered[i]) largest = std::max({largest, terms.combined.pixels[i].x, terms.combined.pixels[i].y, terms.combined.pixels[i].z});
    ASSERT_GT(largest, 1.0f);
    EXPECT_FLOAT_EQ(result.display_scale[0], 1.0f / largest);
    const TermImage& specular = terms.terms.front();
    for (std::size_t i = 0; i < specular.pixels.size(); ++i) {
        const float v = std::min(1.0f, specular.pixels[i] / largest);
        ASSERT_NEAR(int(result.rgb[i]), v * 255.0f, 0.5f + 1e-3f) << "value " << i;
    }
}

TEST(ViewRender, NDotLIsCoolWarmOverMinusOneToOneAndTheBackgroundIsBlack) {
    Model m = bright_model();
    m.scene.lights.at(0).type = LightType::point;
    m.scene.lights.at(0).position = {10.0, 0.0, 0.0};  // from the side: half the sphere faces away
    const RenderResult result = render(m, {ViewKind::term, {TermKind::n_dot_l, 0}});
    ASSERT_TRUE(result.legend);
    EXPECT_EQ(result.legend->map, ColourMap::cool_warm);
    EXPECT_EQ(result.legend->lo, -1.0f);
    EXPECT_EQ(result.legend->hi, 1.0f);
    const TermRender terms = headless_terms(m, {TermKind::n_dot_l, 0});
    const TermImage& n_dot_l = terms.terms.front();
    int lit = 0, unlit = 0;
    for (std::size_t i = 0; i < terms.covered.size(); ++i) {
        const std::uint8_t* p = &result.rgb[3 * i];
        if (!terms.covered[i]) {
            ASSERT_EQ(p[0] + p[1] + p[2], 0) << "pixel " << i;
        } else if (n_dot_l.pixels[i] > 0.5f) {
            EXPECT_GT(p[0], p[2]) << "lit: the red half";
            ++lit;
        } else if (n_dot_l.pixels[i] < -0.5f) {
            EXPECT_GT(p[2], p[0]) << "facing away: the blue half";
            ++unlit;
        }
    }
    EXPECT_GT(lit, 10);
    EXPECT_GT(unlit, 10);
}

TEST(ViewRender, TheOverflowLegendEndsAtTheLargestExcessAndTheHistogramCountsEveryPixel) {
    const Model m = bright_model();
    const RenderResult result = render(m, {ViewKind::overflow, {}}, true);
    Renderer renderer;
    const Image& radiance = renderer.render(m.material, m.scene, build_mesh(m.scene.mesh));
    float excess = 0.0f;
    std::uint64_t above[3] = {0, 0, 0};
    for (const glm::vec3& p : radiance.pixels) {
        excess = std::max({excess, p.x - 1.0f, p.y - 1.0f, p.z - 1.0f});
        for (int c = 0; c < 3; ++c) above[c] += p[c] > 1.0f;
    }
    ASSERT_GT(excess, 0.0f);
    ASSERT_TRUE(result.legend);
    EXPECT_FLOAT_EQ(result.legend->hi, excess);
    ASSERT_TRUE(result.histogram);
    EXPECT_EQ(result.histogram->pixels, 48u * 40u);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(result.histogram->above_one[c], above[c]);
    // Pixels that do not overflow are black.
    for (std::size_t i = 0; i < radiance.pixels.size(); ++i) {
        const glm::vec3& p = radiance.pixels[i];
        if (std::max({p.x, p.y, p.z}) <= 1.0f) {
            ASSERT_EQ(result.rgb[3 * i] + result.rgb[3 * i + 1] + result.rgb[3 * i + 2], 0);
        }
    }
}

TEST(ViewRender, APerLightViewOfAMissingLightShowsTheLastLightOrTheCombinedImage) {
    Model m = bright_model();
    const RenderResult past = render(m, {ViewKind::term, {TermKind::spot, 7}});
    EXPECT_EQ(past.request.view, (ViewSpec{ViewKind::term, {TermKind::spot, m.scene.lights.size() - 1}}));
    EXPECT_TRUE(past.error.empty());
    m.scene.lights.clear();
    const RenderResult none = render(m, {ViewKind::term, {TermKind::n_dot_l, 0}});
    EXPECT_EQ(none.request.view, ViewSpec{});
    EXPECT_FALSE(none.legend);
}

TEST(ViewRender, InACompareSplitBothSidesShowTheViewUnderOneLegend) {
    Model left = bright_model(), right = bright_model();
    // Without the cap and with c1 = 0.25 the right side's f_att reaches 1 / (0.25 + ...) > 1.
    right.scene.render.attenuation_limit = false;
    for (Light& light : right.scene.lights) light.attenuation.c1 = 0.25;
    RenderWorker worker({}, 0, 1e9);
    worker.submit({left, right, 0.5f, false, ViewSpec{ViewKind::term, {TermKind::f_att, 0}}, false});
    worker.wait_idle();
    const std::optional<RenderResult> r = worker.take();
    ASSERT_TRUE(r);
    ASSERT_TRUE(r->error.empty()) << r->error;
    const TermRender a = headless_terms(left, {TermKind::f_att, 0}), b = headless_terms(right, {TermKind::f_att, 0});
    float largest = 0.0f;
    for (float v : b.terms.front().pixels) largest = std::max(largest, v);
    ASSERT_GT(largest, 1.0f);
    ASSERT_TRUE(r->legend);
    EXPECT_FLOAT_EQ(r->legend->hi, largest) << "the legend spans both sides";
    // Each side's pixels are its own f_att under that one legend: the left side's
    // capped f_att (at most 1) is below the legend's end, the right's reaches it.
    const int width = 48, split = 24;
    int left_end = 0, right_end = 0;
    const glm::vec3 end = colour_map(ColourMap::viridis, 1.0f);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * width + x;
            const bool at_end = std::abs(r->rgb[3 * i] - end.r * 255.0f) < 1.0f && std::abs(r->rgb[3 * i + 1] - end.g * 255.0f) < 1.0f;
            if (x < split && a.covered[i]) left_end += at_end;
            if (x >= split && b.covered[i]) right_end += at_end;
        }
    EXPECT_EQ(left_end, 0);
    EXPECT_GT(right_end, 0);
}

}  // namespace
}  // namespace shadelab::editor
