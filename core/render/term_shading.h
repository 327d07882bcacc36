// The term render's policy over the Renderer's stages (core/render/shading_model.h;
// the API is core/render/terms.h). It evaluates nothing per pixel inside the raster stage:
// the visibility pass finds each pixel's surface as for the other models, and record()
// keeps its varyings, from which render_terms evaluates the terms afterwards. With
// Shading::flat the terms are evaluated per face (primitive stage), with Shading::gouraud
// per vertex (vertex stage), with Shading::phong per pixel from the same interpolated P
// and N as PhongShading's.
#pragma once

#include "core/render/phong_shading.h"
#include "core/render/shading_model.h"
#include "core/render/terms.h"
#include "core/shading/illumination.h"

#include <glm/geometric.hpp>

#include <cstdint>
#include <vector>

namespace shadelab {

// What one evaluation of the terms at a point writes: `floats` floats, of which the first
// kFixed are emission, ambient, diffuse, specular (RGB each, what the combined image sums),
// then each requested image's channels at its `offset`.
struct TermLayout {
    static constexpr int kEmission = 0, kAmbient = 3, kDiffuse = 6, kSpecular = 9, kFixed = 12;
    struct Item {
        TermSpec spec;
        int light = -1;  // index into ShadingContext::lights; -1: a disabled light (its image is 0)
        int offset = 0;  // of its first channel in a point's floats
        int channels = 3;
    };
    std::vector<Item> items;
    int floats = kFixed;
};

// The terms at point P with unit normal N into out[0, layout.floats).
void evaluate_terms(const ShadingContext& ctx, const TermLayout& layout, glm::vec3 p, glm::vec3 n, float* out);

// Pixel k's varyings are kept at visible[k * Varyings::kMax + i].
template <Shading S>
struct TermShading {
    // Gouraud's varyings 3..5 are the triangle (below), interpolated only with kNormal on.
    static constexpr bool kNormal = S != Shading::flat;
    static constexpr bool kBatched = false;
    static constexpr bool kRecords = true;  // record() instead of fragment(): see Renderer::draw_band
    const TermLayout* layout = nullptr;
    std::vector<float> values;       // flat: per face; Gouraud: per vertex (then per vertex, flipped, when two-sided)
    float* visible = nullptr;        // render_terms's buffer: per pixel of the image, Varyings::kMax floats
    bool two_sided = false;

    void begin_frame(const ShadingContext& ctx, const Mesh& mesh) {
        two_sided = ctx.two_sided;
        if constexpr (S == Shading::flat) values.resize(mesh.triangle_count() * std::size_t(layout->floats));
        if constexpr (S == Shading::gouraud)
            values.resize(mesh.positions.size() * std::size_t(layout->floats) * (two_sided ? 2 : 1));
    }
    // Gouraud: the terms at each vertex, with its normal (and flipped, for back faces).
    void vertex(const ShadingContext& ctx, const Mesh& mesh, std::size_t begin, std::size_t end) {
        if constexpr (S == Shading::gouraud) {
            const std::size_t stride = std::size_t(layout->floats), back = mesh.positions.size() * stride;
            for (std::size_t v = begin; v < end; ++v) {
                evaluate_terms(ctx, *layout, mesh.positions[v], mesh.normals[v], &values[v * stride]);
                if (two_sided) evaluate_terms(ctx, *layout, mesh.positions[v], -mesh.normals[v], &values[back + v * stride]);
            }
        }
    }
    using Primitives = NoPrimitives;
    // Flat: the terms at the face's centroid with its face normal, as FlatShading.
    void primitive(const ShadingContext& ctx, const Mesh& mesh, std::uint32_t t, bool back, Primitives&) {
        if constexpr (S == Shading::flat) {
            const std::uint32_t* index = &mesh.indices[3 * t];
            const glm::vec3 &a = mesh.positions[index[0]], &b = mesh.positions[index[1]], &c = mesh.positions[index[2]];
            const glm::vec3 face_normal = normalize_or(glm::cross(b - a, c - a), mesh.normals[index[0]]);
            evaluate_terms(ctx, *layout, (a + b + c) / 3.0f, back ? -face_normal : face_normal,
                           &values[std::size_t(t) * std::size_t(layout->floats)]);
        }
    }
    void end_primitives(const ShadingContext&, Primitives&) {}

    // Phong: PhongShading's P and N. Flat: 0, 1 the source triangle (12 bits, the rest),
    // exact in float as constants. Gouraud: 0..2 the barycentrics within the source
    // triangle (times 1/w when perspective-correct), 3, 4 the triangle, 5 whether it faces away.
    [[gnu::noinline]] void varyings(const ScreenTriangle& t, const Mesh& mesh, bool perspective, Varyings& v) const {
        if constexpr (S == Shading::phong) {
            PhongShading{}.varyings(t, mesh, perspective, v);
            return;
        }
        for (int i = 0; i < Varyings::kMax; ++i) v.base[i] = v.d1[i] = v.d2[i] = 0.0f;
        const int id = S == Shading::flat ? 0 : 3;
        v.base[id] = static_cast<float>(t.source & 0xFFFu);
        v.base[id + 1] = static_cast<float>(t.source >> 12);
        if constexpr (S == Shading::gouraud) {
            v.base[5] = t.back ? 1.0f : 0.0f;
            // Constant, so never "vanished"; and if all three are 0 the fallback is the same.
            v.fallback_normal = glm::vec3(v.base[3], v.base[4], v.base[5]);
            glm::vec3 at[3];
            for (int k = 0; k < 3; ++k) at[k] = perspective ? t.source_bary[k] * t.inv_w[k] : t.source_bary[k];
            for (int c = 0; c < 3; ++c) {
                v.base[c] = at[0][c];
                v.d1[c] = at[1][c] - at[0][c];
                v.d2[c] = at[2][c] - at[0][c];
            }
        }
    }
    // The visibility results of the band's pixels [first, first + pixels) of the image.
    void record(const BandVaryings& band, std::size_t first, std::size_t pixels) const {
        float* const out = visible + first * Varyings::kMax;
        for (std::size_t k = 0; k < pixels; ++k)
            for (int i = 0; i < Varyings::kMax; ++i) out[k * Varyings::kMax + i] = band.v[i][k];
    }
};

}  // namespace shadelab
