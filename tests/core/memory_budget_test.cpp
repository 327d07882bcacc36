// The render's memory, known before it is spent (docs/reliability.md): the
// estimate bounds what the renderer really holds, and is computed by hand here.
#include "core/render/memory_budget.h"

#include "core/formats/mesh_source.h"
#include "core/model/mesh.h"
#include "core/render/renderer.h"
#include "core/render/thread_pool.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

std::size_t mesh_capacity_bytes(const Mesh& mesh) {
    return (mesh.positions.capacity() + mesh.normals.capacity()) * sizeof(glm::vec3) +
           mesh.indices.capacity() * sizeof(std::uint32_t);
}

// Renders and compares the estimate with the capacities of every buffer after the render.
void expect_bounded(const MeshSpec& spec, int width, int height, Shading shading, ThreadPool* pool) {
    Scene scene;
    scene.mesh = spec;
    scene.render.width = width;
    scene.render.height = height;
    scene.render.shading = shading;
    const Mesh mesh = build_mesh(spec, {});
    Renderer renderer(pool);
    const Image& image = renderer.render(Material{}, scene, mesh);
    const std::size_t held = renderer.allocated_bytes() + mesh_capacity_bytes(mesh);
    const RenderMemory estimate = estimate_render_memory(scene, pool ? pool->size() : 1);
    EXPECT_GE(estimate.total(), held) << width << "x" << height << " " << static_cast<int>(spec.shape);
    // Each part bounds its own buffers.
    EXPECT_GE(estimate.image, image.pixels.capacity() * sizeof(glm::vec3));
    EXPECT_GE(estimate.depth, renderer.depth().capacity() * sizeof(float));
    // And the estimate is no wild guess: within a small factor of what is held.
    EXPECT_LE(estimate.total(), 8 * held + (std::size_t{1} << 20));
}

TEST(MemoryBudget, TheEstimateBoundsWhatTheRendererHolds) {
    ThreadPool pool(3);
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        expect_bounded(MeshSpec{}, 64, 64, shading, nullptr);
        expect_bounded(MeshSpec{}, 512, 384, shading, &pool);
    }
    MeshSpec dense;
    dense.stacks = 400;
    dense.slices = 800;
    expect_bounded(dense, 256, 256, Shading::phong, &pool);
    expect_bounded(dense, 64, 1024, Shading::flat, nullptr);
    MeshSpec torus;
    torus.shape = MeshShape::torus;
    expect_bounded(torus, 300, 200, Shading::gouraud, &pool);
    for (MeshShape shape : {MeshShape::cube, MeshShape::plane, MeshShape::quad_pair, MeshShape::t_junction,
                            MeshShape::corrugated}) {
        MeshSpec spec;
        spec.shape = shape;
        expect_bounded(spec, 1024, 1024, Shading::phong, &pool);
    }
}

TEST(MemoryBudget, ImageTermsByHand) {
    // 100 x 50: radiance 12 B, overflow copy 12 B, display values 12 B per pixel; depth 4 B.
    const RenderMemory m = estimate_render_memory(100, 50, 2, 0, 0);
    EXPECT_EQ(m.image, 5000u * 36u);
    EXPECT_EQ(m.depth, 5000u * 4u);
    // Per worker: (16 rows x 100 + 8) floats of depth and 6 varyings each, plus two shading batches.
    EXPECT_EQ(m.scratch, 2u * ((16u * 100u + 8u) * 4u * 7u + 2u * sizeof(ShadingBatch)));
}

TEST(MemoryBudget, MeshCountsOfTheShapes) {
    MeshSpec sphere;
    sphere.stacks = 2048;
    sphere.slices = 4096;
    EXPECT_EQ(mesh_counts(sphere).vertices, 2049u * 4097u);
    EXPECT_EQ(mesh_counts(sphere).triangles, 2u * 2048u * 4096u);
    // A generated shape is never smaller than the estimate says.
    MeshSpec small;
    small.stacks = 7;
    small.slices = 9;
    for (MeshShape shape : {MeshShape::sphere, MeshShape::torus, MeshShape::plane, MeshShape::corrugated,
                            MeshShape::cube, MeshShape::quad_pair, MeshShape::t_junction}) {
        small.shape = shape;
        const Mesh mesh = build_mesh(small, {});
        EXPECT_GE(mesh_counts(small).vertices, mesh.positions.size()) << static_cast<int>(shape);
        EXPECT_GE(mesh_counts(small).triangles, mesh.triangle_count()) << static_cast<int>(shape);
    }
}

TEST(MemoryBudget, TheLargestRequestFitsTheDefaultBudgetButNotHalfOfIt) {
    // 8192 x 8192 and the finest sphere the loader accepts (2048 x 2048).
    Scene scene;
    scene.render.width = scene.render.height = 8192;
    scene.mesh.stacks = 2048;
    scene.mesh.slices = 2048;
    const std::uint64_t largest = estimate_render_memory(scene, 2).total();
    EXPECT_LT(largest, kDefaultMaxRenderBytes);
    EXPECT_GT(largest, kDefaultMaxRenderBytes / 2);
    // The default preset at the default size is far below it.
    EXPECT_LT(estimate_render_memory(Scene{}, 2).total(), std::uint64_t{64} << 20);
}

TEST(MemoryBudget, ParsesAndPrintsSizes) {
    EXPECT_EQ(parse_byte_size("4G"), std::uint64_t{4} << 30);
    EXPECT_EQ(parse_byte_size("512m"), std::uint64_t{512} << 20);
    EXPECT_EQ(parse_byte_size("100K"), 102400u);
    EXPECT_EQ(parse_byte_size("1234"), 1234u);
    for (const char* bad : {"", "G", "0", "-1G", "4GB", "1.5G", "99999999999999999999", "16777216T"})
        EXPECT_EQ(parse_byte_size(bad), std::nullopt) << bad;
    EXPECT_EQ(byte_size_text(300), "300 bytes");
    EXPECT_EQ(byte_size_text(std::uint64_t{8} << 30), "8.0 GiB");
    EXPECT_EQ(byte_size_text(1536 * 1024), "1.5 MiB");
}

}  // namespace
}  // namespace shadelab
