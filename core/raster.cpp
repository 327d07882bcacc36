#include "core/raster.h"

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

std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

void setup_triangle(const glm::vec4 clip[3], std::uint32_t source, int width, int height,
                    std::vector<ScreenTriangle>& out) {
    // Keep screen coordinates within +-2^18 pixels so the integer edge functions cannot overflow.
    const float guard = std::max(1.0f, 262144.0f / static_cast<float>(std::max(width, height)));

    ClipVertex buffer_a[12], buffer_b[12];
    buffer_a[0] = {clip[0], {1, 0, 0}};
    buffer_a[1] = {clip[1], {0, 1, 0}};
    buffer_a[2] = {clip[2], {0, 0, 1}};
    int count = 3;
    const bool inside_guard_band = [&] {
        for (int i = 0; i < 3; ++i) {
            const glm::vec4& c = clip[i];
            if (!(c.w >= kNearPlane) || std::abs(c.x) > guard * c.w || std::abs(c.y) > guard * c.w) return false;
        }
        return true;
    }();
    ClipVertex* polygon = buffer_a;
    if (!inside_guard_band) {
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

    // Project to pixels (y down) and snap to the subpixel grid.
    std::int64_t sx[12], sy[12];
    float inv_w[12];
    for (int i = 0; i < count; ++i) {
        const glm::vec4& c = polygon[i].clip;
        inv_w[i] = 1.0f / c.w;
        const double x = (static_cast<double>(c.x) * inv_w[i] + 1.0) * 0.5 * width;
        const double y = (1.0 - static_cast<double>(c.y) * inv_w[i]) * 0.5 * height;
        // Round to the nearest subpixel (llrint inlines to one instruction; raster.cpp is built without errno).
        sx[i] = std::llrint(x * kSubpixel);
        sy[i] = std::llrint(y * kSubpixel);
    }

    // Fan-triangulate the clipped polygon.
    for (int i = 1; i + 1 < count; ++i) {
        int v[3] = {0, i, i + 1};
        const std::int64_t edge = (sx[v[1]] - sx[v[0]]) * (sy[v[2]] - sy[v[0]]) -
                                  (sy[v[1]] - sy[v[0]]) * (sx[v[2]] - sx[v[0]]);
        // Counter-clockwise with y up is negative with y down; positive faces away.
        if (edge >= 0) continue;
        std::swap(v[1], v[2]);  // the rasterizer wants a positive area
        ScreenTriangle t;
        std::int64_t min_x = sx[v[0]], max_x = sx[v[0]], min_y = sy[v[0]], max_y = sy[v[0]];
        for (int k = 0; k < 3; ++k) {
            t.x[k] = sx[v[k]];
            t.y[k] = sy[v[k]];
            t.inv_w[k] = inv_w[v[k]];
            t.source_bary[k] = polygon[v[k]].bary;
            min_x = std::min(min_x, t.x[k]);
            max_x = std::max(max_x, t.x[k]);
            min_y = std::min(min_y, t.y[k]);
            max_y = std::max(max_y, t.y[k]);
        }
        // The pixels whose centres (x + 1/2, y + 1/2) can lie inside.
        const std::int64_t half = kSubpixel / 2;
        t.x_min = static_cast<int>(std::max<std::int64_t>(0, floor_div(min_x - half + kSubpixel - 1, kSubpixel)));
        t.y_min = static_cast<int>(std::max<std::int64_t>(0, floor_div(min_y - half + kSubpixel - 1, kSubpixel)));
        t.x_max = static_cast<int>(std::min<std::int64_t>(width - 1, floor_div(max_x - half, kSubpixel)));
        t.y_max = static_cast<int>(std::min<std::int64_t>(height - 1, floor_div(max_y - half, kSubpixel)));
        if (t.x_min > t.x_max || t.y_min > t.y_max) continue;
        t.source = source;
        out.push_back(t);
    }
}

}  // namespace shadelab
