// The fill rule: triangles that share edges cover every pixel exactly once.
#include "core/model/camera.h"
#include "core/render/raster.h"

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

// The edge functions evaluated directly at one pixel centre, in 64-bit integers, with the
// top-left rule: an implementation with no spans, no row stepping and no division.
bool covers_by_edge_functions(const ScreenTriangle& t, int x, int y) {
    const std::int64_t px = std::int64_t{x} * kSubpixel + kSubpixel / 2, py = std::int64_t{y} * kSubpixel + kSubpixel / 2;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        const std::int64_t a = t.y[j] - t.y[k], b = t.x[k] - t.x[j];
        const std::int64_t w = a * (px - t.x[j]) + b * (py - t.y[j]);
        const bool top_left = a > 0 || (a == 0 && b > 0);
        if (w < 0 || (w == 0 && !top_left)) return false;
    }
    return true;
}

TEST(Raster, SpansCoverExactlyThePixelsTheEdgeFunctionsCoverAndInterpolateThePlanes) {
    // Random triangles from sub-pixel slivers to ones far larger than the viewport, cut
    // into bands of rows as the renderer does: the spans (exact row-stepped division) must
    // cover exactly the pixel centres the edge functions cover, and their barycentrics
    // and 1/w must be the planes' values there, computed here in double from the edge functions.
    std::mt19937 random(5);
    std::uniform_real_distribution<float> coordinate(-1.4f, 1.4f), w(0.3f, 2.5f), unit(0.0f, 1.0f);
    const int width = 97, height = 61;
    std::int64_t covered = 0;
    int triangles_drawn = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const float scale = trial % 3 == 0 ? 0.02f : trial % 3 == 1 ? 0.3f : 3.0f;
        const glm::vec2 centre(coordinate(random), coordinate(random));
        glm::vec4 clip[3];
        for (glm::vec4& c : clip) {
            const float cw = w(random);
            c = glm::vec4((centre + scale * glm::vec2(coordinate(random), coordinate(random))) * cw, 0.0f, cw);
        }
        if (trial % 7 == 0) clip[2] = glm::vec4(clip[1].x + 1e-3f, clip[0].y, 0.0f, clip[1].w);  // near-horizontal or thin
        std::vector<ScreenTriangle> pieces;
        setup_triangle(clip, 0, width, height, pieces);
        for (const ScreenTriangle& t : pieces) {
            ++triangles_drawn;
            std::vector<int> hits(std::size_t(width) * height, 0);
            const int band = 1 + trial % 16;
            for (int row = 0; row < height; row += band)
                rasterize_spans(t, row, std::min(height, row + band), [&](const Span& s) {
                    ASSERT_GE(s.y, row);
                    ASSERT_LT(s.y, row + band);
                    ASSERT_GE(s.count, 1);
                    for (int i = 0; i < s.count; ++i) ++hits[std::size_t(s.y) * width + s.x + i];
                });
            const double area = double(t.x[1] - t.x[0]) * double(t.y[2] - t.y[0]) - double(t.y[1] - t.y[0]) * double(t.x[2] - t.x[0]);
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    const bool inside = covers_by_edge_functions(t, x, y);
                    ASSERT_EQ(hits[std::size_t(y) * width + x], inside ? 1 : 0) << "trial " << trial << " pixel " << x << "," << y;
                    covered += inside;
                }
            // The planes at every covered pixel, by the per-pixel form of the rasteriser.
            rasterize(t, 0, height, [&](const Coverage& c) {
                const double px = (c.x + 0.5) * kSubpixel, py = (c.y + 0.5) * kSubpixel;
                const auto edge = [&](int j, int k) {  // twice the signed area of (vertex j, vertex k, pixel)
                    return (double(t.x[k]) - double(t.x[j])) * (py - double(t.y[j])) - (double(t.y[k]) - double(t.y[j])) * (px - double(t.x[j]));
                };
                const double l1 = edge(2, 0) / area, l2 = edge(0, 1) / area;
                // Float rounding, and the top-left rule's bias of one unit in w on the other edges.
                const double tolerance = 2e-6 * (1.0 + std::abs(l1) + std::abs(l2)) + 1.0 / std::abs(area);
                ASSERT_NEAR(c.l1, l1, tolerance) << trial;
                ASSERT_NEAR(c.l2, l2, tolerance) << trial;
                ASSERT_NEAR(c.l0 + c.l1 + c.l2, 1.0f, 1e-5f);
                // 1/w on the plane through the vertices' 1/w, at the span's own barycentrics.
                const double inv_w = double(c.l0) * t.inv_w[0] + double(c.l1) * t.inv_w[1] + double(c.l2) * t.inv_w[2];
                ASSERT_NEAR(c.inv_w, inv_w, 1e-5 * inv_w) << trial;
            });
        }
    }
    EXPECT_GT(triangles_drawn, 800);
    EXPECT_GT(covered, 500000);
}

}  // namespace
}  // namespace shadelab
