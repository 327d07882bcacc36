#include "core/renderer.h"

#include "core/camera.h"
#include "core/thread_pool.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace {

constexpr int kBandRows = 16;  // rows per unit of parallel raster work

void parallel(ThreadPool* pool, std::size_t count, const std::function<void(std::size_t)>& body) {
    if (pool) {
        pool->parallel_for(count, body);
    } else {
        for (std::size_t i = 0; i < count; ++i) body(i);
    }
}

// Splits [0, n) into chunks of about `grain` for parallel loops.
std::size_t chunk_count(std::size_t n, std::size_t grain) { return (n + grain - 1) / grain; }

glm::vec3 unit_or(glm::vec3 v, glm::vec3 fallback) {
    const float len = glm::length(v);
    return len > 0.0f && std::isfinite(len) ? v / len : fallback;
}

}  // namespace

const Image& Renderer::render(const Material& material, const Scene& scene, const Mesh& mesh) {
    const RenderSettings& settings = scene.render;
    const int width = settings.width, height = settings.height;
    const ShadingContext ctx = prepare_shading(material, scene);
    const Projection projection = make_projection(scene.camera, width, height);
    const std::size_t vertex_count = mesh.positions.size();
    const std::size_t triangle_count = mesh.triangle_count();

    if (radiance_.width != width || radiance_.height != height) {
        radiance_ = Image(width, height);
        depth_.assign(std::size_t(width) * height, 0.0f);
    }
    std::fill(radiance_.pixels.begin(), radiance_.pixels.end(), glm::vec3(settings.background));
    std::fill(depth_.begin(), depth_.end(), 0.0f);

    // Vertex stage: clip-space positions, and Gouraud's lighting at each vertex.
    clip_.resize(vertex_count);
    if (settings.shading == Shading::gouraud) vertex_radiance_.resize(vertex_count);
    parallel(pool_, chunk_count(vertex_count, 4096), [&](std::size_t chunk) {
        const std::size_t end = std::min(vertex_count, (chunk + 1) * 4096);
        for (std::size_t v = chunk * 4096; v < end; ++v) {
            clip_[v] = projection.to_clip(mesh.positions[v]);
            if (settings.shading == Shading::gouraud)
                vertex_radiance_[v] = illuminate(ctx, mesh.positions[v], mesh.normals[v]);
        }
    });

    // Primitive stage: clip, project and cull each triangle; flat shading's one
    // evaluation per polygon at its centroid with the face normal.
    constexpr std::size_t kTriangleGrain = 8192;
    const std::size_t triangle_chunks = chunk_count(triangle_count, kTriangleGrain);
    if (chunk_triangles_.size() < triangle_chunks) chunk_triangles_.resize(triangle_chunks);
    if (settings.shading == Shading::flat) face_radiance_.resize(triangle_count);
    parallel(pool_, triangle_chunks, [&](std::size_t chunk) {
        std::vector<ScreenTriangle>& out = chunk_triangles_[chunk];
        out.clear();
        const std::size_t end = std::min(triangle_count, (chunk + 1) * kTriangleGrain);
        for (std::size_t t = chunk * kTriangleGrain; t < end; ++t) {
            const std::uint32_t* index = &mesh.indices[3 * t];
            const glm::vec4 clip[3] = {clip_[index[0]], clip_[index[1]], clip_[index[2]]};
            const std::size_t before = out.size();
            setup_triangle(clip, static_cast<std::uint32_t>(t), width, height, out);
            if (settings.shading == Shading::flat && out.size() != before) {
                const glm::vec3 &a = mesh.positions[index[0]], &b = mesh.positions[index[1]], &c = mesh.positions[index[2]];
                const glm::vec3 face_normal = unit_or(glm::cross(b - a, c - a), mesh.normals[index[0]]);
                face_radiance_[t] = illuminate(ctx, (a + b + c) / 3.0f, face_normal);
            }
        }
    });
    triangles_.clear();
    for (std::size_t c = 0; c < triangle_chunks; ++c)
        triangles_.insert(triangles_.end(), chunk_triangles_[c].begin(), chunk_triangles_[c].end());

    // Bin the screen triangles into bands of rows, so that bands can be drawn in parallel.
    const std::size_t band_count = chunk_count(std::size_t(height), kBandRows);
    if (bins_.size() < band_count) bins_.resize(band_count);
    for (std::size_t b = 0; b < band_count; ++b) bins_[b].clear();
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
        const ScreenTriangle& t = triangles_[i];
        for (int b = t.y_min / kBandRows; b <= t.y_max / kBandRows; ++b) bins_[b].push_back(static_cast<std::uint32_t>(i));
    }

    // Raster stage: z-buffer test, then the shading model at each visible pixel.
    const bool perspective = settings.perspective_correct;
    parallel(pool_, band_count, [&](std::size_t band) {
        const int row_begin = static_cast<int>(band) * kBandRows;
        const int row_end = std::min(height, row_begin + kBandRows);
        for (std::uint32_t index : bins_[band]) {
            const ScreenTriangle& t = triangles_[index];
            const std::uint32_t* vertex = &mesh.indices[3 * t.source];
            rasterize(t, row_begin, row_end, [&](const Coverage& c) {
                // 1/w is linear in screen space: it is both the depth and the perspective weight.
                const float inv_w = c.l0 * t.inv_w[0] + c.l1 * t.inv_w[1] + c.l2 * t.inv_w[2];
                float& depth = depth_[std::size_t(c.y) * width + c.x];
                if (!(inv_w > depth)) return;
                depth = inv_w;
                glm::vec3& out = radiance_.at(c.x, c.y);
                if (settings.shading == Shading::flat) {
                    out = face_radiance_[t.source];
                    return;
                }
                // Barycentrics in the source triangle: perspective-correct (weighted by 1/w) or in screen space.
                glm::vec3 weights(c.l0, c.l1, c.l2);
                if (perspective) weights = weights * glm::vec3(t.inv_w[0], t.inv_w[1], t.inv_w[2]) / inv_w;
                const glm::vec3 bary = weights.x * t.source_bary[0] + weights.y * t.source_bary[1] + weights.z * t.source_bary[2];
                if (settings.shading == Shading::gouraud) {
                    out = bary.x * vertex_radiance_[vertex[0]] + bary.y * vertex_radiance_[vertex[1]] +
                          bary.z * vertex_radiance_[vertex[2]];
                    return;
                }
                // Phong shading: the interpolated normal, renormalised, and the full equation per pixel.
                const glm::vec3 p = bary.x * mesh.positions[vertex[0]] + bary.y * mesh.positions[vertex[1]] +
                                    bary.z * mesh.positions[vertex[2]];
                const glm::vec3 n = bary.x * mesh.normals[vertex[0]] + bary.y * mesh.normals[vertex[1]] +
                                    bary.z * mesh.normals[vertex[2]];
                out = illuminate(ctx, p, unit_or(n, mesh.normals[vertex[0]]));
            });
        }
    });
    return radiance_;
}

Image apply_overflow(const Image& radiance, Overflow overflow) {
    Image out = radiance;
    if (overflow == Overflow::clamp) {
        for (glm::vec3& p : out.pixels) p = glm::clamp(p, 0.0f, 1.0f);
        return out;
    }
    // Normalise: scale the whole image by its largest channel value.
    float largest = 0.0f;
    for (const glm::vec3& p : out.pixels) largest = std::max({largest, p.x, p.y, p.z});
    if (largest > 0.0f)
        for (glm::vec3& p : out.pixels) p = glm::clamp(p / largest, 0.0f, 1.0f);
    return out;
}

}  // namespace shadelab
