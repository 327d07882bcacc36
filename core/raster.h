// Triangle set-up and scan conversion: clipping, projection to pixels,
// back-face culling, edge functions with a top-left fill rule.
//
// Vertices are snapped to 1/256 of a pixel and the edge functions are
// evaluated exactly in 64-bit integers, so two triangles sharing an edge
// never both cover, nor both miss, a pixel centre on it.
#pragma once

#include "core/camera.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace shadelab {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixel = std::int64_t{1} << kSubpixelBits;

// A clipped triangle in pixel space. Its vertices carry their barycentric
// coordinates in the source mesh triangle, so every attribute is interpolated
// from the source triangle's own vertices however the clipper cut it.
struct ScreenTriangle {
    std::int64_t x[3], y[3];   // fixed point, kSubpixelBits fractional bits, y down
    float inv_w[3];            // 1 / w: interpolated linearly in screen space
    glm::vec3 source_bary[3];  // barycentric coordinates within the source triangle
    std::uint32_t source;      // index of the source triangle in the mesh
    int x_min, y_min, x_max, y_max;  // pixel bounding box, inclusive, inside the viewport
};

// Clips the triangle (clip-space vertices, counter-clockwise when front-facing)
// to the near plane and a guard band, culls it if it faces away, and appends
// the resulting screen triangles (none, one or a small fan) to `out`.
void setup_triangle(const glm::vec4 clip[3], std::uint32_t source, int width, int height,
                    std::vector<ScreenTriangle>& out);

// A vertex projected to pixels and snapped exactly as setup_triangle does it,
// when it needs no clipping (in front of the near plane, inside the guard band).
// The renderer projects each vertex once and sets up the triangles whose three
// vertices are projected from them, rather than projecting each vertex once per
// triangle that uses it (about six times in a closed mesh).
// 16 bytes, so that the vertex stage of a million-vertex mesh writes 16 MB rather than
// 24 MB, and the triangles read them back from fewer cache lines. Inside the guard band
// (+-2^18 pixels around a viewport of at most kMaxImageSide) the coordinates fit 32 bits.
struct ScreenVertex {
    std::int32_t x, y;  // fixed point, kSubpixelBits fractional bits, y down
    float inv_w;
    bool projected;     // false: a triangle using it goes through setup_triangle's clipper
};
ScreenVertex project_vertex(const glm::vec4& clip, int width, int height);

// setup_triangle for a triangle whose three vertices are all `projected`: the same
// screen triangle, or none if it faces away or covers no pixel centre.
void setup_projected_triangle(const ScreenVertex vertex[3], std::uint32_t source, int width, int height,
                              std::vector<ScreenTriangle>& out);

// Screen-space barycentrics of a covered pixel centre.
struct Coverage {
    int x, y;
    float l0, l1, l2;  // sum to 1
};

// Calls fragment(Coverage) for each pixel centre of rows [row_begin, row_end)
// that the triangle covers under the top-left rule, row by row, left to right.
template <class Fragment>
void rasterize(const ScreenTriangle& t, int row_begin, int row_end, Fragment&& fragment) {
    const int y0 = std::max(t.y_min, row_begin), y1 = std::min(t.y_max, row_end - 1);
    if (y0 > y1) return;
    // Edge i is opposite vertex i: from vertex i+1 to vertex i+2. Its function
    // w_i(x, y) = a_i (x - x_j) + b_i (y - y_j) is >= 0 inside.
    std::int64_t a[3], b[3], row_w[3];
    const std::int64_t px0 = std::int64_t{t.x_min} * kSubpixel + kSubpixel / 2;
    const std::int64_t py0 = std::int64_t{y0} * kSubpixel + kSubpixel / 2;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        a[i] = t.y[j] - t.y[k];
        b[i] = t.x[k] - t.x[j];
        // A pixel centre exactly on an edge belongs to the triangle only if the edge is top or left.
        const bool top_left = a[i] > 0 || (a[i] == 0 && b[i] > 0);
        row_w[i] = a[i] * (px0 - t.x[j]) + b[i] * (py0 - t.y[j]) - (top_left ? 0 : 1);
    }
    // Twice the triangle's area: edge 0's function at vertex 0.
    const double area = static_cast<double>(a[0]) * (t.x[0] - t.x[1]) + static_cast<double>(b[0]) * (t.y[0] - t.y[1]);
    const float inv = static_cast<float>(1.0 / area);
    const int columns = t.x_max - t.x_min;
    for (int y = y0; y <= y1; ++y, row_w[0] += b[0] * kSubpixel, row_w[1] += b[1] * kSubpixel, row_w[2] += b[2] * kSubpixel) {
        // The triangle is convex, so the covered pixels of a row are one span [lo, hi]
        // of offsets from x_min: solve w_i + a_i S dx >= 0 for each edge, exactly.
        std::int64_t lo = 0, hi = columns;
        for (int i = 0; i < 3; ++i) {
            const std::int64_t step = a[i] * kSubpixel, w = row_w[i];
            if (step > 0) {
                if (w < 0) lo = std::max(lo, (-w + step - 1) / step);  // ceil(-w / step)
            } else if (step < 0) {
                hi = w < 0 ? -1 : std::min(hi, w / -step);  // floor(w / -step)
            } else if (w < 0) {
                hi = -1;
            }
        }
        if (lo > hi) continue;
        std::int64_t w1 = row_w[1] + a[1] * kSubpixel * lo, w2 = row_w[2] + a[2] * kSubpixel * lo;
        for (int x = t.x_min + int(lo); x <= t.x_min + int(hi); ++x, w1 += a[1] * kSubpixel, w2 += a[2] * kSubpixel) {
            const float l1 = static_cast<float>(w1) * inv, l2 = static_cast<float>(w2) * inv;
            fragment(Coverage{x, y, 1.0f - l1 - l2, l1, l2});
        }
    }
}

}  // namespace shadelab
