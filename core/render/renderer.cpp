#include "core/render/renderer.h"

#include "core/model/camera.h"
#include "core/render/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <functional>

namespace shadelab {

namespace {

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

}  // namespace

Projection Renderer::begin_frame(const Material& material, const Scene& scene) {
    const RenderSettings& settings = scene.render;
    const int width = settings.width, height = settings.height;
    prepare_shading(material, scene, ctx_);
    frame_width_ = width;
    // Buffers resized in place (every pixel is written below): a vector keeps its
    // capacity, so going back to an earlier, larger size (the editor's coarse and
    // full previews alternate) allocates and faults in nothing new.
    depth_.resize(std::size_t(width) * height);
    const std::size_t workers = pool_ ? pool_->size() : 1;
    scratch_.resize(workers);
    for (BandScratch& s : scratch_) {
        s.depth.resize(std::size_t(kBandRows) * width + kSpanLanes);
        s.varying.resize(Varyings::kMax * s.depth.size());
    }
    return make_projection(scene.camera, width, height);
}

const Image& Renderer::render(const Material& material, const Scene& scene, const Mesh& mesh) {
    const RenderSettings& settings = scene.render;
    const Projection projection = begin_frame(material, scene);
    radiance_.width = settings.width;
    radiance_.height = settings.height;
    radiance_.pixels.resize(std::size_t(settings.width) * settings.height);
    switch (settings.shading) {
    case Shading::flat: render_with(flat_, mesh, settings, projection); break;
    case Shading::gouraud: render_with(gouraud_, mesh, settings, projection); break;
    case Shading::phong: render_with(phong_, mesh, settings, projection); break;
    }
    return radiance_;
}

template <Shading S>
void Renderer::render_visible(const Material& material, const Scene& scene, const Mesh& mesh, TermShading<S>& model) {
    const Projection projection = begin_frame(material, scene);
    render_with(model, mesh, scene.render, projection);
}
template void Renderer::render_visible(const Material&, const Scene&, const Mesh&, TermShading<Shading::flat>&);
template void Renderer::render_visible(const Material&, const Scene&, const Mesh&, TermShading<Shading::gouraud>&);
template void Renderer::render_visible(const Material&, const Scene&, const Mesh&, TermShading<Shading::phong>&);

std::size_t Renderer::allocated_bytes() const {
    std::size_t bytes = radiance_.pixels.capacity() * sizeof(glm::vec3) + depth_.capacity() * sizeof(float) +
                        screen_.capacity() * sizeof(ScreenVertex) + flat_.face_radiance.capacity() * sizeof(glm::vec3) +
                        gouraud_.vertex_radiance.capacity() * sizeof(glm::vec3) + scratch_.capacity() * sizeof(BandScratch);
    for (const BandScratch& s : scratch_) bytes += (s.depth.capacity() + s.varying.capacity()) * sizeof(float);
    for (const Chunk& c : chunks_) {
        bytes += c.triangles.capacity() * sizeof(ScreenTriangle) + c.bins.capacity() * sizeof(c.bins[0]);
        for (const auto& bin : c.bins) bytes += bin.capacity() * sizeof(bin[0]);
    }
    return bytes;
}

template <class Model>
void Renderer::render_with(Model& model, const Mesh& mesh, const RenderSettings& settings, const Projection& projection) {
    const int width = settings.width, height = settings.height;
    const std::size_t vertex_count = mesh.positions.size();
    const std::size_t triangle_count = mesh.triangle_count();
    const std::size_t workers = scratch_.size();
    model.begin_frame(ctx_, mesh);

    // Vertex stage: each vertex projected and snapped to pixels once, and the model's
    // work at the vertices (Gouraud: the equation).
    screen_.resize(vertex_count);
    const std::size_t vertex_grain = grain_for(vertex_count, workers, kMaxVertexGrain);
    parallel(pool_, chunk_count(vertex_count, vertex_grain), [&](std::size_t chunk) {
        const std::size_t begin = chunk * vertex_grain, end = std::min(vertex_count, begin + vertex_grain);
        for (std::size_t v = begin; v < end; ++v) {
            screen_[v] = project_vertex(projection.to_clip(mesh.positions[v]), width, height);
        }
        model.vertex(ctx_, mesh, begin, end);
    });

    // Primitive stage: clip, project and cull each triangle, and the model's work on each
    // that remains (flat: the equation at its centroid). Each chunk of triangles then bins
    // its screen triangles into bands of rows, so that bands can be drawn in parallel.
    const std::size_t triangle_grain = grain_for(triangle_count, workers, kMaxTriangleGrain);
    const std::size_t triangle_chunks = chunk_count(triangle_count, triangle_grain);
    const std::size_t band_count = chunk_count(std::size_t(height), kBandRows);
    if (chunks_.size() < triangle_chunks) chunks_.resize(triangle_chunks);
    chunk_count_ = triangle_chunks;
    parallel(pool_, triangle_chunks, [&](std::size_t chunk) {
        std::vector<ScreenTriangle>& out = chunks_[chunk].triangles;
        out.clear();
        typename Model::Primitives primitives;
        const std::size_t end = std::min(triangle_count, (chunk + 1) * triangle_grain);
        for (std::size_t t = chunk * triangle_grain; t < end; ++t) {
            const std::uint32_t* index = &mesh.indices[3 * t];
            const ScreenVertex screen[3] = {screen_[index[0]], screen_[index[1]], screen_[index[2]]};
            const std::size_t before = out.size();
            if (screen[0].projected && screen[1].projected && screen[2].projected) {
                setup_projected_triangle(screen, static_cast<std::uint32_t>(t), width, height, out, settings.two_sided);
            } else {
                // The few triangles the clipper needs: their clip-space vertices again.
                const glm::vec4 clip[3] = {projection.to_clip(mesh.positions[index[0]]), projection.to_clip(mesh.positions[index[1]]),
                                           projection.to_clip(mesh.positions[index[2]])};
                setup_triangle(clip, static_cast<std::uint32_t>(t), width, height, out, settings.two_sided);
            }
            if (out.size() != before) model.primitive(ctx_, mesh, static_cast<std::uint32_t>(t), out[before].back, primitives);
        }
        model.end_primitives(ctx_, primitives);
        std::vector<std::vector<const ScreenTriangle*>>& bins = chunks_[chunk].bins;
        if (bins.size() < band_count) bins.resize(band_count);
        for (std::size_t b = 0; b < band_count; ++b) bins[b].clear();
        for (const ScreenTriangle& t : out)
            for (int b = t.y_min / kBandRows; b <= t.y_max / kBandRows; ++b) bins[b].push_back(&t);
    });

    // Raster stage: each worker draws bands until none is left.
    std::atomic<std::size_t> next_band{0};
    parallel(pool_, workers, [&](std::size_t worker) {
        for (std::size_t band; (band = next_band++) < band_count;) {
            const int row_begin = static_cast<int>(band) * kBandRows;
            draw_band(model, row_begin, std::min(height, row_begin + kBandRows), mesh, settings, scratch_[worker]);
        }
    });
}

namespace {

// The visibility pass's work on one span: the z-test at each pixel, and where the
// triangle is nearer, its depth and its varyings: three, or with kNormal six, of which
// 3..5 are a normal, replaced by `fallback_normal` where it vanishes. kLanes pixels at a
// time, each lane a pixel: the compiler's vectoriser makes the lanes one masked vector
// operation (spans of the default sphere at 512^2 are about 5 pixels long).
template <bool kNormal, int kLanes>
[[gnu::always_inline]] inline void draw_span(const Span& span, const float* base, const float* d1, const float* d2,
                                             glm::vec3 fallback_normal, float* depth, float* varying,
                                             std::size_t stride, std::size_t row) {
    // Each varying's plane and output array in locals, so that the vectoriser sees
    // invariants and six separate streams (the normal's only with kNormal: without it,
    // base[3..5] are not set up).
    const float b0 = base[0], b1 = base[1], b2 = base[2];
    const float e0 = d1[0], e1 = d1[1], e2 = d1[2];
    const float f0 = d2[0], f1 = d2[1], f2 = d2[2];
    const float b3 = kNormal ? base[3] : 0.0f, b4 = kNormal ? base[4] : 0.0f, b5 = kNormal ? base[5] : 0.0f;
    const float e3 = kNormal ? d1[3] : 0.0f, e4 = kNormal ? d1[4] : 0.0f, e5 = kNormal ? d1[5] : 0.0f;
    const float f3 = kNormal ? d2[3] : 0.0f, f4 = kNormal ? d2[4] : 0.0f, f5 = kNormal ? d2[5] : 0.0f;
    float* const o0 = varying + row;
    float* const o1 = o0 + stride;
    float* const o2 = o1 + stride;
    float* const o3 = o2 + stride;
    float* const o4 = o3 + stride;
    float* const o5 = o4 + stride;
    float* const z = depth + row;
    for (int c = 0; c < span.count; c += kLanes) {
        const int inside = span.count - c;
#pragma omp simd
        for (int i = c; i < c + kLanes; ++i) {
            // 1/w is linear in screen space: it is both the depth and the perspective weight.
            const float inv_w = span.inv_w_at(i);
            if ((i - c < inside) & (inv_w > z[i])) {
                z[i] = inv_w;
                const float l1 = span.l1_at(i), l2 = span.l2_at(i);
                o0[i] = b0 + l1 * e0 + l2 * f0;
                o1[i] = b1 + l1 * e1 + l2 * f1;
                o2[i] = b2 + l1 * e2 + l2 * f2;
                if constexpr (kNormal) {
                    const float nx = b3 + l1 * e3 + l2 * f3;
                    const float ny = b4 + l1 * e4 + l2 * f4;
                    const float nz = b5 + l1 * e5 + l2 * f5;
                    const float n2 = nx * nx + ny * ny + nz * nz;
                    // The normals cancelled out. Not has_direction's threshold: this normal carries
                    // the factor 1/w, so a short one may still have its direction, and the batch's
                    // renormalisation needs only a positive, finite length.
                    const bool vanished = !(n2 > 0.0f && n2 <= FLT_MAX);
                    o3[i] = vanished ? fallback_normal.x : nx;
                    o4[i] = vanished ? fallback_normal.y : ny;
                    o5[i] = vanished ? fallback_normal.z : nz;
                }
            }
        }
    }
}

}  // namespace

template <class Model>
[[gnu::always_inline]] inline void Renderer::visibility_pass(const Model& model, int row_begin, int row_end,
                                                             const Mesh& mesh, const RenderSettings& settings,
                                                             BandScratch& s) const {
    const int width = frame_width_;
    const std::size_t band = std::size_t(row_begin / kBandRows);
    for (std::size_t chunk = 0; chunk < chunk_count_; ++chunk) {
        for (const ScreenTriangle* triangle : chunks_[chunk].bins[band]) {
            Varyings v;
            bool ready = false;
            rasterize_spans(*triangle, row_begin, row_end, [&](const Span& span) {
                if (!ready) {
                    model.varyings(*triangle, mesh, settings.perspective_correct, v);
                    ready = true;
                }
                const std::size_t row = std::size_t(span.y - row_begin) * width + span.x;
                draw_span<Model::kNormal, kSpanLanes>(span, v.base, v.d1, v.d2, v.fallback_normal, s.depth.data(),
                                                      s.varying.data(), s.depth.size(), row);
            });
        }
    }
}

template <class Model>
SHADELAB_MULTIVERSIONED void Renderer::draw_band(const Model& model, int row_begin, int row_end, const Mesh& mesh,
                                                 const RenderSettings& settings, BandScratch& s) {
    const int width = frame_width_;
    const std::size_t first = std::size_t(row_begin) * width;
    const std::size_t pixels = std::size_t(row_end - row_begin) * width;
    const std::size_t stride = s.depth.size();  // floats per band array
    float* const depth = s.depth.data();
    std::fill(depth, depth + pixels, 0.0f);

    // Visibility pass: the z-buffer, and the nearest triangle's varyings at each pixel,
    // over the band's triangles in mesh order.
    visibility_pass(model, row_begin, row_end, mesh, settings, s);
    std::copy(depth, depth + pixels, depth_.data() + first);

    // Shading pass: the model's fragment at each visible pixel, the background elsewhere.
    BandVaryings band;
    band.depth = depth;
    for (int i = 0; i < Varyings::kMax; ++i) band.v[i] = s.varying.data() + i * stride;
    const glm::vec3 background(settings.background);
    // A term render leaves the image alone (it may be empty).
    glm::vec3* const out = records_visibility<Model> ? nullptr : radiance_.pixels.data() + first;
    const bool perspective = settings.perspective_correct;
    if constexpr (records_visibility<Model>) {
        // A term render (term_shading.h): the varyings kept, shaded after the frame.
        model.record(band, first, pixels);
    } else if constexpr (!Model::kBatched) {
        for (std::size_t k = 0; k < pixels; ++k)
            out[k] = depth[k] > 0.0f ? Model::fragment(band, k, perspective) : background;
    } else {
        // The equation at every pixel, in batches filled from each row's runs of covered pixels.
        ShadingBatch& batch = s.batch;
        batch.count = 0;
        s.run_count = 0;
        for (std::size_t k = 0; k < pixels;) {
            // A run of background pixels, then a run of covered ones [k, end).
            std::size_t end = k;
            while (end < pixels && !(depth[end] > 0.0f)) ++end;
            std::fill(out + k, out + end, background);
            k = end;
            while (end < pixels && depth[end] > 0.0f) ++end;
            // Into the batch, in pieces of what it has room for.
            while (k < end) {
                const int at = batch.count;
                const int n = static_cast<int>(std::min<std::size_t>(end - k, std::size_t(ShadingBatch::kCapacity - at)));
                for (int i = 0; i < n; ++i) Model::fragment(band, k + i, perspective, batch, at + i);
                s.runs[s.run_count++] = {static_cast<std::uint32_t>(first + k), at, n};
                batch.count += n;
                k += std::size_t(n);
                if (batch.count == ShadingBatch::kCapacity) flush_batch(s);
            }
        }
        flush_batch(s);
    }
}

void Renderer::flush_batch(BandScratch& s) {
    if (s.batch.count == 0) return;
    illuminate_batch(ctx_, s.batch);
    const float *r = s.batch.r, *g = s.batch.g, *b = s.batch.b;
    for (int j = 0; j < s.run_count; ++j) {
        const BatchRun& run = s.runs[j];
        glm::vec3* const out = radiance_.pixels.data() + run.pixel;
        for (int i = 0; i < run.count; ++i) out[i] = glm::vec3(r[run.at + i], g[run.at + i], b[run.at + i]);
    }
    s.batch.count = 0;
    s.run_count = 0;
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
