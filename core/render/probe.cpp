#include "core/render/probe.h"

#include "core/model/camera.h"
#include "core/render/raster.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace shadelab {

namespace {

// The scene's light index of each enabled light (prepare_shading skips disabled ones).
std::vector<std::size_t> enabled_lights(const Scene& scene) {
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].enabled) index.push_back(i);
    return index;
}

}  // namespace

PixelProbe probe_pixel(const Material& material, const Scene& scene, const Mesh& mesh, int x, int y) {
    PixelProbe probe;
    probe.x = x;
    probe.y = y;
    probe.shading = scene.render.shading;
    const int width = scene.render.width, height = scene.render.height;
    if (x < 0 || y < 0 || x >= width || y >= height) return probe;

    // Visibility: the renderer's z-buffer keeps the first fragment with the largest 1/w.
    const Projection projection = make_projection(scene.camera, width, height);
    std::vector<ScreenTriangle> screen;
    float best = 0.0f;
    ScreenTriangle hit_triangle{};
    Coverage hit_coverage{};
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const std::uint32_t* index = &mesh.indices[3 * t];
        const glm::vec4 clip[3] = {projection.to_clip(mesh.positions[index[0]]), projection.to_clip(mesh.positions[index[1]]),
                                   projection.to_clip(mesh.positions[index[2]])};
        screen.clear();
        setup_triangle(clip, static_cast<std::uint32_t>(t), width, height, screen, scene.render.two_sided);
        for (const ScreenTriangle& s : screen) {
            if (x < s.x_min || x > s.x_max || y < s.y_min || y > s.y_max) continue;
            rasterize(s, y, y + 1, [&](const Coverage& c) {
                if (c.x != x) return;
                if (!(c.inv_w > best)) return;
                best = c.inv_w;
                hit_triangle = s;
                hit_coverage = c;
                probe.hit = true;
            });
        }
    }
    if (!probe.hit) return probe;

    const ScreenTriangle& t = hit_triangle;
    const Coverage& c = hit_coverage;
    probe.triangle = t.source;
    const std::uint32_t* vertex = &mesh.indices[3 * t.source];
    const glm::vec3 &a = mesh.positions[vertex[0]], &b = mesh.positions[vertex[1]], &cc = mesh.positions[vertex[2]];

    // Barycentrics in the source triangle, perspective-correct or in screen space, as the renderer.
    const float inv_w = c.inv_w;
    glm::vec3 weights(c.l0, c.l1, c.l2);
    if (scene.render.perspective_correct) weights = weights * glm::vec3(t.inv_w[0], t.inv_w[1], t.inv_w[2]) / inv_w;
    const glm::vec3 bary = weights.x * t.source_bary[0] + weights.y * t.source_bary[1] + weights.z * t.source_bary[2];
    probe.barycentric = bary;

    const ShadingContext ctx = prepare_shading(material, scene);
    const std::vector<std::size_t> light_index = enabled_lights(scene);
    probe.ambient = ctx.ambient;
    probe.emission = ctx.emission;

    if (probe.shading == Shading::flat) {
        // One evaluation at the centroid with the face normal.
        probe.position = (a + b + cc) / 3.0f;
        probe.normal = normalize_or(glm::cross(b - a, cc - a), mesh.normals[vertex[0]]);
    } else {
        probe.position = bary.x * a + bary.y * b + bary.z * cc;
        const glm::vec3 n = bary.x * mesh.normals[vertex[0]] + bary.y * mesh.normals[vertex[1]] + bary.z * mesh.normals[vertex[2]];
        probe.normal = normalize_or(n, mesh.normals[vertex[0]]);
    }
    // Two-sided lighting lights a back face with the normal flipped (docs/model.md).
    const float facing = t.back ? -1.0f : 1.0f;
    probe.normal *= facing;
    probe.view = view_direction(ctx, probe.position);

    probe.radiance = ctx.ambient + ctx.emission;
    for (std::size_t i = 0; i < ctx.lights.size(); ++i) {
        LightContribution contribution;
        contribution.light = light_index[i];
        contribution.terms = light_terms(ctx, ctx.lights[i], probe.position, probe.normal, probe.view);
        if (probe.shading == Shading::gouraud) {
            // Gouraud: the equation at each vertex, interpolated across the polygon.
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 p = mesh.positions[vertex[k]], n = facing * mesh.normals[vertex[k]];
                const LightTerms at_vertex = light_terms(ctx, ctx.lights[i], p, n, view_direction(ctx, p));
                contribution.ambient += bary[k] * at_vertex.ambient;
                contribution.diffuse += bary[k] * at_vertex.diffuse;
                contribution.specular += bary[k] * at_vertex.specular;
            }
        } else {
            contribution.ambient = contribution.terms.ambient;
            contribution.diffuse = contribution.terms.diffuse;
            contribution.specular = contribution.terms.specular;
        }
        probe.radiance += contribution.ambient + contribution.diffuse + contribution.specular;
        probe.lights.push_back(contribution);
    }
    return probe;
}

}  // namespace shadelab
