// Phong shading (docs/model.md, "Shading models"): the position and the normal
// interpolated across the polygon, and the illumination equation at every pixel.
// A policy over the Renderer's rasterizer (core/render/shading_model.h).
#pragma once

#include "core/render/shading_model.h"
#include "core/shading/illumination_batch.h"

namespace shadelab {

struct PhongShading {
    static constexpr bool kNormal = true;
    static constexpr bool kBatched = true;  // the equation per pixel, in ShadingBatch batches

    void begin_frame(const ShadingContext&, const Mesh&) {}
    void vertex(const ShadingContext&, const Mesh&, std::size_t, std::size_t) {}

    using Primitives = NoPrimitives;
    void primitive(const ShadingContext&, const Mesh&, std::uint32_t, bool, Primitives&) {}
    void end_primitives(const ShadingContext&, Primitives&) {}

    // Varyings 0..2: the position P; 3..5: the normal N; both times 1/w when
    // perspective-correct. Where the vertex normals cancel out, the first vertex's normal.
    void varyings(const ScreenTriangle& t, const Mesh& mesh, bool perspective, Varyings& v) const {
        attribute_planes(t, mesh, mesh.positions, perspective, 0, v);
        attribute_planes(t, mesh, mesh.normals, perspective, 3, v);
        v.fallback_normal = mesh.normals[mesh.indices[3 * t.source]];
        // Two-sided lighting: a back face is lit with its normal flipped (docs/model.md).
        if (t.back) {
            for (int c = 3; c < 6; ++c) v.base[c] = -v.base[c], v.d1[c] = -v.d1[c], v.d2[c] = -v.d2[c];
            v.fallback_normal = -v.fallback_normal;
        }
    }
    // P divided by the pixel's 1/w; N as it is: its scale does not matter, the batch
    // renormalises it.
    static void fragment(const BandVaryings& band, std::size_t k, bool perspective, ShadingBatch& batch, int at) {
        const float to_world = perspective ? 1.0f / band.depth[k] : 1.0f;
        batch.px[at] = band.v[0][k] * to_world;
        batch.py[at] = band.v[1][k] * to_world;
        batch.pz[at] = band.v[2][k] * to_world;
        batch.nx[at] = band.v[3][k];
        batch.ny[at] = band.v[4][k];
        batch.nz[at] = band.v[5][k];
    }
};

}  // namespace shadelab
