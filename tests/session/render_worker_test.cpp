// The preview's worker: newest request wins, coarse then full or full at once
// (the frame-budget rule of render_worker.h), never blocking the caller.
#include "editor/session/render_worker.h"

#include "core/formats/mesh_source.h"
#include "core/render/renderer.h"

#include <gtest/gtest.h>

#include <atomic>

namespace shadelab::editor {
namespace {

Model small_model() {
    Model m;
    m.scene.render.width = 64;
    m.scene.render.height = 48;
    m.scene.mesh.stacks = 12;
    m.scene.mesh.slices = 24;
    return m;
}

// The display bytes `shadelab render` writes for the same state.
std::vector<std::uint8_t> reference_bytes(const Model& m) {
    Renderer renderer;
    const Image& radiance = renderer.render(m.material, m.scene, build_mesh(m.scene.mesh));
    return to_display_bytes(apply_overflow(radiance, m.scene.render.overflow));
}

TEST(RenderWorker, ABurstOfHundredChangesEndsOnTheLastState) {
    std::atomic<int> wakeups{0};
    RenderWorker worker([&] { ++wakeups; });
    Model m = small_model();
    for (int i = 0; i < 100; ++i) {
        m.material.shininess = 1.0 + i * 5.0;
        m.material.kd.r = i / 100.0;
        worker.submit({m, std::nullopt, 0.5f, false, {}, false});
    }
    worker.wait_idle();
    std::optional<RenderResult> result = worker.take();
    ASSERT_TRUE(result);
    EXPECT_TRUE(result->error.empty()) << result->error;
    EXPECT_FALSE(result->coarse);
    EXPECT_EQ(result->serial, 100u);
    EXPECT_TRUE(result->request.model == m);
    ASSERT_EQ(result->width, 64);
    EXPECT_EQ(result->rgb, reference_bytes(m));
    EXPECT_GE(wakeups.load(), 1);
    EXPECT_FALSE(worker.take()) << "each image is taken once";
}

TEST(RenderWorker, SubmitAndTakeDoNotWaitForARender) {
    RenderWorker worker({}, 0, 0.0);  // no budget: an interactive request is always coarse
    Model big = small_model();
    // Long enough to be certainly running while the loop below goes on: a
    // mesh of two million triangles at 2048 x 2048.
    big.scene.mesh.stacks = 1000;
    big.scene.mesh.slices = 1000;
    big.scene.render.width = big.scene.render.height = 2048;
    worker.submit({big, std::nullopt, 0.5f, false, {}, false});
    Model small = small_model();
    for (int i = 0; i < 100; ++i) {
        small.material.shininess = 2.0 + i;
        worker.submit({small, std::nullopt, 0.5f, true, {}, false});
        (void)worker.take();
    }
    // All hundred calls returned while the first request is still being built and rendered.
    EXPECT_TRUE(worker.busy());
    worker.wait_idle();
    std::optional<RenderResult> last = worker.take();
    ASSERT_TRUE(last);
    EXPECT_TRUE(last->request.model == small);
    EXPECT_TRUE(last->coarse) << "over the budget, an interactive request stops at the coarse image";
    EXPECT_EQ(last->width, 64 / RenderWorker::kCoarseFactor);
}

TEST(RenderWorker, CoarseComesFirstThenFull) {
    std::vector<bool> coarse_flags;
    std::mutex m;
    RenderWorker* self = nullptr;
    RenderWorker worker([&] {
        std::lock_guard lock(m);
        if (auto r = self->take()) coarse_flags.push_back(r->coarse);
    });
    self = &worker;
    worker.submit({small_model(), std::nullopt, 0.5f, false, {}, false});
    worker.wait_idle();
    std::lock_guard lock(m);
    ASSERT_EQ(coarse_flags.size(), 2u);
    EXPECT_TRUE(coarse_flags[0]);
    EXPECT_FALSE(coarse_flags[1]);
}

using Images = std::vector<std::pair<bool, int>>;  // (coarse, width) of each published image, in order

// A worker whose every published image is taken at once, as the editor's loop does.
struct Published {
    explicit Published(double frame_budget_ms)
        : worker([this] {
              std::lock_guard lock(mutex);
              if (auto r = worker.take()) images.emplace_back(r->coarse, r->width);
          },
                 0, frame_budget_ms) {}
    // Submits `request`, waits until its last image is out, and returns the images it published.
    Images run(const RenderRequest& request) {
        {
            std::lock_guard lock(mutex);
            images.clear();
        }
        worker.submit(request);
        worker.wait_idle();
        std::lock_guard lock(mutex);
        return images;
    }

    std::mutex mutex;
    Images images;
    RenderWorker worker;  // last: it is built after, and joined before, what its callback uses
};

constexpr bool kCoarse = true, kFull = false;

// A budget no render can miss stands for a fast renderer, a budget of 0 for a slow one.
constexpr double kFast = 1e9, kSlow = 0.0;

TEST(RenderWorker, WithinTheBudgetADragShowsFullImagesOnly) {
    Published published(kFast);
    Model m = small_model();
    // The first image of a size: nothing is known yet, so coarse first.
    EXPECT_EQ(published.run({m, std::nullopt, 0.5f, false, {}, false}), (Images{{kCoarse, 16}, {kFull, 64}}));
    for (int i = 0; i < 3; ++i) {
        m.material.kd.g = 0.2 * i;
        EXPECT_EQ(published.run({m, std::nullopt, 0.5f, true, {}, false}), (Images{{kFull, 64}})) << "drag step " << i;
    }
    // The release: straight to the full image, no coarse one in between.
    EXPECT_EQ(published.run({m, std::nullopt, 0.5f, false, {}, false}), (Images{{kFull, 64}}));
}

TEST(RenderWorker, OverTheBudgetADragShowsCoarseImagesAndTheReleaseTheFullOne) {
    Published published(kSlow);
    Model m = small_model();
    EXPECT_EQ(published.run({m, std::nullopt, 0.5f, false, {}, false}), (Images{{kCoarse, 16}, {kFull, 64}}));
    m.material.kd.g = 0.5;
    // The first full image of a size is tried once more (it paid for the buffers), then coarse.
    EXPECT_EQ(published.run({m, std::nullopt, 0.5f, true, {}, false}), (Images{{kFull, 64}}));
    m.material.kd.g = 0.6;
    EXPECT_EQ(published.run({m, std::nullopt, 0.5f, true, {}, false}), (Images{{kCoarse, 16}}));
    EXPECT_EQ(published.run({m, std::nullopt, 0.5f, false, {}, false}), (Images{{kCoarse, 16}, {kFull, 64}}));
}

TEST(RenderWorker, AnotherSizeIsJudgedFromTheLastFullImage) {
    Published published(kFast);
    Model m = small_model();
    (void)published.run({m, std::nullopt, 0.5f, false, {}, false});
    m.scene.render.width = 80;
    m.scene.render.height = 60;
    // A drag on the resolution: full at once, from the 64 x 48 image's time.
    EXPECT_EQ(published.run({m, std::nullopt, 0.5f, true, {}, false}), (Images{{kFull, 80}}));
}

// The rule itself, with made-up render times (milliseconds) and clock.
constexpr int k512 = 512;

TEST(ResolutionRule, NothingMeasuredYetMeansCoarseFirst) {
    const ResolutionRule rule;
    EXPECT_FALSE(rule.full_first(k512, k512, true, 0.0));
    EXPECT_FALSE(rule.full_first(k512, k512, false, 0.0));
}

TEST(ResolutionRule, UnderTheBudgetEveryRequestGoesFull) {
    ResolutionRule rule;
    rule.learn(k512, k512, 2.0, 1000.0);
    EXPECT_TRUE(rule.full_first(k512, k512, true, 1016.0));
    EXPECT_TRUE(rule.full_first(k512, k512, false, 1016.0));
    rule.learn(k512, k512, 7.9, 1016.0);
    EXPECT_TRUE(rule.full_first(k512, k512, true, 1032.0));
}

TEST(ResolutionRule, OneSlowFullImageAmongFastOnesDoesNotCount) {
    ResolutionRule rule;
    rule.learn(k512, k512, 3.0, 984.0);
    rule.learn(k512, k512, 12.0, 1000.0);  // a busy moment
    EXPECT_TRUE(rule.full_first(k512, k512, true, 1016.0));
    EXPECT_DOUBLE_EQ(rule.estimate_ms(k512, k512), 3.0);
}

TEST(ResolutionRule, OverTheBudgetADragTriesFullAgainAfterAQuarterSecond) {
    ResolutionRule rule;
    const double budget = ResolutionRule::kFrameBudgetMs;
    rule.learn(k512, k512, 3.0, 900.0);
    rule.learn(k512, k512, 1.5 * budget, 984.0);
    rule.learn(k512, k512, 1.25 * budget, 1000.0);  // busy for longer
    EXPECT_FALSE(rule.full_first(k512, k512, true, 1016.0));
    EXPECT_FALSE(rule.full_first(k512, k512, true, 1000.0 + ResolutionRule::kRetryMs - 1.0));
    EXPECT_TRUE(rule.full_first(k512, k512, true, 1000.0 + ResolutionRule::kRetryMs));
    // Not a drag: the coarse image comes first, then the full one anyway.
    EXPECT_FALSE(rule.full_first(k512, k512, false, 2000.0));
    rule.learn(k512, k512, 3.0, 1260.0);  // the retry was fast: full again
    EXPECT_TRUE(rule.full_first(k512, k512, true, 1276.0));
    EXPECT_DOUBLE_EQ(rule.estimate_ms(k512, k512), 3.0);
}

TEST(ResolutionRule, AFirstImageOfASizeOverTheBudgetIsRetriedAtOnce) {
    ResolutionRule rule;
    const double slow = 1.5 * ResolutionRule::kFrameBudgetMs;
    rule.learn(k512, k512, slow, 1000.0);  // the first image: new buffers, a cold cache
    EXPECT_TRUE(rule.full_first(k512, k512, true, 1016.0));
    EXPECT_FALSE(rule.full_first(k512, k512, false, 1016.0)) << "not a drag: coarse, then full";
    rule.learn(k512, k512, slow, 1032.0);  // as slow the second time: now it waits
    EXPECT_FALSE(rule.full_first(k512, k512, true, 1048.0));
}

TEST(ResolutionRule, AReallySlowSceneIsNotRetried) {
    ResolutionRule rule;
    const double slow = ResolutionRule::kSlowFactor * ResolutionRule::kFrameBudgetMs;
    rule.learn(k512, k512, 2 * slow, 1000.0);
    EXPECT_TRUE(rule.full_first(k512, k512, true, 1016.0)) << "the first image of a size is tried again, once";
    rule.learn(k512, k512, slow, 1100.0);
    EXPECT_FALSE(rule.full_first(k512, k512, true, 1100.0 + 10 * ResolutionRule::kRetryMs));
}

TEST(ResolutionRule, ALargerImageIsExpectedToTakeLongerInProportionToItsPixels) {
    ResolutionRule rule;
    rule.learn(k512, k512, 3.0, 984.0);
    rule.learn(k512, k512, 3.0, 1000.0);
    EXPECT_TRUE(rule.full_first(2 * k512, k512, true, 1016.0));       // 6 ms expected
    EXPECT_FALSE(rule.full_first(3 * k512, 2 * k512, true, 1016.0));  // 18 ms
    EXPECT_TRUE(rule.full_first(k512 / 4, k512 / 4, true, 1016.0));   // smaller: no longer
}

TEST(RenderWorker, ADragImageWithinTheBudgetHasTheReferencePixels) {
    RenderWorker worker({}, 0, kFast);
    Model m = small_model();
    worker.submit({m, std::nullopt, 0.5f, false, {}, false});
    worker.wait_idle();
    m.material.ks = {0.9, 0.2, 0.1};
    worker.submit({m, std::nullopt, 0.5f, true, {}, false});
    worker.wait_idle();
    const std::optional<RenderResult> r = worker.take();
    ASSERT_TRUE(r);
    EXPECT_FALSE(r->coarse);
    EXPECT_EQ(r->serial, 2u);
    EXPECT_EQ(r->rgb, reference_bytes(m));
}

TEST(RenderWorker, ClampedAndNormalisedImagesHaveTheBytesOfShadelabRender) {
    for (const Overflow overflow : {Overflow::clamp, Overflow::normalize}) {
        RenderWorker worker;
        Model m = small_model();
        for (Light& light : m.scene.lights) light.intensity = 3.0;  // radiance well over 1
        m.scene.render.overflow = overflow;
        worker.submit({m, std::nullopt, 0.5f, false, {}, false});
        worker.wait_idle();
        const std::optional<RenderResult> r = worker.take();
        ASSERT_TRUE(r);
        EXPECT_EQ(r->rgb, reference_bytes(m)) << int(overflow);
        if (overflow == Overflow::normalize) EXPECT_LT(r->display_scale[0], 1.0f);
        else EXPECT_EQ(r->display_scale[0], 1.0f);
    }
}

TEST(RenderWorker, CompareSplitsTheImage) {
    RenderWorker worker;
    Model left = small_model(), right = small_model();
    left.material.kd = {1, 0, 0};
    right.material.kd = {0, 0, 1};
    worker.submit({left, right, 0.5f, false, {}, false});
    worker.wait_idle();
    const std::optional<RenderResult> r = worker.take();
    ASSERT_TRUE(r);
    const std::vector<std::uint8_t> a = reference_bytes(left), b = reference_bytes(right);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = 3 * (std::size_t(y) * 64 + x) + c;
                ASSERT_EQ(r->rgb[i], x < 32 ? a[i] : b[i]) << x << "," << y;
            }
}

TEST(RenderWorker, ABadRequestIsAnErrorNotACrash) {
    RenderWorker worker;
    Model m = small_model();
    m.scene.mesh.shape = static_cast<MeshShape>(99);
    worker.submit({m, std::nullopt, 0.5f, false, {}, false});
    worker.wait_idle();
    const std::optional<RenderResult> r = worker.take();
    ASSERT_TRUE(r);
    EXPECT_FALSE(r->error.empty());
}

}  // namespace
}  // namespace shadelab::editor
