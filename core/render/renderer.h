// render(material, scene, mesh) -> linear radiance; then the overflow treatment.
#pragma once

#include "core/shading/illumination.h"
#include "core/shading/illumination_batch.h"
#include "core/render/image.h"
#include "core/model/mesh.h"
#include "core/model/model.h"
#include "core/shading/multiversion.h"
#include "core/render/raster.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace shadelab {

class ThreadPool;

// Draws meshes with the seed's shading models over a z-buffer. A Renderer
// keeps its buffers between frames so that rendering the same size again
// allocates nothing; it holds no other state.
//
// The frame is cut into bands of rows drawn in parallel. Each band is drawn in
// two passes: a visibility pass rasterises every triangle into the z-buffer and
// keeps the nearest triangle's interpolated varyings at each pixel, then a shading
// pass evaluates the shading model once per visible pixel, Phong shading in
// batches of ShadingBatch::kCapacity pixels (docs/BENCHMARKS.md says why).
class Renderer {
public:
    explicit Renderer(ThreadPool* pool = nullptr) : pool_(pool) {}

    // The image of `mesh` made of `material`, lit and seen as `scene` says, at
    // scene.render.width x height: linear radiance, unclamped, the background
    // where no surface is. Overflow is a separate step (apply_overflow).
    const Image& render(const Material& material, const Scene& scene, const Mesh& mesh);

    // The depth buffer of the last render: 1/w of the nearest surface, 0 where none.
    const std::vector<float>& depth() const { return depth_; }

    // Moves the last image out, for a caller that keeps it (the next render allocates
    // a new one): at 2048^2 a copy would be another 48 MB.
    Image take_image() { return std::exchange(radiance_, Image()); }

private:
    // What a triangle interpolates, as planes in the screen-space barycentrics l1, l2:
    // value = base + l1 d1 + l2 d2, each already multiplied by 1/w when interpolation
    // is perspective-correct (the shading pass divides by the pixel's 1/w). Phong: the
    // position P then the normal N; Gouraud: the radiance; flat: the face's radiance,
    // d1 = d2 = 0.
    static constexpr int kMaxVaryings = 6;
    struct Varyings {
        float base[kMaxVaryings], d1[kMaxVaryings], d2[kMaxVaryings];
    };
    // Batch points [at, at + count) are the image's pixels [pixel, pixel + count).
    struct BatchRun {
        std::uint32_t pixel;
        int at, count;
    };
    // One worker's scratch for the band it is drawing: per pixel of the band, the depth
    // (0: no surface) and the winning triangle's varyings there, one array per varying;
    // and the Phong shading batch, with the runs of pixels its points came from. The
    // per-pixel arrays have kSpanLanes floats of slack past the band, so that a span's
    // last group of lanes may read past its end (it writes only the lanes inside).
    static constexpr int kSpanLanes = 8;
    struct BandScratch {
        std::vector<float> depth;
        std::vector<float> varying; // kMaxVaryings arrays as long as `depth`
        ShadingBatch batch;
        BatchRun runs[ShadingBatch::kCapacity];  // where the batch's points go in the image
        int run_count = 0;
    };
    void setup_varyings(const ScreenTriangle& t, Varyings& v, const Mesh& mesh, const RenderSettings& settings) const;
    // The z-buffer and the nearest triangle's varyings of one band (kPhong: P and N, else
    // the radiance); part of draw_band, inlined into each of its instruction sets.
    template <bool kPhong>
    void visibility_pass(int row_begin, int row_end, const Mesh& mesh, const RenderSettings& settings, BandScratch& s) const;
    // Compiled for three instruction sets, chosen at run time (core/shading/multiversion.h): the
    // visibility pass's span lanes are masked vector operations with AVX2 or AVX-512,
    // and scalar code in the baseline build.
    SHADELAB_MULTIVERSIONED
    void draw_band(int row_begin, int row_end, const Mesh& mesh, const RenderSettings& settings, BandScratch& scratch);
    void flush_batch(BandScratch& scratch);

    ThreadPool* pool_;
    ShadingContext ctx_;
    Image radiance_;
    std::vector<float> depth_;
    std::vector<ScreenVertex> screen_;       // per vertex, projected once for all its triangles
    std::vector<glm::vec3> vertex_radiance_; // per vertex, Gouraud
    std::vector<glm::vec3> face_radiance_;   // per triangle, flat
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

// The seed's two answers to intensities above 1: clamp each channel to [0,1],
// or divide the whole image by its largest channel value.
Image apply_overflow(const Image& radiance, Overflow overflow);
// The same in place, for an image that is not needed afterwards.
void apply_overflow_in_place(Image& radiance, Overflow overflow);
// The largest channel value of the image (0 for an empty or all-black one): what
// normalise divides by.
float largest_channel(const Image& image);

}  // namespace shadelab
