// The fill rule: triangles that share edges cover every pixel exactly once.
#include "core/camera.h"
#include "core/raster.h"

#include <gtest/gtest.h>

#include <random>

namespace shadelab {
namespace {

TEST(Raster, SharedEdgesHaveNoCracksAndNoDoubleHits) {
    // A jittered grid of triangles in clip space (w = 1) covering more than the
    // viewport: every pixel must be covered by exactly one triangle.
    constexpr int width = 77, height = 53, n = 9;
    std::mt19937 random(7);
    std::uniform_real_distribution<float> jitter(-0.04f, 0.04f);
    glm::vec4 grid[n + 1][n + 1];
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const bool border = i == 0 || j == 0 || i == n || j == n;
            grid[i][j] = {-1.2f + 2.4f * j / n + (border ? 0 : jitter(random)),
                          -1.2f + 2.4f * i / n + (border ? 0 : jitter(random)), 0, 1};
        }
    std::vector<ScreenTriangle> triangles;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const glm::vec4 a[3] = {grid[i][j], grid[i][j + 1], grid[i + 1][j + 1]};
            const glm::vec4 b[3] = {grid[i][j], grid[i + 1][j + 1], grid[i + 1][j]};
            setup_triangle(a, 0, width, height, triangles);
            setup_triangle(b, 0, width, height, triangles);
        }
    std::vector<int> hits(width * height, 0);
    for (const ScreenTriangle& t : triangles) rasterize(t, 0, height, [&](const Coverage& c) { ++hits[c.y * width + c.x]; });
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) ASSERT_EQ(hits[y * width + x], 1) << x << "," << y;
}

TEST(Raster, PixelCentreOnAnEdgeGoesToExactlyOneTriangle) {
    // Two triangles meeting on the vertical line x = 0 in clip space, which passes
    // exactly through pixel centres when the width is odd... and even: at 4 pixels
    // wide, x = 0 in NDC is the boundary between pixels 1 and 2; at 5 it is the centre of pixel 2.
    for (int width : {4, 5}) {
        const glm::vec4 left[3] = {{-1, -1, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}};
        const glm::vec4 right[3] = {{0, -1, 0, 1}, {1, -1, 0, 1}, {0, 1, 0, 1}};
        const glm::vec4 upper_left[3] = {{-1, -1, 0, 1}, {0, 1, 0, 1}, {-1, 1, 0, 1}};
        const glm::vec4 upper_right[3] = {{1, -1, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1}};
        std::vector<ScreenTriangle> triangles;
        for (auto* t : {left, right, upper_left, upper_right}) setup_triangle(t, 0, width, 5, triangles);
        std::vector<int> hits(width * 5, 0);
        for (const ScreenTriangle& t : triangles) rasterize(t, 0, 5, [&](const Coverage& c) { ++hits[c.y * width + c.x]; });
        for (int h : hits) EXPECT_EQ(h, 1) << "width " << width;
    }
}

TEST(Raster, TrianglesBehindTheEyeAreClipped) {
    const glm::vec4 behind[3] = {{-1, -1, 0, -1}, {1, -1, 0, -1}, {0, 1, 0, -1}};
    std::vector<ScreenTriangle> triangles;
    setup_triangle(behind, 0, 10, 10, triangles);
    EXPECT_TRUE(triangles.empty());
}

TEST(Raster, BarycentricsSumToOneAndReproduceTheVertices) {
    const glm::vec4 t[3] = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {-1, 1, 0, 1}};
    std::vector<ScreenTriangle> triangles;
    setup_triangle(t, 0, 100, 100, triangles);
    ASSERT_EQ(triangles.size(), 1u);
    int count = 0;
    rasterize(triangles[0], 0, 100, [&](const Coverage& c) {
        EXPECT_NEAR(c.l0 + c.l1 + c.l2, 1.0f, 1e-5f);
        EXPECT_GE(std::min({c.l0, c.l1, c.l2}), -1e-5f);
        ++count;
    });
    EXPECT_NEAR(count, 5000, 100);  // half of the 100 x 100 viewport
}

bool same_triangle(const ScreenTriangle& a, const ScreenTriangle& b) {
    for (int k = 0; k < 3; ++k)
        if (a.x[k] != b.x[k] || a.y[k] != b.y[k] || a.inv_w[k] != b.inv_w[k] || a.source_bary[k] != b.source_bary[k])
            return false;
    return a.source == b.source && a.x_min == b.x_min && a.y_min == b.y_min && a.x_max == b.x_max && a.y_max == b.y_max;
}

TEST(Raster, ProjectedVerticesGiveTheSameTrianglesAsSetUp) {
    // The renderer's path for unclipped triangles (vertices projected once) must
    // produce exactly setup_triangle's screen triangles: same snapping, culling, boxes.
    std::mt19937 random(11);
    std::uniform_real_distribution<float> coordinate(-1.5f, 1.5f), w(0.2f, 3.0f), tiny(-0.01f, 0.01f);
    int compared = 0, culled = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        glm::vec4 clip[3];
        const glm::vec2 centre(coordinate(random), coordinate(random));
        const bool small = trial % 2 == 0;  // pixel-sized triangles, like a million-triangle mesh
        for (glm::vec4& c : clip) {
            const float cw = w(random);
            c = glm::vec4((centre + (small ? glm::vec2(tiny(random), tiny(random)) : glm::vec2(coordinate(random), coordinate(random)))) * cw,
                          0.0f, cw);
        }
        if (trial % 97 == 0) clip[1].w = -0.5f;  // behind the eye: needs the clipper
        const int width = 64 + trial % 200, height = 48 + trial % 150;
        const ScreenVertex screen[3] = {project_vertex(clip[0], width, height), project_vertex(clip[1], width, height),
                                        project_vertex(clip[2], width, height)};
        std::vector<ScreenTriangle> expected, got;
        setup_triangle(clip, std::uint32_t(trial), width, height, expected);
        if (!(screen[0].projected && screen[1].projected && screen[2].projected)) {
            EXPECT_EQ(trial % 97, 0) << "only the triangles behind the eye need clipping";
            continue;
        }
        setup_projected_triangle(screen, std::uint32_t(trial), width, height, got);
        ASSERT_EQ(got.size(), expected.size()) << trial;
        if (got.empty()) ++culled;
        for (std::size_t i = 0; i < got.size(); ++i) EXPECT_TRUE(same_triangle(got[i], expected[i])) << trial;
        ++compared;
    }
    EXPECT_GT(compared, 19000);
    EXPECT_GT(culled, 5000);  // back faces and triangles between pixel centres
}

}  // namespace
}  // namespace shadelab
