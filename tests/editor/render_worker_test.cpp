// The preview's worker: newest request wins, coarse then full, never blocking the caller.
#include "editor/render_worker.h"

#include "core/renderer.h"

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
        worker.submit({m, std::nullopt, 0.5f, false});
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
    RenderWorker worker;
    Model big = small_model();
    // Long enough to be certainly running while the loop below goes on: a
    // mesh of two million triangles at 2048 x 2048.
    big.scene.mesh.stacks = 1000;
    big.scene.mesh.slices = 1000;
    big.scene.render.width = big.scene.render.height = 2048;
    worker.submit({big, std::nullopt, 0.5f, false});
    Model small = small_model();
    for (int i = 0; i < 100; ++i) {
        small.material.shininess = 2.0 + i;
        worker.submit({small, std::nullopt, 0.5f, true});
        (void)worker.take();
    }
    // All hundred calls returned while the first request is still being built and rendered.
    EXPECT_TRUE(worker.busy());
    worker.wait_idle();
    std::optional<RenderResult> last = worker.take();
    ASSERT_TRUE(last);
    EXPECT_TRUE(last->request.model == small);
    EXPECT_TRUE(last->coarse) << "an interactive request stops at the coarse image";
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
    worker.submit({small_model(), std::nullopt, 0.5f, false});
    worker.wait_idle();
    std::lock_guard lock(m);
    ASSERT_EQ(coarse_flags.size(), 2u);
    EXPECT_TRUE(coarse_flags[0]);
    EXPECT_FALSE(coarse_flags[1]);
}

TEST(RenderWorker, CompareSplitsTheImage) {
    RenderWorker worker;
    Model left = small_model(), right = small_model();
    left.material.kd = {1, 0, 0};
    right.material.kd = {0, 0, 1};
    worker.submit({left, right, 0.5f, false});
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
    worker.submit({m, std::nullopt, 0.5f, false});
    worker.wait_idle();
    const std::optional<RenderResult> r = worker.take();
    ASSERT_TRUE(r);
    EXPECT_FALSE(r->error.empty());
}

}  // namespace
}  // namespace shadelab::editor
