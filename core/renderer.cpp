#include "core/renderer.h"

#include "core/camera.h"
#include "core/thread_pool.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <functional>

namespace shadelab {

namespace {

constexpr int kBandRows = 16;                  // rows per unit of parallel raster work
constexpr std::size_t kMaxVertexGrain = 4096;  // at most this many vertices per unit of parallel vertex work
constexpr std::size_t kMaxTriangleGrain = 8192;

// Runs body(i) for i in [0, count), on the pool when there is one. The body is
// passed by reference so that no std::function allocates per frame.
template <class Body>
void parallel(ThreadPool* pool, std::size_t count, Body&& body) {
    if (pool) {
        pool->parallel_for(count, std::function<void(std::size_t)>(std::ref(body)));
    } else {
        for (std::size_t i = 0; i < count; ++i) body(i);
    }
}

// Splits [0, n) into chunks of about `grain` for parallel loops.
std::size_t chunk_count(std::size_t n, std::size_t grain) { return (n + grain - 1) / grain; }

// A grain that gives every worker about four chunks of a small mesh (so that the
// default 9024-triangle sphere does not run on one core), and at most `largest`.
std::size_t grain_for(std::size_t n, std::size_t workers, std::size_t largest) {
    return std::clamp<std::size_t>(chunk_count(n, 4 * workers), 256, largest);
}

glm::vec3 unit_or(glm::vec3 v, glm::vec3 fallback) {
    const float len = glm::length(v);
    return len > 0.0f && std::isfinite(len) ? v / len : fallback;
}

}  // namespace

const Image& Renderer::render(const Material& material, const Scene& scene, const Mesh& mesh) {
    const RenderSettings& settings = scene.render;
    const int width = settings.width, height = settings.height;
    prepare_shading(material, scene, ctx_);
    const Projection projection = make_projection(scene.camera, width, height);
    const std::size_t vertex_count = mesh.positions.size();
    const std::size_t triangle_count = mesh.triangle_count();

    // Buffers resized in place (every pixel is written below): a vector keeps its
    // capacity, so going back to an earlier, larger size (the editor's coarse and
    // full previews alternate) allocates and faults in nothing new.
    radiance_.width = width;
    radiance_.height = height;
    radiance_.pixels.resize(std::size_t(width) * height);
    depth_.resize(radiance_.pixels.size());
    const std::size_t workers = pool_ ? pool_->size() : 1;
    scratch_.resize(workers);
    for (BandScratch& s : scratch_) {
        s.primitive.resize(std::size_t(kBandRows) * width);
        s.l1.resize(s.primitive.size());
        s.l2.resize(s.primitive.size());
    }

    // Vertex stage: each vertex projected and snapped to pixels once, and Gouraud's lighting at each vertex.
    screen_.resize(vertex_count);
    const bool gouraud = settings.shading == Shading::gouraud;
    if (gouraud) vertex_radiance_.resize(vertex_count);
    const std::size_t vertex_grain = grain_for(vertex_count, workers, kMaxVertexGrain);
    parallel(pool_, chunk_count(vertex_count, vertex_grain), [&](std::size_t chunk) {
        const std::size_t begin = chunk * vertex_grain, end = std::min(vertex_count, begin + vertex_grain);
        for (std::size_t v = begin; v < end; ++v) {
            screen_[v] = project_vertex(projection.to_clip(mesh.positions[v]), width, height);
        }
        if (!gouraud) return;
        ShadingBatch batch;
        for (std::size_t first = begin; first < end; first += ShadingBatch::kCapacity) {
            batch.count = 0;
            const std::size_t last = std::min(end, first + ShadingBatch::kCapacity);
            for (std::size_t v = first; v < last; ++v) batch.push(mesh.positions[v], mesh.normals[v]);
            illuminate_batch(ctx_, batch);
            for (std::size_t v = first; v < last; ++v) vertex_radiance_[v] = batch.radiance(int(v - first));
        }
    });

    // Primitive stage: clip, project and cull each triangle; flat shading's one
    // evaluation per polygon at its centroid with the face normal. Each chunk of
    // triangles then bins its screen triangles into bands of rows, so that bands
    // can be drawn in parallel.
    const std::size_t triangle_grain = grain_for(triangle_count, workers, kMaxTriangleGrain);
    const std::size_t triangle_chunks = chunk_count(triangle_count, triangle_grain);
    const std::size_t band_count = chunk_count(std::size_t(height), kBandRows);
    if (chunks_.size() < triangle_chunks) chunks_.resize(triangle_chunks);
    chunk_count_ = triangle_chunks;
    if (settings.shading == Shading::flat) face_radiance_.resize(triangle_count);
    parallel(pool_, triangle_chunks, [&](std::size_t chunk) {
        std::vector<ScreenTriangle>& pieces = chunks_[chunk].pieces;
        std::vector<Primitive>& out = chunks_[chunk].primitives;
        out.clear();
        const std::size_t end = std::min(triangle_count, (chunk + 1) * triangle_grain);
        for (std::size_t t = chunk * triangle_grain; t < end; ++t) {
            const std::uint32_t* index = &mesh.indices[3 * t];
            const ScreenVertex screen[3] = {screen_[index[0]], screen_[index[1]], screen_[index[2]]};
            pieces.clear();
            if (screen[0].projected && screen[1].projected && screen[2].projected) {
                setup_projected_triangle(screen, static_cast<std::uint32_t>(t), width, height, pieces);
            } else {
                // The few triangles the clipper needs: their clip-space vertices again.
                const glm::vec4 clip[3] = {projection.to_clip(mesh.positions[index[0]]), projection.to_clip(mesh.positions[index[1]]),
                                           projection.to_clip(mesh.positions[index[2]])};
                setup_triangle(clip, static_cast<std::uint32_t>(t), width, height, pieces);
            }
            if (pieces.empty()) continue;
            if (settings.shading == Shading::flat) {
                const glm::vec3 &a = mesh.positions[index[0]], &b = mesh.positions[index[1]], &c = mesh.positions[index[2]];
                const glm::vec3 face_normal = unit_or(glm::cross(b - a, c - a), mesh.normals[index[0]]);
                face_radiance_[t] = illuminate(ctx_, (a + b + c) / 3.0f, face_normal);
            }
            for (const ScreenTriangle& piece : pieces) {
                out.push_back({piece, {}});
                setup_varyings(piece, out.back().varyings, mesh, settings);
            }
        }
        std::vector<std::vector<const Primitive*>>& bins = chunks_[chunk].bins;
        if (bins.size() < band_count) bins.resize(band_count);
        for (std::size_t b = 0; b < band_count; ++b) bins[b].clear();
        for (const Primitive& p : out)
            for (int b = p.triangle.y_min / kBandRows; b <= p.triangle.y_max / kBandRows; ++b) bins[b].push_back(&p);
    });

    // Raster stage: each worker draws bands until none is left.
    std::atomic<std::size_t> next_band{0};
    parallel(pool_, workers, [&](std::size_t worker) {
        for (std::size_t band; (band = next_band++) < band_count;) {
            const int row_begin = static_cast<int>(band) * kBandRows;
            draw_band(row_begin, std::min(height, row_begin + kBandRows), mesh, settings, scratch_[worker]);
        }
    });
    return radiance_;
}

void Renderer::setup_varyings(const ScreenTriangle& t, Varyings& v, const Mesh& mesh,
                              const RenderSettings& settings) const {
    if (settings.shading == Shading::flat) {
        v.base[0] = face_radiance_[t.source];
        v.d1[0] = v.d2[0] = glm::vec3(0.0f);
        return;
    }
    const int attributes = settings.shading == Shading::phong ? 2 : 1;
    const std::uint32_t* vertex = &mesh.indices[3 * t.source];
    for (int a = 0; a < attributes; ++a) {
        const std::vector<glm::vec3>& values =
            settings.shading == Shading::gouraud ? vertex_radiance_ : a == 0 ? mesh.positions : mesh.normals;
        glm::vec3 at[3];  // the attribute at each screen vertex, from the source triangle's vertices
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 b = t.source_bary[k];
            at[k] = b.x * values[vertex[0]] + b.y * values[vertex[1]] + b.z * values[vertex[2]];
            if (settings.perspective_correct) at[k] *= t.inv_w[k];
        }
        v.base[a] = at[0];
        v.d1[a] = at[1] - at[0];
        v.d2[a] = at[2] - at[0];
    }
}

SHADELAB_MULTIVERSIONED
void Renderer::draw_band(int row_begin, int row_end, const Mesh& mesh, const RenderSettings& settings,
                         BandScratch& s) {
    const int width = radiance_.width;
    const std::size_t first = std::size_t(row_begin) * width;
    const std::size_t pixels = std::size_t(row_end - row_begin) * width;
    float* const depth = depth_.data() + first;
    std::fill(depth, depth + pixels, 0.0f);
    std::fill(s.primitive.begin(), s.primitive.begin() + pixels, nullptr);

    // Visibility pass: the z-buffer, and the winning triangle and barycentrics of each
    // pixel, over the band's triangles in mesh order.
    const std::size_t band = std::size_t(row_begin / kBandRows);
    for (std::size_t chunk = 0; chunk < chunk_count_; ++chunk) {
        for (const Primitive* primitive : chunks_[chunk].bins[band]) {
            const ScreenTriangle& t = primitive->triangle;
            rasterize(t, row_begin, row_end, [&](const Coverage& c) {
                // 1/w is linear in screen space: it is both the depth and the perspective weight.
                const float inv_w = c.l0 * t.inv_w[0] + c.l1 * t.inv_w[1] + c.l2 * t.inv_w[2];
                const std::size_t k = std::size_t(c.y - row_begin) * width + c.x;
                if (!(inv_w > depth[k])) return;
                depth[k] = inv_w;
                s.primitive[k] = primitive;
                s.l1[k] = c.l1;
                s.l2[k] = c.l2;
            });
        }
    }

    // Shading pass: the shading model once at each visible pixel. The varyings at a
    // pixel are their plane in screen space, divided by 1/w if perspective-correct.
    const glm::vec3 background(settings.background);
    glm::vec3* const out = radiance_.pixels.data() + first;
    const Primitive* const* const winner = s.primitive.data();
    const float* const l1s = s.l1.data();
    const float* const l2s = s.l2.data();
    const bool perspective = settings.perspective_correct;
    if (settings.shading != Shading::phong) {
        const bool flat = settings.shading == Shading::flat;
        for (std::size_t k = 0; k < pixels; ++k) {
            const Primitive* primitive = winner[k];
            if (!primitive) {
                out[k] = background;
                continue;
            }
            const Varyings& v = primitive->varyings;
            // flat: the face's radiance; Gouraud: the interpolated vertex radiance.
            out[k] = flat ? v.base[0] : (v.base[0] + l1s[k] * v.d1[0] + l2s[k] * v.d2[0]) * (perspective ? 1.0f / depth[k] : 1.0f);
        }
        return;
    }
    // Phong shading: the interpolated position and normal (renormalised in the batch), and
    // the full equation per pixel, in batches. The normal's scale does not matter, so it
    // skips the division by 1/w.
    ShadingBatch& batch = s.batch;
    int count = 0;
    for (std::size_t k = 0; k < pixels; ++k) {
        const Primitive* primitive = winner[k];
        if (!primitive) {
            out[k] = background;
            continue;
        }
        const Varyings& v = primitive->varyings;
        const float l1 = l1s[k], l2 = l2s[k];
        const float to_world = perspective ? 1.0f / depth[k] : 1.0f;
        batch.px[count] = (v.base[0].x + l1 * v.d1[0].x + l2 * v.d2[0].x) * to_world;
        batch.py[count] = (v.base[0].y + l1 * v.d1[0].y + l2 * v.d2[0].y) * to_world;
        batch.pz[count] = (v.base[0].z + l1 * v.d1[0].z + l2 * v.d2[0].z) * to_world;
        glm::vec3 n(v.base[1].x + l1 * v.d1[1].x + l2 * v.d2[1].x, v.base[1].y + l1 * v.d1[1].y + l2 * v.d2[1].y,
                    v.base[1].z + l1 * v.d1[1].z + l2 * v.d2[1].z);
        const float n2 = glm::dot(n, n);
        if (!(n2 > 0.0f && n2 <= FLT_MAX)) n = mesh.normals[mesh.indices[3 * primitive->triangle.source]];  // normals cancelled out
        batch.nx[count] = n.x;
        batch.ny[count] = n.y;
        batch.nz[count] = n.z;
        s.batch_pixel[count] = static_cast<std::uint32_t>(first + k);
        if (++count == ShadingBatch::kCapacity) {
            batch.count = count;
            flush_batch(s);
            count = 0;
        }
    }
    batch.count = count;
    flush_batch(s);
}

void Renderer::flush_batch(BandScratch& s) {
    if (s.batch.count == 0) return;
    illuminate_batch(ctx_, s.batch);
    for (int i = 0; i < s.batch.count; ++i) radiance_.pixels[s.batch_pixel[i]] = s.batch.radiance(i);
    s.batch.count = 0;
}

float largest_channel(const Image& image) {
    float largest = 0.0f;
    for (const glm::vec3& p : image.pixels) largest = std::max({largest, p.x, p.y, p.z});
    return largest;
}

void apply_overflow_in_place(Image& image, Overflow overflow) {
    if (overflow == Overflow::clamp) {
        for (glm::vec3& p : image.pixels) p = glm::clamp(p, 0.0f, 1.0f);
        return;
    }
    // Normalise: scale the whole image by its largest channel value.
    const float largest = largest_channel(image);
    if (largest > 0.0f)
        for (glm::vec3& p : image.pixels) p = glm::clamp(p / largest, 0.0f, 1.0f);
}

Image apply_overflow(const Image& radiance, Overflow overflow) {
    Image out = radiance;
    apply_overflow_in_place(out, overflow);
    return out;
}

}  // namespace shadelab
