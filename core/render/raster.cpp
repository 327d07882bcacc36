#include "core/render/raster.h"

#include <cmath>

namespace shadelab {

namespace {

struct ClipVertex {
    glm::vec4 clip;
    glm::vec3 bary;  // within the source triangle
};

// Sutherland-Hodgman against one plane, given as the signed distance of a vertex
// (>= 0 keeps it). The clipped polygon of a triangle by 5 planes has at most 8 vertices.
template <class Distance>
int clip_polygon(const ClipVertex* in, int count, ClipVertex* out, Distance distance) {
    int n = 0;
    for (int i = 0; i < count; ++i) {
        const ClipVertex& a = in[i];
        const ClipVertex& b = in[(i + 1) % count];
        const float da = distance(a.clip), db = distance(b.clip);
        if (da >= 0.0f) out[n++] = a;
        if ((da >= 0.0f) != (db >= 0.0f)) {
            const float t = da / (da - db);
            out[n++] = {a.clip + t * (b.clip - a.clip), a.bary + t * (b.bary - a.bary)};
        }
    }
    return n;
}

// Keep screen coordinates within +-2^18 pixels so the integer edge functions cannot overflow.
float guard_band(int width, int height) { return std::max(1.0f, 262144.0f / static_cast<float>(std::max(width, height))); }

bool inside_guard_band(const glm::vec4& c, float guard) {
    return !(!(c.w >= kNearPlane) || std::abs(c.x) > guard * c.w || std::abs(c.y) > guard * c.w);
}

// Projects to pixels (y down) and snaps to the subpixel grid.
void snap(const glm::vec4& c, int width, int height, std::int64_t& sx, std::int64_t& sy, float& inv_w) {
    inv_w = 1.0f / c.w;
    const double x = (static_cast<double>(c.x) * inv_w + 1.0) * 0.5 * width;
    const double y = (1.0 - static_cast<double>(c.y) * inv_w) * 0.5 * height;
    // Round to the nearest subpixel (llrint inlines to one instruction; raster.cpp is built without errno).
    sx = std::llrint(x * kSubpixel);
    sy = std::llrint(y * kSubpixel);
}

// Appends the screen triangle of snapped vertices v[0], v[1], v[2] (counter-clockwise
// with y up) unless it faces away (and is not two-sided) or its bounding box holds no
// pixel centre.
[[gnu::always_inline]] inline void emit_triangle(const std::int64_t* sx, const std::int64_t* sy, const float* inv_w, const glm::vec3* bary,
                   const int (&vertex)[3], std::uint32_t source, int width, int height, std::vector<ScreenTriangle>& out,
                   bool two_sided) {
    int v[3] = {vertex[0], vertex[1], vertex[2]};
    const std::int64_t edge = (sx[v[1]] - sx[v[0]]) * (sy[v[2]] - sy[v[0]]) - (sy[v[1]] - sy[v[0]]) * (sx[v[2]] - sx[v[0]]);
    // Counter-clockwise with y up is negative with y down; positive faces away.
    const bool back = edge > 0;
    if (edge == 0 || (back && !two_sided)) return;
    if (!back) std::swap(v[1], v[2]);  // the rasterizer wants a positive area
    const std::int64_t min_x = std::min({sx[v[0]], sx[v[1]], sx[v[2]]}), max_x = std::max({sx[v[0]], sx[v[1]], sx[v[2]]});
    const std::int64_t min_y = std::min({sy[v[0]], sy[v[1]], sy[v[2]]}), max_y = std::max({sy[v[0]], sy[v[1]], sy[v[2]]});
    // The pixels whose centres (x + 1/2, y + 1/2) can lie inside.
    const std::int64_t half = kSubpixel / 2;
    const int x_min = static_cast<int>(std::max<std::int64_t>(0, floor_div(min_x - half + kSubpixel - 1, kSubpixel)));
    const int y_min = static_cast<int>(std::max<std::int64_t>(0, floor_div(min_y - half + kSubpixel - 1, kSubpixel)));
    const int x_max = static_cast<int>(std::min<std::int64_t>(width - 1, floor_div(max_x - half, kSubpixel)));
    const int y_max = static_cast<int>(std::min<std::int64_t>(height - 1, floor_div(max_y - half, kSubpixel)));
    if (x_min > x_max || y_min > y_max) return;
    ScreenTriangle& t = out.emplace_back();
    for (int k = 0; k < 3; ++k) {
        t.x[k] = sx[v[k]];
        t.y[k] = sy[v[k]];
        t.inv_w[k] = inv_w[v[k]];
        t.source_bary[k] = bary[v[k]];
    }
    t.source = source;
    t.x_min = x_min, t.y_min = y_min, t.x_max = x_max, t.y_max = y_max;
    t.back = back;
}

const glm::vec3 kCorners[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

}  // namespace

ScreenVertex project_vertex(const glm::vec4& clip, int width, int height) {
    ScreenVertex v{0, 0, 0.0f, inside_guard_band(clip, guard_band(width, height))};
    if (v.projected) {
        std::int64_t x = 0, y = 0;
        snap(clip, width, height, x, y, v.inv_w);
        v.x = static_cast<std::int32_t>(x);  // within +-2^26: see ScreenVertex
        v.y = static_cast<std::int32_t>(y);
    }
    return v;
}

void setup_projected_triangle(const ScreenVertex vertex[3], std::uint32_t source, int width, int height,
                              std::vector<ScreenTriangle>& out, bool two_sided) {
    const std::int64_t sx[3] = {vertex[0].x, vertex[1].x, vertex[2].x};
    const std::int64_t sy[3] = {vertex[0].y, vertex[1].y, vertex[2].y};
    const float inv_w[3] = {vertex[0].inv_w, vertex[1].inv_w, vertex[2].inv_w};
    emit_triangle(sx, sy, inv_w, kCorners, {0, 1, 2}, source, width, height, out, two_sided);
}

void setup_triangle(const glm::vec4 clip[3], std::uint32_t source, int width, int height,
                    std::vector<ScreenTriangle>& out, bool two_sided) {
    const float guard = guard_band(width, height);
    ClipVertex buffer_a[12], buffer_b[12];
    for (int i = 0; i < 3; ++i) buffer_a[i] = {clip[i], kCorners[i]};
    int count = 3;
    ClipVertex* polygon = buffer_a;
    if (!(inside_guard_band(clip[0], guard) && inside_guard_band(clip[1], guard) && inside_guard_band(clip[2], guard))) {
        ClipVertex* scratch = buffer_b;
        const auto apply = [&](auto distance) {
            count = clip_polygon(polygon, count, scratch, distance);
            std::swap(polygon, scratch);
        };
        apply([](const glm::vec4& c) { return c.w - kNearPlane; });
        if (count >= 3) apply([guard](const glm::vec4& c) { return guard * c.w - c.x; });
        if (count >= 3) apply([guard](const glm::vec4& c) { return guard * c.w + c.x; });
        if (count >= 3) apply([guard](const glm::vec4& c) { return guard * c.w - c.y; });
        if (count >= 3) apply([guard](const glm::vec4& c) { return guard * c.w + c.y; });
        if (count < 3) return;
    }
    std::int64_t sx[12], sy[12];
    float inv_w[12];
    glm::vec3 bary[12];
    for (int i = 0; i < count; ++i) {
        snap(polygon[i].clip, width, height, sx[i], sy[i], inv_w[i]);
        bary[i] = polygon[i].bary;
    }
    // Fan-triangulate the clipped polygon.
    for (int i = 1; i + 1 < count; ++i) emit_triangle(sx, sy, inv_w, bary, {0, i, i + 1}, source, width, height, out, two_sided);
}

}  // namespace shadelab
