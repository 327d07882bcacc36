// render(material, scene, mesh) -> linear radiance; then the overflow treatment.
#pragma once

#include "core/render/flat_shading.h"
#include "core/render/gouraud_shading.h"
#include "core/render/image.h"
#include "core/render/memory_budget.h"
#include "core/render/phong_shading.h"
#include "core/render/raster.h"
#include "core/render/term_shading.h"
#include "core/model/mesh.h"
#include "core/model/model.h"
#include "core/shading/illumination.h"
#include "core/shading/illumination_batch.h"
#include "core/shading/multiversion.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace shadelab {

class ThreadPool;

// A policy that keeps the visibility results rather than shading them (TermShading).
template <class Model>
concept records_visibility = requires { Model::kRecords; };

// Draws meshes with the shading models of docs/model.md over a z-buffer. A Renderer
// keeps its buffers between frames so that rendering the same size again
// allocates nothing; it holds no other state.
//
// A frame runs three stages: the vertex stage projects each vertex, the primitive stage
// clips, culls and bins the triangles, and the raster stage cuts the frame into bands of
// rows drawn in parallel. Each band is drawn in two passes: a visibility pass rasterises
// every triangle into the z-buffer and keeps the nearest triangle's interpolated varyings
// at each pixel, then a shading pass makes each visible pixel's radiance of them. What a
// shading model adds to each stage is its policy (flat_shading.h, gouraud_shading.h,
// phong_shading.h; the interface is core/render/shading_model.h): render() chooses the
// policy once, and the stages are compiled for each. Phong shading evaluates the equation
// in batches of ShadingBatch::kCapacity pixels (docs/BENCHMARKS.md says why).
class Renderer {
public:
    explicit Renderer(ThreadPool* pool = nullptr) : pool_(pool) {}

    // The image of `mesh` made of `material`, lit and seen as `scene` says, at
    // scene.render.width x height: linear radiance, unclamped, the background
    // where no surface is. Overflow is a separate step (apply_overflow).
    const Image& render(const Material& material, const Scene& scene, const Mesh& mesh);

    // The visibility pass of a term render (core/render/terms.h: render_terms): the
    // frame's three stages with `model`, which keeps each pixel's varyings; depth() is
    // this frame's afterwards, the image is left as it was.
    template <Shading S>
    void render_visible(const Material& material, const Scene& scene, const Mesh& mesh, TermShading<S>& model);

    // The threads it draws with (null: the calling thread alone).
    ThreadPool* pool() const { return pool_; }

    // The depth buffer of the last render: 1/w of the nearest surface, 0 where none.
    const std::vector<float>& depth() const { return depth_; }

    // Moves the last image out, for a caller that keeps it (the next render allocates
    // a new one): at 2048^2 a copy would be another 48 MB.
    Image take_image() { return std::exchange(radiance_, Image()); }

    // The bytes the renderer's buffers hold now (their capacities): what
    // estimate_render_memory (memory_budget.h) bounds.
    std::size_t allocated_bytes() const;

private:
    // Batch points [at, at + count) are the image's pixels [pixel, pixel + count).
    struct BatchRun {
        std::uint32_t pixel;
        int at, count;
    };
    // One worker's scratch for the band it is drawing: per pixel of the band, the depth
    // (0: no surface) and the winning triangle's varyings there, one array per varying;
    // and a batched model's (Phong's) shading batch, with the runs of pixels its points came from. The
    // per-pixel arrays have kSpanLanes floats of slack past the band, so that a span's
    // last group of lanes may read past its end (it writes only the lanes inside);
    // kSpanLanes is in memory_budget.h, beside the estimate that counts it.
    struct BandScratch {
        std::vector<float> depth;
        std::vector<float> varying; // Varyings::kMax arrays as long as `depth`
        ShadingBatch batch;
        BatchRun runs[ShadingBatch::kCapacity];  // where the batch's points go in the image
        int run_count = 0;
    };
    // The context, the depth buffer and the scratch of a frame; its projection.
    Projection begin_frame(const Material& material, const Scene& scene);
    // The three stages with one shading model.
    template <class Model>
    void render_with(Model& model, const Mesh& mesh, const RenderSettings& settings, const Projection& projection);
    // The z-buffer and the nearest triangle's varyings of one band; part of draw_band,
    // inlined into each of its instruction sets.
    template <class Model>
    void visibility_pass(const Model& model, int row_begin, int row_end, const Mesh& mesh,
                         const RenderSettings& settings, BandScratch& s) const;
    // Compiled for three instruction sets, chosen at run time (core/shading/multiversion.h): the
    // visibility pass's span lanes are masked vector operations with AVX2 or AVX-512,
    // and scalar code in the baseline build.
    template <class Model>
    SHADELAB_MULTIVERSIONED void draw_band(const Model& model, int row_begin, int row_end, const Mesh& mesh,
                                           const RenderSettings& settings, BandScratch& scratch);
    void flush_batch(BandScratch& scratch);

    ThreadPool* pool_;
    ShadingContext ctx_;
    int frame_width_ = 0;
    Image radiance_;
    std::vector<float> depth_;
    std::vector<ScreenVertex> screen_;       // per vertex, projected once for all its triangles
    FlatShading flat_;        // the shading models, with their per-frame buffers
    GouraudShading gouraud_;
    PhongShading phong_;
    // What the primitive stage makes of one chunk of the mesh's triangles. A triangle's
    // varyings are set up in the visibility pass, when it first covers a pixel of a band:
    // most triangles of a dense mesh cover none, and the screen triangles stay small.
    struct Chunk {
        std::vector<ScreenTriangle> triangles;                  // in mesh order
        std::vector<std::vector<const ScreenTriangle*>> bins;   // per band of rows, in mesh order
    };
    std::vector<Chunk> chunks_;
    std::size_t chunk_count_ = 0;  // chunks in use this frame
    std::vector<BandScratch> scratch_;  // one per worker
};

// The two answers of docs/model.md to intensities above 1: clamp each channel to [0,1],
// or divide the whole image by its largest channel value.
Image apply_overflow(const Image& radiance, Overflow overflow);
// The same in place, for an image that is not needed afterwards.
void apply_overflow_in_place(Image& radiance, Overflow overflow);
// The largest channel value of the image (0 for an empty or all-black one): what
// normalise divides by.
float largest_channel(const Image& image);

}  // namespace shadelab
