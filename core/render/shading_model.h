// The seam between the rasterizer and the shading models of docs/model.md ("Shading
// models"): flat, Gouraud and Phong shading are each a small policy that the Renderer's
// stages are compiled over (flat_shading.h, gouraud_shading.h, phong_shading.h), as
// tinyrenderer's shaders are over its rasterizer. A policy has
//
//   kNormal      true when varyings 3..5 are a normal: the visibility pass replaces it
//                by Varyings::fallback_normal where the interpolated normals cancel out
//   kBatched     true when fragment() fills a ShadingBatch (the equation per pixel,
//                evaluated by illuminate_batch), false when it gives the radiance itself
//   begin_frame(ctx, mesh)                      sizes its per-frame buffers
//   vertex(ctx, mesh, begin, end)               the vertex stage's work on vertices [begin, end)
//   Primitives, primitive(ctx, mesh, t, back, p), end_primitives(ctx, p)
//                                               the primitive stage's work on each triangle t that
//                                               survives clipping and culling (back: it faces away,
//                                               kept by two-sided lighting), with per-chunk state p
//   varyings(triangle, mesh, perspective, v)    the planes a screen triangle interpolates
//   fragment(band, k, perspective[, batch, at]) the shading pass at visible pixel k of a band
//
// Everything else (projection, clipping, binning, the z-buffer, the batching of pixels)
// is the Renderer's, the same for every model.
#pragma once

#include "core/model/mesh.h"
#include "core/render/raster.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadelab {

// What a triangle interpolates, as planes in the screen-space barycentrics l1, l2:
// value = base + l1 d1 + l2 d2, each already multiplied by 1/w when interpolation is
// perspective-correct (the shading pass divides by the pixel's 1/w).
struct Varyings {
    static constexpr int kMax = 6;
    float base[kMax], d1[kMax], d2[kMax];
    glm::vec3 fallback_normal{0.0f};  // kNormal models: the normal where the interpolated one vanishes
};

// The visibility pass's result for one band, as the shading pass reads it: per pixel k,
// the depth 1/w (0: no surface) and the nearest triangle's varyings, one array each.
struct BandVaryings {
    const float* depth;
    const float* v[Varyings::kMax];
};

// Sets varyings [slot, slot + 3) of `v` to the planes of a per-vertex attribute of the
// source triangle, at the screen triangle's vertices (from their barycentrics in the
// source triangle, however the clipper cut it), times 1/w when perspective-correct.
// Out of line, so that it is compiled once for the baseline instruction set: inlined into
// draw_band's AVX2 and AVX-512 clones, its multiply-adds would be fused (FMA), rounded
// once rather than twice, and the image would change with the CPU.
[[gnu::noinline]] inline void attribute_planes(const ScreenTriangle& t, const Mesh& mesh, const std::vector<glm::vec3>& values,
                             bool perspective, int slot, Varyings& v) {
    const std::uint32_t* vertex = &mesh.indices[3 * t.source];
    glm::vec3 at[3];
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 b = t.source_bary[k];
        at[k] = b.x * values[vertex[0]] + b.y * values[vertex[1]] + b.z * values[vertex[2]];
        if (perspective) at[k] *= t.inv_w[k];
    }
    for (int c = 0; c < 3; ++c) {
        v.base[slot + c] = at[0][c];
        v.d1[slot + c] = at[1][c] - at[0][c];
        v.d2[slot + c] = at[2][c] - at[0][c];
    }
}

// The primitive-stage state of a model that does nothing per triangle.
struct NoPrimitives {};

}  // namespace shadelab
