// Gouraud shading (docs/model.md, "Shading models"): the illumination equation at each
// vertex with its vertex normal, and the radiance interpolated across the polygon.
// A policy over the Renderer's rasterizer (core/render/shading_model.h).
#pragma once

#include "core/render/shading_model.h"
#include "core/shading/illumination.h"
#include "core/shading/illumination_batch.h"

#include <algorithm>

namespace shadelab {

struct GouraudShading {
    static constexpr bool kNormal = false;
    static constexpr bool kBatched = false;
    std::vector<glm::vec3> vertex_radiance;  // per vertex of the mesh
    // Two-sided lighting: per vertex, the radiance with the normal flipped, for back faces
    // (OpenGL's back colour). Empty otherwise.
    std::vector<glm::vec3> vertex_radiance_back;

    void begin_frame(const ShadingContext& ctx, const Mesh& mesh) {
        vertex_radiance.resize(mesh.positions.size());
        if (ctx.two_sided) vertex_radiance_back.resize(mesh.positions.size());
    }
    // The equation at vertices [begin, end), in batches.
    void vertex(const ShadingContext& ctx, const Mesh& mesh, std::size_t begin, std::size_t end) {
        light_vertices(ctx, mesh, begin, end, 1.0f, vertex_radiance);
        if (ctx.two_sided) light_vertices(ctx, mesh, begin, end, -1.0f, vertex_radiance_back);
    }
    void light_vertices(const ShadingContext& ctx, const Mesh& mesh, std::size_t begin, std::size_t end, float facing,
                        std::vector<glm::vec3>& out) {
        ShadingBatch batch;
        for (std::size_t first = begin; first < end; first += ShadingBatch::kCapacity) {
            batch.count = 0;
            const std::size_t last = std::min(end, first + ShadingBatch::kCapacity);
            for (std::size_t v = first; v < last; ++v) batch.push(mesh.positions[v], facing * mesh.normals[v]);
            illuminate_batch(ctx, batch);
            for (std::size_t v = first; v < last; ++v) out[v] = batch.radiance(int(v - first));
        }
    }

    using Primitives = NoPrimitives;
    void primitive(const ShadingContext&, const Mesh&, std::uint32_t, bool, Primitives&) {}
    void end_primitives(const ShadingContext&, Primitives&) {}

    // Varyings 0..2: the vertices' radiance I, times 1/w when perspective-correct.
    void varyings(const ScreenTriangle& t, const Mesh& mesh, bool perspective, Varyings& v) const {
        attribute_planes(t, mesh, t.back ? vertex_radiance_back : vertex_radiance, perspective, 0, v);
    }
    static glm::vec3 fragment(const BandVaryings& band, std::size_t k, bool perspective) {
        const float scale = perspective ? 1.0f / band.depth[k] : 1.0f;
        return glm::vec3(band.v[0][k], band.v[1][k], band.v[2][k]) * scale;
    }
};

}  // namespace shadelab
