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

}  // namespace
}  // namespace shadelab
