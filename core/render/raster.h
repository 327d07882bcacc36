// Triangle set-up and scan conversion: clipping, projection to pixels,
// back-face culling, edge functions with a top-left fill rule.
//
// Vertices are snapped to 1/256 of a pixel and the edge functions are
// evaluated exactly in 64-bit integers, so two triangles sharing an edge
// never both cover, nor both miss, a pixel centre on it.
#pragma once

#include "core/model/camera.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace shadelab {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixel = std::int64_t{1} << kSubpixelBits;

// floor(n / d) for d > 0 (C++'s / truncates toward zero).
inline std::int64_t floor_div(std::int64_t n, std::int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }

// A clipped triangle in pixel space. Its vertices carry their barycentric
// coordinates in the source mesh triangle, so every attribute is interpolated
// from the source triangle's own vertices however the clipper cut it.
struct ScreenTriangle {
    std::int64_t x[3], y[3];   // fixed point, kSubpixelBits fractional bits, y down
    float inv_w[3];            // 1 / w: interpolated linearly in screen space
    glm::vec3 source_bary[3];  // barycentric coordinates within the source triangle
    std::uint32_t source;      // index of the source triangle in the mesh
    int x_min, y_min, x_max, y_max;  // pixel bounding box, inclusive, inside the viewport
    bool back = false;         // the source triangle faces away (kept only when two-sided)
};

// Clips the triangle (clip-space vertices, counter-clockwise when front-facing)
// to the near plane and a guard band, culls it if it faces away (unless two_sided:
// then it is kept, marked `back`), and appends the resulting screen triangles (none,
// one or a small fan) to `out`.
void setup_triangle(const glm::vec4 clip[3], std::uint32_t source, int width, int height,
                    std::vector<ScreenTriangle>& out, bool two_sided = false);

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
                              std::vector<ScreenTriangle>& out, bool two_sided = false);

// One row's run of covered pixel centres: pixels x .. x + count - 1 of row y, and
// the planes the triangle interpolates along it. The screen-space barycentrics l1,
// l2 (l0 = 1 - l1 - l2) and 1/w (linear in screen space: both the depth and the
// perspective weight) at pixel x + i are value + i * step.
struct Span {
    int y, x, count;
    float l1, l2, inv_w;     // at pixel x
    float dl1, dl2, dinv_w;  // per pixel to the right, the same for every span of a triangle
    float l1_at(int i) const { return l1 + static_cast<float>(i) * dl1; }
    float l2_at(int i) const { return l2 + static_cast<float>(i) * dl2; }
    float inv_w_at(int i) const { return inv_w + static_cast<float>(i) * dinv_w; }
};

// Calls span(const Span&) for each row of [row_begin, row_end) in which the triangle
// covers pixel centres under the top-left rule, top to bottom. The triangle is
// convex, so a row's covered centres are one span; its ends are solved exactly from
// the integer edge functions, with one division per edge for the first row (and one
// more for the row step) and none per row after it.
template <class SpanFn>
[[gnu::always_inline]] inline void rasterize_spans(const ScreenTriangle& t, int row_begin, int row_end, SpanFn&& span) {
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
    // Pixel x_min + dx of a row is inside edge i when w_i + a_i S dx >= 0 (S = kSubpixel):
    // for a_i > 0, dx >= ceil(-w_i / (a_i S)) = -floor(w_i / (a_i S)); for a_i < 0,
    // dx <= floor(w_i / (-a_i S)); for a_i = 0, the whole row is in or out. So each
    // sloped edge bounds the span by q = floor(w_i / |a_i S|), kept exactly as a quotient
    // and a remainder 0 <= r < |a_i S| that step with the row (w_i grows by b_i S) like
    // Bresenham's line: no division per row. A box one pixel wide (most triangles of a
    // dense mesh) needs no division at all: its pixel is inside when all three w_i >= 0.
    const int columns = t.x_max - t.x_min;
    std::int64_t divisor[3] = {1, 1, 1}, q[3] = {}, r[3] = {}, dq[3] = {}, dr[3] = {};
    if (columns > 0) {
        for (int i = 0; i < 3; ++i) {
            divisor[i] = a[i] == 0 ? 1 : (a[i] > 0 ? a[i] : -a[i]) * kSubpixel;
            q[i] = a[i] == 0 ? row_w[i] : floor_div(row_w[i], divisor[i]);
            r[i] = row_w[i] - q[i] * divisor[i];
            if (y1 > y0) {  // the row step, only for triangles with more rows than one here
                dq[i] = a[i] == 0 ? b[i] * kSubpixel : floor_div(b[i] * kSubpixel, divisor[i]);
                dr[i] = b[i] * kSubpixel - dq[i] * divisor[i];
            }
        }
    }
    // The planes: l1 = w1 / area, l2 = w2 / area, and 1/w = l0 w0' + l1 w1' + l2 w2'
    // (w' the vertices' 1/w), with area twice the triangle's area (edge 0 at vertex 0).
    // Set up at the first span: most triangles of a dense mesh cover no pixel centre.
    Span s{};
    float inv = 0.0f, dinv_w1 = 0.0f, dinv_w2 = 0.0f;
    bool planes = false;
    for (int y = y0; y <= y1; ++y) {
        std::int64_t lo = 0, hi = columns;
        if (columns == 0) {
            if ((row_w[0] < 0) | (row_w[1] < 0) | (row_w[2] < 0)) hi = -1;
        } else {
            for (int i = 0; i < 3; ++i) {
                if (a[i] > 0) lo = std::max(lo, -q[i]);
                else if (a[i] < 0) hi = std::min(hi, q[i]);
                else if (q[i] < 0) hi = -1;  // a horizontal edge: q is w itself
            }
        }
        if (lo <= hi) {
            if (!planes) {
                const double area = static_cast<double>(a[0]) * (t.x[0] - t.x[1]) + static_cast<double>(b[0]) * (t.y[0] - t.y[1]);
                inv = static_cast<float>(1.0 / area);
                dinv_w1 = t.inv_w[1] - t.inv_w[0], dinv_w2 = t.inv_w[2] - t.inv_w[0];
                s.dl1 = static_cast<float>(a[1] * kSubpixel) * inv;
                s.dl2 = static_cast<float>(a[2] * kSubpixel) * inv;
                s.dinv_w = s.dl1 * dinv_w1 + s.dl2 * dinv_w2;
                planes = true;
            }
            s.y = y;
            s.x = t.x_min + static_cast<int>(lo);
            s.count = static_cast<int>(hi - lo + 1);
            // At the first covered pixel, from the exact edge functions there.
            s.l1 = static_cast<float>(row_w[1] + a[1] * kSubpixel * lo) * inv;
            s.l2 = static_cast<float>(row_w[2] + a[2] * kSubpixel * lo) * inv;
            s.inv_w = t.inv_w[0] + s.l1 * dinv_w1 + s.l2 * dinv_w2;
            span(static_cast<const Span&>(s));
        }
        for (int i = 0; i < 3; ++i) {
            row_w[i] += b[i] * kSubpixel;
            q[i] += dq[i];
            r[i] += dr[i];
            // Carry when r >= divisor, without a branch (it would be taken at random): the
            // mask is all ones then, else 0. A horizontal edge, or a one-column box, has
            // r = dr = 0 < divisor = 1.
            const std::int64_t carry = ~((r[i] - divisor[i]) >> 63);
            q[i] -= carry;
            r[i] -= divisor[i] & carry;
        }
    }
}

// A covered pixel centre and its screen-space barycentrics and 1/w, as the span
// holding it gives them.
struct Coverage {
    int x, y;
    float l0, l1, l2;  // sum to 1
    float inv_w;
};

// rasterize_spans one pixel at a time: fragment(Coverage) for each covered pixel
// centre of rows [row_begin, row_end), row by row, left to right.
template <class Fragment>
void rasterize(const ScreenTriangle& t, int row_begin, int row_end, Fragment&& fragment) {
    rasterize_spans(t, row_begin, row_end, [&](const Span& s) {
        for (int i = 0; i < s.count; ++i) {
            const float l1 = s.l1_at(i), l2 = s.l2_at(i);
            fragment(Coverage{s.x + i, s.y, 1.0f - l1 - l2, l1, l2, s.inv_w_at(i)});
        }
    });
}

}  // namespace shadelab
