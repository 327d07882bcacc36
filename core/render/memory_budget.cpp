#include "core/render/memory_budget.h"

#include "core/render/raster.h"
#include "core/render/shading_model.h"
#include "core/shading/illumination_batch.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <limits>

namespace shadelab {

namespace {

constexpr std::uint64_t kChunkTriangles = 256;  // the renderer's smallest triangle grain
constexpr std::uint64_t kBandsPerTriangle = 4;  // on average, see the header
constexpr std::uint64_t kWideTriangles = 64;    // triangles that may span every band (a cube's, a plane's)

// a * b, saturated: a hostile size never wraps round to a small number.
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
    if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return std::numeric_limits<std::uint64_t>::max();
    return a * b;
}

std::uint64_t plus(std::uint64_t a, std::uint64_t b) {
    return b > std::numeric_limits<std::uint64_t>::max() - a ? std::numeric_limits<std::uint64_t>::max() : a + b;
}

}  // namespace

RenderMemory estimate_render_memory(int width, int height, std::size_t workers, std::uint64_t vertices,
                                    std::uint64_t triangles) {
    const std::uint64_t w = static_cast<std::uint64_t>(std::max(width, 0));
    const std::uint64_t h = static_cast<std::uint64_t>(std::max(height, 0));
    const std::uint64_t pixels = times(w, h);
    const std::uint64_t threads = std::max<std::uint64_t>(workers, 1);
    RenderMemory m;
    // The radiance image (a vec3 of floats per pixel), then on output the overflow's
    // copy of it and the encoder's display values (up to 16 bits x 3 channels, twice).
    m.image = times(pixels, sizeof(glm::vec3) * 2 + 12);
    m.depth = times(pixels, sizeof(float));
    // Per worker: a band's depth and Varyings::kMax varyings per pixel, with slack.
    const std::uint64_t band = kBandRows * w + kSpanLanes;
    m.scratch = times(threads, plus(times(band, sizeof(float) * (1 + Varyings::kMax)), 2 * sizeof(ShadingBatch)));
    // The mesh (built with push_back: a vector's capacity is at most twice its size),
    // the projected vertices, the flat and Gouraud models' per-triangle and per-vertex
    // radiance, the screen triangles and their band lists (the same growth).
    const std::uint64_t bands = (h + kBandRows - 1) / kBandRows;
    const std::uint64_t chunks = triangles / kChunkTriangles + 1;
    const std::uint64_t entries = plus(times(triangles, kBandsPerTriangle), times(kWideTriangles, bands));
    std::uint64_t mesh = times(vertices, 2 * 2 * sizeof(glm::vec3));
    mesh = plus(mesh, times(triangles, 2 * 3 * sizeof(std::uint32_t)));
    mesh = plus(mesh, times(vertices, sizeof(ScreenVertex) + sizeof(glm::vec3)));
    mesh = plus(mesh, times(triangles, sizeof(glm::vec3) + 2 * sizeof(ScreenTriangle)));
    mesh = plus(mesh, times(times(chunks, bands), sizeof(std::vector<const ScreenTriangle*>) + sizeof(void*)));
    mesh = plus(mesh, times(entries, 2 * sizeof(void*)));
    m.mesh = mesh;
    return m;
}

MeshCounts mesh_counts(const MeshSpec& spec, std::uint64_t file_bytes) {
    const std::uint64_t rows = static_cast<std::uint64_t>(std::max(spec.stacks, 0));
    const std::uint64_t columns = static_cast<std::uint64_t>(std::max(spec.slices, 0));
    switch (spec.shape) {
        case MeshShape::sphere:
        case MeshShape::torus:
        case MeshShape::plane:
            // A grid of (rows + 1) x (columns + 1) vertices and two triangles per cell.
            return {times(rows + 1, columns + 1), times(2, times(rows, columns))};
        case MeshShape::corrugated:  // two columns of faces per ridge
            return {times(rows + 1, 2 * columns + 1), times(4, times(rows, columns))};
        case MeshShape::file:
            return {file_bytes / 2, file_bytes / 2};
        case MeshShape::cube:
        case MeshShape::t_junction:
        case MeshShape::quad_pair:
            break;
    }
    return {64, 64};  // the fixed shapes: a few dozen of each
}

RenderMemory estimate_render_memory(const Scene& scene, std::size_t workers, std::uint64_t file_bytes) {
    const MeshCounts counts = mesh_counts(scene.mesh, file_bytes);
    return estimate_render_memory(scene.render.width, scene.render.height, workers, counts.vertices, counts.triangles);
}

RenderMemory estimate_term_render_memory(const Scene& scene, const TermRequest& request, std::size_t workers,
                                         std::uint64_t file_bytes) {
    RenderMemory m = estimate_render_memory(scene, workers, file_bytes);
    const MeshCounts counts = mesh_counts(scene.mesh, file_bytes);
    const std::uint64_t pixels =
        times(static_cast<std::uint64_t>(std::max(scene.render.width, 0)), static_cast<std::uint64_t>(std::max(scene.render.height, 0)));
    // A point's floats: the four summed terms (term_shading.h's TermLayout), then each image's channels.
    std::uint64_t channels = 0;
    for (const TermSpec& spec : request.terms) channels += static_cast<std::uint64_t>(term_channels(spec.kind));
    const std::uint64_t point_floats = 12 + channels;
    std::uint64_t terms = times(pixels, sizeof(float) * (channels + 3) + 1);           // the images, combined, coverage
    terms = plus(terms, times(pixels, sizeof(float) * Varyings::kMax));                 // the visibility results
    // The terms kept per vertex (Gouraud, twice when two-sided) or per face (flat).
    std::uint64_t points = 0;
    if (scene.render.shading == Shading::gouraud) points = times(counts.vertices, scene.render.two_sided ? 2 : 1);
    if (scene.render.shading == Shading::flat) points = counts.triangles;
    terms = plus(terms, times(points, sizeof(float) * point_floats));
    m.terms = terms;
    return m;
}

std::optional<std::uint64_t> parse_byte_size(std::string_view text) {
    if (text.empty()) return std::nullopt;
    std::uint64_t unit = 1;
    const char last = static_cast<char>(std::toupper(static_cast<unsigned char>(text.back())));
    if (last == 'K' || last == 'M' || last == 'G' || last == 'T') {
        unit = std::uint64_t{1} << (last == 'K' ? 10 : last == 'M' ? 20 : last == 'G' ? 30 : 40);
        text.remove_suffix(1);
    }
    if (text.empty()) return std::nullopt;
    std::uint64_t value = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        if (value > (std::numeric_limits<std::uint64_t>::max() - 9) / 10) return std::nullopt;
        value = value * 10 + static_cast<std::uint64_t>(c - '0');
    }
    if (value == 0 || times(value, unit) == std::numeric_limits<std::uint64_t>::max()) return std::nullopt;
    return value * unit;
}

std::string byte_size_text(std::uint64_t bytes) {
    const char* units[] = {"KiB", "MiB", "GiB", "TiB"};
    if (bytes < 1024) return std::to_string(bytes) + " bytes";
    double value = static_cast<double>(bytes) / 1024;
    int unit = 0;
    while (value >= 1024 && unit < 3) {
        value /= 1024;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
    return text;
}

}  // namespace shadelab
