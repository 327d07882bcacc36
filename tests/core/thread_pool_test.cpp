// The worker threads: every iteration runs exactly once, concurrent callers are
// serialised, and a render on the pool equals the same render on one thread.
// `make tsan` runs these under ThreadSanitizer.
#include "core/formats/mesh_source.h"
#include "core/render/renderer.h"
#include "core/render/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace shadelab {
namespace {

TEST(ThreadPool, EveryIterationRunsExactlyOnce) {
    ThreadPool pool(4);
    for (std::size_t count : {0u, 1u, 2u, 7u, 1000u}) {
        std::vector<std::atomic<int>> hits(count);
        pool.parallel_for(count, [&](std::size_t i) { hits[i].fetch_add(1); });
        for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << count << " " << i;
    }
}

TEST(ThreadPool, ConcurrentCallersEachGetTheirLoop) {
    ThreadPool pool(3);
    std::atomic<long> total{0};
    std::vector<std::thread> callers;
    for (int c = 0; c < 4; ++c)
        callers.emplace_back([&] {
            for (int round = 0; round < 50; ++round) pool.parallel_for(20, [&](std::size_t i) { total += long(i); });
        });
    for (std::thread& t : callers) t.join();
    EXPECT_EQ(total.load(), 4L * 50 * (19 * 20 / 2));
}

TEST(ThreadPool, RenderOnThePoolEqualsRenderOnOneThread) {
    Scene scene;
    scene.render.width = 160;
    scene.render.height = 120;
    const Mesh mesh = build_mesh(scene.mesh);
    ThreadPool pool(4);
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        scene.render.shading = shading;
        Renderer serial, parallel(&pool);
        const Image& a = serial.render(Material{}, scene, mesh);
        const Image& b = parallel.render(Material{}, scene, mesh);
        ASSERT_EQ(a.pixels.size(), b.pixels.size());
        for (std::size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << i;
    }
}

TEST(ThreadPool, SeveralRenderersShareOnePool) {
    ThreadPool pool(2);
    Scene scene;
    scene.render.width = scene.render.height = 64;
    const Mesh mesh = make_uv_sphere(12, 24);
    std::vector<std::thread> threads;
    std::atomic<int> finite{0};
    for (int t = 0; t < 3; ++t)
        threads.emplace_back([&] {
            Renderer renderer(&pool);
            for (int i = 0; i < 10; ++i) {
                const Image& image = renderer.render(Material{}, scene, mesh);
                if (std::isfinite(image.at(32, 32).r)) ++finite;
            }
        });
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(finite.load(), 30);
}

}  // namespace
}  // namespace shadelab
