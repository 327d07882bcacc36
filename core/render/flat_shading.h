// Flat shading (docs/model.md, "Shading models"): the illumination equation once per
// polygon, at its centroid with the face normal, and that radiance over the whole polygon.
// A policy over the Renderer's rasterizer (core/render/shading_model.h).
#pragma once

#include "core/render/shading_model.h"
#include "core/shading/illumination.h"
#include "core/shading/illumination_batch.h"

#include <glm/geometric.hpp>

namespace shadelab {

struct FlatShading {
    static constexpr bool kNormal = false;
    static constexpr bool kBatched = false;
    std::vector<glm::vec3> face_radiance;  // per triangle of the mesh

    void begin_frame(const ShadingContext&, const Mesh& mesh) { face_radiance.resize(mesh.triangle_count()); }
    void vertex(const ShadingContext&, const Mesh&, std::size_t, std::size_t) {}

    // The faces are lit in batches, as Phong shading lights its pixels.
    struct Primitives {
        ShadingBatch faces;
        std::uint32_t face_of[ShadingBatch::kCapacity];  // the triangle of each point of `faces`
    };
    void primitive(const ShadingContext& ctx, const Mesh& mesh, std::uint32_t t, bool back, Primitives& p) {
        const std::uint32_t* index = &mesh.indices[3 * t];
        const glm::vec3 &a = mesh.positions[index[0]], &b = mesh.positions[index[1]], &c = mesh.positions[index[2]];
        // The face normal (B - A) x (C - A); a degenerate face takes its first vertex's normal.
        const glm::vec3 face_normal = normalize_or(glm::cross(b - a, c - a), mesh.normals[index[0]]);
        p.face_of[p.faces.count] = t;
        // Two-sided lighting: a back face is lit with its normal flipped (docs/model.md).
        p.faces.push((a + b + c) / 3.0f, back ? -face_normal : face_normal);
        if (p.faces.count == ShadingBatch::kCapacity) end_primitives(ctx, p);
    }
    void end_primitives(const ShadingContext& ctx, Primitives& p) {
        if (p.faces.count == 0) return;
        illuminate_batch(ctx, p.faces);
        for (int i = 0; i < p.faces.count; ++i) face_radiance[p.face_of[i]] = p.faces.radiance(i);
        p.faces.count = 0;
    }

    // Varyings 0..2: the face's radiance I, constant over the triangle (d1 = d2 = 0), so
    // neither perspective nor 1/w touches it.
    void varyings(const ScreenTriangle& t, const Mesh&, bool, Varyings& v) const {
        const glm::vec3 face = face_radiance[t.source];
        for (int c = 0; c < 3; ++c) v.base[c] = face[c], v.d1[c] = v.d2[c] = 0.0f;
    }
    static glm::vec3 fragment(const BandVaryings& band, std::size_t k, bool) {
        return {band.v[0][k], band.v[1][k], band.v[2][k]};
    }
};

}  // namespace shadelab
