// The memory a render needs, known before any of it is allocated
// (docs/reliability.md): `shadelab render --max-memory` refuses a request over
// its budget rather than letting the allocator fail halfway.
#pragma once

#include "core/model/model.h"
#include "core/render/terms.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace shadelab {

// Rows of one unit of the renderer's parallel raster work, and the slack of
// each band's per-pixel arrays (the renderer's sizes, said once here).
inline constexpr int kBandRows = 16;
inline constexpr int kSpanLanes = 8;

// The default budget of a render: fits a 24 GiB machine with room for the rest.
inline constexpr std::uint64_t kDefaultMaxRenderBytes = std::uint64_t{8} << 30;

// The bytes of one render, by what holds them.
struct RenderMemory {
    std::uint64_t image = 0;    // the radiance image, and the copy the overflow step and the encoder make
    std::uint64_t depth = 0;    // the depth buffer
    std::uint64_t scratch = 0;  // per worker: a band's depth and varyings, and a shading batch
    std::uint64_t mesh = 0;     // the mesh and what the renderer keeps per vertex and per triangle
    std::uint64_t terms = 0;    // a term render's (terms.h): its images, visibility results and per-vertex or per-face terms
    std::uint64_t total() const { return image + depth + scratch + mesh + terms; }
};

// An upper bound of what Renderer::render allocates for a width x height
// image of a mesh of `vertices` and `triangles` on `workers` threads, plus the
// mesh itself and the image's output copies. The triangles' band lists assume
// a triangle spans at most four bands of rows on average: true of every
// generated shape at every size (a shape's triangles get smaller as it gets finer).
RenderMemory estimate_render_memory(int width, int height, std::size_t workers, std::uint64_t vertices,
                                    std::uint64_t triangles);

// The vertices and triangles of a mesh before it is built: exact for the
// generated shapes; for a file, `file_bytes` bounds them (every vertex and
// index costs the file at least 2 bytes), 0 when unknown.
struct MeshCounts {
    std::uint64_t vertices = 0, triangles = 0;
};
MeshCounts mesh_counts(const MeshSpec& spec, std::uint64_t file_bytes = 0);

// The estimate of rendering `scene` on `workers` threads.
RenderMemory estimate_render_memory(const Scene& scene, std::size_t workers, std::uint64_t file_bytes = 0);

// The estimate of render_terms(scene, request) on `workers` threads: the render's, plus
// the term images (4 bytes a channel), the combined image and the coverage, each pixel's
// visibility results, and the terms kept per vertex (twice when two-sided) or per face.
RenderMemory estimate_term_render_memory(const Scene& scene, const TermRequest& request, std::size_t workers,
                                         std::uint64_t file_bytes = 0);

// "4G", "512M", "100K", "1234": bytes; nullopt for anything else.
std::optional<std::uint64_t> parse_byte_size(std::string_view text);

// "1.5 GiB", "12 MiB", "300 bytes".
std::string byte_size_text(std::uint64_t bytes);

}  // namespace shadelab
